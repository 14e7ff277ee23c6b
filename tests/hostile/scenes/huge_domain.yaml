name: hostile
time: {step_s: 1.0e-4, duration_s: 0.001}
domain: {lo: [0, 0, 0], hi: [1.0e300, 1.0e300, 1.0e300]}
materials:
  soil: {density_kg_m3: 2680, shear_modulus_Pa: 1.2e6, poisson_ratio: 0.38}
interactions:
  - pair: [soil, soil]
    restitution: 0.45
    friction_static: 0.32
    friction_rolling: 0.10
particles:
  - fill:
      region: {type: box, lo: [0, 0, 0], hi: [0.1, 0.1, 0.1]}
      sizes:
        - radius_m: 0.005
      count: 10
      material: soil
