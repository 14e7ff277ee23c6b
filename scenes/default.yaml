# A first scene to read: a bed of the paper's soil spheres settled under gravity in a steel box (the main job is
# scenes/field_validation.yaml, README).
# 5000 spheres of 10 mm are placed at random (no overlaps) in the upper part of an open-top steel box
# and fall; the run stops once the bed is at rest (kinetic energy below 0.1 mJ) and writes
# out/default/run.h5, run.xdmf and summary.json.
#   ./build/rollsim run scenes/default.yaml -o out/default
# Every key is explained in docs/scene-format.md; the material values are the paper's
# (docs/source-study.md): soil G = 1.2 MPa, nu = 0.38, 2680 kg/m^3; steel G = 70 GPa, nu = 0.3.
name: default
description: 5000 soil spheres (10 mm) settled in a 200 x 200 mm steel box
seed: 12345

time:
  step_s: auto              # 0.2 x the Rayleigh time of a 10 mm soil sphere (7.9e-4 s): 1.6e-4 s
  stop_when:
    kinetic_energy_below_J: 1.0e-4   # 7.0 kg of soil: a mean speed of about 5 mm/s
    check_every_s: 0.01
    min_time_s: 0.3         # the last spheres land after about 0.25 s
    max_time_s: 3.0

gravity_m_s2: [0, 0, -9.81]
domain: {lo_m: [-0.01, -0.01, -0.01], hi_m: [0.21, 0.21, 0.36]}
neighbor: {skin_m: 0.002}   # 0.4 radius: the falling spheres rebuild the list half as often as with 0.2

contact_law:
  normal: hertz
  damping: hertz_restitution
  tangential: mindlin_no_slip
  rolling: cdt

materials:
  soil:  {density_kg_m3: 2680, shear_modulus_Pa: 1.2e6, poisson_ratio: 0.38}
  steel: {density_kg_m3: 7850, shear_modulus_Pa: 7.0e10, poisson_ratio: 0.3}

interactions:
  - {pair: [soil, soil], restitution: 0.45, friction_static: 0.32, friction_rolling: 0.10}
  - {pair: [soil, steel], restitution: 0.40, friction_static: 0.51, friction_rolling: 0.15}

walls:
  - name: box
    material: steel
    shape: {type: box, size_m: [0.2, 0.2, 0.35], open_faces: [+z]}
    position_m: [0.1, 0.1, 0.175]   # the box's centre: the floor is at z = 0
    torque_reference_m: [0.1, 0.1, 0.0]

particles:
  - fill:
      region: {type: box, lo_m: [0.0, 0.0, 0.0], hi_m: [0.2, 0.2, 0.33]}
      sizes: [{diameter_m: 0.010}]
      count: 5000
      material: soil
      min_gap_m: 0.0005

output:
  snapshot_interval_s: 0.05
  series_interval_s: 0.001
