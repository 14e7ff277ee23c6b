# The discrepancy loop on the paper's field run (Table 13): the main job is the baseline; the candidates are
# the effects that can act on a bed of loose cohesive spheres (no bonds in this bed): plastic compaction
# (EEPA with JKR's pull-off), which keeps what the rollers press, and moisture through the surface energy.
# Each is fitted on the flatness after the pass and judged on the firmness at 50 mm, which the fit never
# sees. Every evaluation is one run of the main job (about 5 min on one core); 9 in all.
#   OMP_NUM_THREADS=1 ./build/rollsim discrepancy scenes/studies/field_discrepancy.yaml -o out/discrepancy_field --jobs 2
study: field_residuals.yaml
hold_out: {column: quantity, values: [firmness_at_50mm]}
candidates:
  - name: plastic_compaction
    signature: "a bed that stays pressed after the roller, flatter and firmer than an elastic one"
    fixed:
      - contact_law.normal=eepa
      - contact_law.cohesion=none                 # EEPA has its own adhesive branch
      - "interactions[0].surface_energy_J_m2=0"
      - "interactions[0].eepa={plasticity_ratio: 0.0, pull_off_force_N: 0.065}"   # |f0| = 1.5 pi gamma R*: JKR's pull-off at 5.5 J/m^2
    parameters:
      - {key: "interactions[0].eepa.plasticity_ratio", low: 0.0, high: 0.7}
    levels: 3
  - name: moisture
    signature: "a bias of one sign in both quantities (the whole bed's cohesion changes together)"
    fixed:
      - "interactions[0].moisture={water_content: 0.256, reference_water_content: 0.256, surface_energy_slope_per_pct: 0.1}"
    parameters:
      - {key: "interactions[0].moisture.water_content", low: 0.256, high: 0.356}   # surface energy x 1 to 2
    levels: 3
penalty_per_parameter: 0.1
min_improvement: 0.25
