# The field run (docs/field-run.md): the seedbed finishing device (machines/seedbed_finisher.yaml) makes one pass over
# the rotary-tilled bed of bonded Table 1 clods that scenes/field_bed.yaml settled, and the finished seedbed is
# measured as the paper measured the field (Table 13): its flatness S_d from a pin board (10 mm pins at 10 mm pitch)
# across the bed on five cross-sections of the pass's steady part, before and after, and its firmness at 50 mm from
# the paper's penetrometer (6 mm cone, 0.01 m/s) at four points of the pressed track.
#   ./build/rollsim run scenes/field_bed.yaml -o out/field_bed      # once per bed seed: the settled bed, bed.h5
#   ./build/rollsim run scenes/field_run.yaml -o out/field_run
#   ./build/rollsim compare --seedbed out/field_run
# The bed is 0.36 m wide, so the pressure roller is a 0.3 m slice of the device's 0.6 m roller with the cone's large
# end at the slice's left end as on the full device, and the slice carries half the frame and hitch slider (as
# scenes/seedbed_finishing.yaml). The machine is placed clear of the clods standing out of the rough surface
# (`place_on: clear_of_soil`) and settles onto them while the tractor starts.
name: field_run
description: the seedbed finisher over the settled bed of Table 1 bonded clods; flatness and firmness as in Table 13
seed: 2024

time:
  step_s: auto
  safety_fraction: 0.1       # as the bed was settled (scenes/field_bed.yaml)
  duration_s: 0.01           # the bed is at rest: a short step before the pass

# a sphere that leaves it is removed and counted, as EDEM deletes particles leaving its domain: the driven roller
# throws the odd sphere at 5 m/s, which the first run of bed 2024 lost through the top 0.95 s in
domain: {lo_m: [-0.02, -0.02, -0.02], hi_m: [1.22, 0.38, 1.2], outside: remove}

contact_law:
  normal: hertz
  damping: hertz_restitution
  tangential: mindlin_no_slip
  rolling: cdt
  cohesion: jkr
  bond: parallel_bond
  bond_contact_radius_factor: 1.2

materials_file: materials/paper_clay.yaml

walls:   # the bed's bin (scenes/field_bed.yaml)
  - {name: floor, material: steel, shape: {type: plane, normal: [0, 0, 1]}}
  - {name: start_wall, material: steel, shape: {type: plane, normal: [1, 0, 0]}}
  - {name: end_wall, material: steel, shape: {type: plane, normal: [-1, 0, 0]}, position_m: [1.2, 0, 0]}
  - {name: side_right, material: steel, shape: {type: plane, normal: [0, 1, 0]}}
  - {name: side_left, material: steel, shape: {type: plane, normal: [0, -1, 0]}, position_m: [0, 0.36, 0]}

particles:
  - state_file: {file: ../out/field_bed/bed.h5, material: soil}

machine:
  file: ../machines/seedbed_finisher.yaml
  set:
    rollers/1/shape/length_m: 0.3                      # a 0.3 m slice of the pressure roller
    frame/mass_kg: 30.0                                # and half the frame and slider with it
    hitch/slider_mass_kg: 5.0
    rollers/0/position_m: [-0.35, 0.07125, -0.225]     # the cone's large end at the slice's left end (y = +0.15)
  # the hitch pivot: the pressure roller starts 0.25 m from the start wall, the cone 0.70 m. A quarter of a metre of
  # soil behind the driven roller: started 0.12 m from the wall (as the loose bed of scenes/seedbed_finishing.yaml),
  # the roller pushed the bonded clods back against the wall until two spheres there overlapped by a radius (0.2 s)
  pivot_m: [1.05, 0.18, auto]
  clearance_m: 0.002
  place_on: clear_of_soil
  duration_s: 0.8             # the cone's front (at 40 mm sinkage) reaches x = 1.16 m, before the end wall
  substeps: 10
  series_interval_s: 0.005
  steady_from_s: 0.4          # the tractor at speed from 0.2 s; the rollers settled into the soil by 0.4 s
  settle_after_s: 0.2         # then the bed rests without the machine: the soil the roller threw lands
  # five cross-sections of the pin board where the pressure roller has passed at speed (x 0.39 to 0.58 m)
  profiles:
    - {name: across_0.40, start_m: [0.40, 0.01, 0], end_m: [0.40, 0.35, 0]}
    - {name: across_0.44, start_m: [0.44, 0.01, 0], end_m: [0.44, 0.35, 0]}
    - {name: across_0.48, start_m: [0.48, 0.01, 0], end_m: [0.48, 0.35, 0]}
    - {name: across_0.52, start_m: [0.52, 0.01, 0], end_m: [0.52, 0.35, 0]}
    - {name: across_0.56, start_m: [0.56, 0.01, 0], end_m: [0.56, 0.35, 0]}

# firmness of the finished bed at rest: the paper's needle (6 mm, 0.01 m/s) at four points of the pressed track, at
# least 0.12 m behind where the pressure roller stopped. Each push takes the column within 50 mm of its point, held by
# a 20 mm shell of the bed's own spheres fixed where they lie (no side walls): cut to the crop with its clods kept
# whole and walled outside them, the column's loose edge slumped into the voids left between (its centre of mass at
# 0.14 to 0.44 m/s when the push started) and the needle met soil 87 mm below the surface or none. A push of 4200
# spheres takes 3 min on one core; the boundary is felt: within 30 mm the settled bed read 16 % more at 50 mm
measure:
  penetrometer:
    points_m: [[0.40, 0.12], [0.40, 0.24], [0.46, 0.12], [0.46, 0.24]]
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
  state_file: finished.h5     # the finished seedbed at rest, to measure again (rollsim measure) or pass over again
