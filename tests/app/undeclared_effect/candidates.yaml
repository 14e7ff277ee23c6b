# The four candidate effects of docs/contact-models.md, each with the parameter a modeller would fit and a
# range that holds the value that switches it off. Appended to each test's loop file.
candidates:
  - name: moisture
    signature: trend in water_content
    parameters: [{key: "interactions[0].moisture.bond_strength_slope_per_pct", low: -0.08, high: 0}]
    levels: 3
  - name: rate
    signature: trend in speed_m_s
    parameters: [{key: "interactions[0].bond.rate.gain_per_decade", low: 0, high: 0.6}]
    levels: 3
  - name: confinement
    signature: trend in clod_mm
    parameters: [{key: "interactions[0].bond.confinement.strength_per_overburden_stress", low: 0, high: 6}]
    levels: 3
  - name: plastic_compaction
    signature: permanent strain after unloading that grows with the load
    fixed: [contact_law.normal=eepa, "interactions[0].eepa={plasticity_ratio: 0}"]
    parameters: [{key: "interactions[0].eepa.plasticity_ratio", low: 0, high: 0.6}]
    levels: 3
