# The paper's tilled-soil bed (docs/source-study.md; its section 2.2.2 and Table 1): rotary-tilled clay as the five
# size classes of Table 1 by volume, the three large ones as bonded clods of 50, 90 and 130 mm (their median
# diameters) packed with 10 mm spheres by particle replacement, the two small ones as loose 10 mm spheres.
# The paper's calibrated soil: Hertz-Mindlin + CDT rolling + JKR (5.5 J/m^2) between clods, parallel bonds
# inside them (S_n = 2.1e6, S_t = 2.2e6 N/m^3, sigma_c = tau_c = 0.55 MPa, R_B = 12 mm, contact radius 1.2 r).
# A 0.6 x 0.4 m steel bin is filled for a bed 0.15 m deep (solid fraction 0.5), the loose clods and fines fall
# and settle, and the settled bed is written to bed.h5 for later runs (a `state_file` particle source).
#   ./build/rollsim run scenes/paper_bed.yaml
# Measured figures (spheres, clods, bonds, settled depth, wall time): docs/clods.md.
name: paper_bed
description: the paper's Table 1 bed of bonded 50/90/130 mm clods and 10 mm fines in a 0.6 x 0.4 x 0.15 m bin
seed: 2024

time:
  step_s: auto
  safety_fraction: 0.1       # 0.1 T_R: a JKR bed rings in rotation at 0.2 T_R and does not come to rest (docs/clods.md)
  stop_when:
    kinetic_energy_below_J: 1.0e-3   # ~1e-5 of the bed's weight (470 N) times its depth
    check_every_s: 0.02
    min_time_s: 0.4                  # the loose bed starts at rest: no stop before it has fallen
    max_time_s: 2.5

domain: {lo_m: [-0.02, -0.02, -0.02], hi_m: [0.62, 0.42, 0.8]}

contact_law:
  normal: hertz
  damping: hertz_restitution
  tangential: mindlin_no_slip
  rolling: cdt
  cohesion: jkr
  bond: parallel_bond
  bond_formation_time_s: 0.0        # the clods are bonded as placed
  bond_contact_radius_factor: 1.2   # the paper's contact radius, 1.2 x the sphere's

materials_file: materials/paper_clay.yaml   # the paper's soil and steel, friction, JKR and bonds in one place

walls:   # the bin [0, 0.6] x [0, 0.4], floor at z = 0
  - {name: floor, material: steel, shape: {type: plane, normal: [0, 0, 1]}}
  - {name: x0, material: steel, shape: {type: plane, normal: [1, 0, 0]}}
  - {name: x1, material: steel, shape: {type: plane, normal: [-1, 0, 0]}, position_m: [0.6, 0, 0]}
  - {name: y0, material: steel, shape: {type: plane, normal: [0, 1, 0]}}
  - {name: y1, material: steel, shape: {type: plane, normal: [0, -1, 0]}, position_m: [0, 0.4, 0]}

particles:
  - soil_bed:
      size_table: ../data/paper/table1_clod_size_distribution.csv
      classes:
        - {size_class: "<=10", fines: true}
        - {size_class: "10-29", fines: true}
        - {size_class: "30-69", clod: {shape: sphere, diameter_m: 0.05}}
        - {size_class: "70-109", clod: {shape: sphere, diameter_m: 0.09}}
        - {size_class: "110-150", clod: {shape: sphere, diameter_m: 0.13}}
      bin_m: [0.6, 0.4, 0.15]
      bed_solid_fraction: 0.5
      loose_solid_fraction: 0.25
      sphere_diameter_m: 0.010
      clod_kind: bonded
      templates_per_class: 2
      template_cache_dir: ../out/clod_templates   # packed once (about 40 s on one core), read back by later runs
      template_library_dir: ../data/clod_templates   # the shipped templates (data/clod_templates/README.md), read first
      material: soil

output:
  snapshot_interval_s: 0.25
  series_interval_s: 0.005
  fields: [position, radius, id, velocity, body]
  state_file: bed.h5
