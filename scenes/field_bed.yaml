# The field's seedbed before the finisher passes (issue: the field run; docs/field-run.md): rotary-tilled clay as
# the paper's Table 1 clods, the three large classes bonded clods of 50, 90 and 130 mm of 10 mm spheres, the two
# small ones loose 10 mm spheres, poured loose into a 1.2 x 0.36 m steel bin for a bed 0.2 m deep (solid fraction
# 0.5) and settled under gravity. Its surface is what the pour leaves: clods standing out, nothing levelled.
#
# Why this size: 1.2 m long for the machine's pass (the cone roller leads the pressure roller by 0.45 m and the
# tractor travels 0.47 m in the pass's second); 0.36 m wide for a 0.30 m slice of the 0.6 m pressure roller with
# its cone (the device is symmetric about its middle: the slice is half of it); 0.2 m deep so that the 40 mm
# sinkage and the firmness reading at 50 mm sit on at least one 130 mm clod of soil above the floor (the floor's
# share of the roller's load is in docs/field-run.md).
#
# The soil's values come from materials/paper_clay.yaml (the paper's until rollsim's calibrations replace them).
# The settled bed is written to bed.h5 for the pass (scenes/seedbed_finishing.yaml reads it):
#   ./build/rollsim run scenes/field_bed.yaml -o out/field_bed
name: field_bed
description: the paper's rotary-tilled bed of Table 1 bonded clods settled in a 1.2 x 0.36 x 0.2 m steel bin
seed: 2024

time:
  step_s: auto
  safety_fraction: 0.1       # 0.1 T_R: a JKR bed rings in rotation at 0.2 T_R and does not come to rest (docs/clods.md)
  stop_when:
    kinetic_energy_below_J: 2.0e-3   # ~1e-5 of the bed's weight (about 1.1 kN) times its depth
    check_every_s: 0.02
    min_time_s: 0.4                  # the loose bed starts at rest: no stop before it has fallen
    max_time_s: 2.0

domain: {lo_m: [-0.02, -0.02, -0.02], hi_m: [1.22, 0.38, 1.2]}

contact_law:
  normal: hertz
  damping: hertz_restitution
  tangential: mindlin_no_slip
  rolling: cdt
  cohesion: jkr
  bond: parallel_bond
  bond_formation_time_s: 0.0        # the clods are bonded as placed
  bond_contact_radius_factor: 1.2   # the paper's contact radius, 1.2 x the sphere's

materials_file: materials/paper_clay.yaml

walls:   # the bin [0, 1.2] x [0, 0.36], floor at z = 0, as scenes/seedbed_finishing.yaml's box
  - {name: floor, material: steel, shape: {type: plane, normal: [0, 0, 1]}}
  - {name: start_wall, material: steel, shape: {type: plane, normal: [1, 0, 0]}}
  - {name: end_wall, material: steel, shape: {type: plane, normal: [-1, 0, 0]}, position_m: [1.2, 0, 0]}
  - {name: side_right, material: steel, shape: {type: plane, normal: [0, 1, 0]}}
  - {name: side_left, material: steel, shape: {type: plane, normal: [0, -1, 0]}, position_m: [0, 0.36, 0]}

particles:
  - soil_bed:
      size_table: ../data/paper/table1_clod_size_distribution.csv
      classes:
        - {size_class: "<=10", fines: true}
        - {size_class: "10-29", fines: true}
        - {size_class: "30-69", clod: {shape: sphere, diameter_m: 0.05}}
        - {size_class: "70-109", clod: {shape: sphere, diameter_m: 0.09}}
        - {size_class: "110-150", clod: {shape: sphere, diameter_m: 0.13}}
      bin_m: [1.2, 0.36, 0.2]
      bed_solid_fraction: 0.5
      loose_solid_fraction: 0.3
      sphere_diameter_m: 0.010
      clod_kind: bonded
      templates_per_class: 2
      template_cache_dir: ../out/clod_templates
      template_library_dir: ../data/clod_templates   # the shipped templates (data/clod_templates/README.md), read first
      material: soil

output:
  snapshot_interval_s: 0.25
  series_interval_s: 0.005
  fields: [position, radius, id, velocity, body]
  state_file: bed.h5
