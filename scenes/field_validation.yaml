# The main job (README's first command): the field validation of Table 13 in one run, reduced to fit 10 minutes on
# two cores. The rotary-tilled bed of Table 1's bonded clods is poured and settled, the seedbed finishing device
# (machines/seedbed_finisher.yaml) makes its pass over it, the finished bed rests, and it is measured as the paper
# measured the field: flatness S_d from a pin board (10 mm pins at 10 mm pitch) across five cross-sections of the
# pass's steady part, before and after, and firmness at 50 mm from the paper's penetrometer (6 mm cone, 0.01 m/s).
#   ./build/rollsim run scenes/field_validation.yaml -o out/field_validation
#   ./build/rollsim compare --seedbed out/field_validation
#
# What it leaves out of the full field run (scenes/field_bed.yaml, then scenes/field_run.yaml, four bed seeds:
# docs/field-run.md): one bed (one seed), not four, so no sd; half the width (0.18 m: a 0.15 m slice of the pressure
# roller behind the cone's 0.16 m, where the full run's 0.3 m slice has half its width behind the cone); a bed
# 0.15 m deep, not 0.2 (the floor's share of the roller's load is in the summary: machine.bodies.*.floor_share);
# 0.1 s of rest after the pass, not 0.2; one penetrometer point, not four. The clods, the bonds, the soil's values,
# the machine, its speeds and the pass are the full run's.
name: field_validation
description: Table 13 in one run - a bed of Table 1 bonded clods settled, the seedbed finisher's pass, flatness and firmness
seed: 2024

time:
  step_s: auto
  safety_fraction: 0.1       # 0.1 T_R: a JKR bed rings in rotation at 0.2 T_R and does not come to rest (docs/clods.md)
  stop_when:
    kinetic_energy_below_J: 6.0e-4   # ~1e-5 of the bed's weight (about 0.42 kN) times its depth, as field_bed.yaml
    check_every_s: 0.02
    min_time_s: 0.4                  # the loose bed starts at rest: no stop before it has fallen
    max_time_s: 2.0

# a sphere that leaves it is removed and counted, as EDEM deletes particles leaving its domain (the driven roller
# throws the odd sphere at 5 m/s)
domain: {lo_m: [-0.02, -0.02, -0.02], hi_m: [1.22, 0.20, 1.0], outside: remove}

contact_law:
  normal: hertz
  damping: hertz_restitution
  tangential: mindlin_no_slip
  rolling: cdt
  cohesion: jkr
  bond: parallel_bond
  bond_formation_time_s: 0.0        # the clods are bonded as placed
  bond_contact_radius_factor: 1.2   # the paper's contact radius, 1.2 x the sphere's

materials_file: materials/paper_clay.yaml   # the paper's values until rollsim's calibrations replace them

walls:   # the bin [0, 1.2] x [0, 0.18], floor at z = 0
  - {name: floor, material: steel, shape: {type: plane, normal: [0, 0, 1]}}
  - {name: start_wall, material: steel, shape: {type: plane, normal: [1, 0, 0]}}
  - {name: end_wall, material: steel, shape: {type: plane, normal: [-1, 0, 0]}, position_m: [1.2, 0, 0]}
  - {name: side_right, material: steel, shape: {type: plane, normal: [0, 1, 0]}}
  - {name: side_left, material: steel, shape: {type: plane, normal: [0, -1, 0]}, position_m: [0, 0.18, 0]}

particles:
  - soil_bed:   # as scenes/field_bed.yaml: Table 1 by volume, the three large classes bonded clods
      size_table: ../data/paper/table1_clod_size_distribution.csv
      classes:
        - {size_class: "<=10", fines: true}
        - {size_class: "10-29", fines: true}
        - {size_class: "30-69", clod: {shape: sphere, diameter_m: 0.05}}
        - {size_class: "70-109", clod: {shape: sphere, diameter_m: 0.09}}
        - {size_class: "110-150", clod: {shape: sphere, diameter_m: 0.13}}
      bin_m: [1.2, 0.18, 0.15]
      bed_solid_fraction: 0.5
      loose_solid_fraction: 0.3
      sphere_diameter_m: 0.010
      clod_kind: bonded
      templates_per_class: 2
      template_cache_dir: ../out/clod_templates
      template_library_dir: ../data/clod_templates   # the shipped templates (data/clod_templates/README.md), read first
      material: soil

machine:
  file: ../machines/seedbed_finisher.yaml
  set:
    rollers/1/shape/length_m: 0.15                     # a 0.15 m slice of the 0.6 m pressure roller
    frame/mass_kg: 15.0                                # and a quarter of the frame and slider with it
    hitch/slider_mass_kg: 2.5
    rollers/0/position_m: [-0.35, -0.00375, -0.225]    # the cone's large end at the slice's left end (y = +0.075)
  pivot_m: [1.05, 0.09, auto]   # the pressure roller starts 0.25 m from the start wall, the cone 0.70 m (field_run.yaml)
  clearance_m: 0.002
  place_on: clear_of_soil       # the clods stand out of the rough surface
  duration_s: 0.8
  substeps: 10
  series_interval_s: 0.005
  steady_from_s: 0.4            # the tractor at speed from 0.2 s; the rollers settled into the soil by 0.4 s
  settle_after_s: 0.1           # then the bed rests without the machine: the soil the roller threw lands
  profiles:                     # where the pressure roller has passed at speed
    - {name: across_0.40, start_m: [0.40, 0.01, 0], end_m: [0.40, 0.17, 0]}
    - {name: across_0.44, start_m: [0.44, 0.01, 0], end_m: [0.44, 0.17, 0]}
    - {name: across_0.48, start_m: [0.48, 0.01, 0], end_m: [0.48, 0.17, 0]}
    - {name: across_0.52, start_m: [0.52, 0.01, 0], end_m: [0.52, 0.17, 0]}
    - {name: across_0.56, start_m: [0.56, 0.01, 0], end_m: [0.56, 0.17, 0]}

# firmness of the finished bed at rest in the pressed track, as scenes/field_run.yaml measures it (a 50 mm column
# held by a 20 mm shell of the bed's own spheres fixed where they lie)
measure:
  penetrometer:
    points_m: [[0.40, 0.09]]
    material: steel
    speed_m_s: 0.01
    # Table 13's firmness at 50 mm as the hand instrument reads it, at the cone base's depth
    # (lab.firmness_kPa_at_cone_base_depth_mm.50, `rollsim compare --seedbed RUN --depth cone_base`): the tip
    # 72.4 mm below the surface, so the push goes 75 mm below it; the tip's reading 50 mm below first contact
    # (lab.firmness_50mm_kPa) is on the way, the same samples as before
    depth_m: 0.075
    depth_from: surface
    crop_half_width_m: 0.05
    frozen_shell_m: 0.02
    rest_s: 0.05

output:
  snapshot_interval_s: 0.1
  series_interval_s: 0.005
  state_file: finished.h5     # the finished seedbed at rest, to measure again (rollsim measure)
