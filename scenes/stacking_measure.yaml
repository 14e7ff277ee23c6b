# Measures the stacking angle of a pile that scenes/stacking_box.yaml left (its output.state_file, bed_end.h5)
# without running the test again: the state is loaded, stepped for 5 steps, and measure.stacking_angle reads
# it, so a changed measuring rule or option can be applied to finished runs:
#   ./build/rollsim run scenes/stacking_measure.yaml -o out/stacking_measured \
#       --set particles[0].state_file.file=../out/stacking_box/bed_end.h5
name: stacking_measure
description: the stacking angle of a finished stacking_box run, measured again from its final state
seed: 2024

time:
  step_s: auto
  safety_fraction: 0.1
  duration_s: 0.0004

# The base plate and room around it: a fine has rolled 1.2 m sideways off the plate (seed 2025), and a design
# run that stops on a sphere outside the domain is lost, so one that gets out is removed. The cell grid covers
# only the spheres' bounding box: the room costs nothing until a sphere goes far (its cells then grow, within 64
# cells per sphere: 11 mm still with one 4 m off).
domain: {lo_m: [-3.0, -3.0, -0.02], hi_m: [4.0, 3.35, 1.1], outside: remove}   # a sphere that gets out is removed, as in EDEM

# A rigid clod of the paper's soft soil (G = 1.2 MPa) weighs up to 1.3 kg on 10 mm spheres: a fine caught
# between it and the plate carries the clod's weight on one contact (Hertz: 0.6 r at rest, more in the
# landing), and a clod landing on another at 1 m/s gives a single contact more than the sphere's radius. The
# default blow-up limit (the smaller radius) is for free spheres; the kinetic-energy jump check stays.
checks: {max_overlap_fraction: 2.0}

contact_law: {normal: hertz, damping: hertz_restitution, tangential: mindlin_no_slip, rolling: cdt, cohesion: jkr, rolling_arm: sphere_centre}   # as scenes/stacking_box.yaml

materials_file: materials/paper_clay.yaml   # soil and steel, friction and JKR (the calibration sets interactions.0/1)

walls:   # the box [0, 0.4] x [0, 0.35], the baffle its +x face
  - {name: base_plate, material: steel, shape: {type: plane, normal: [0, 0, 1]}}
  - {name: back, material: steel, shape: {type: plate, size_m: [0.35, 1.0], normal: [1, 0, 0], axis_u: [0, 1, 0]}, position_m: [0, 0.175, 0.5]}
  - {name: side_right, material: steel, shape: {type: plate, size_m: [0.4, 1.0], normal: [0, 1, 0], axis_u: [1, 0, 0]}, position_m: [0.2, 0, 0.5]}
  - {name: side_left, material: steel, shape: {type: plate, size_m: [0.4, 1.0], normal: [0, 1, 0], axis_u: [1, 0, 0]}, position_m: [0.2, 0.35, 0.5]}

particles:
  - state_file: {file: ../out/stacking_box/bed_end.h5, material: soil}

# The angle as the paper takes it from its photograph: a line through points along the pile's outer contour
# (fit_points: contour), so that where the soil stands as a block its face is in the fit, as it is in the
# picture; the band starts no lower than the largest clod's diameter (130 mm), so that the apron of clods lying
# one deep on the plate beyond the pile is not taken for its face; only the flank the baffle opened (+x) is a
# flank: left of the crest the fill stands against the box's back wall (docs/lab.md, "The measuring rule").
measure:
  stacking_angle: {column_width_m: 0.02, x_min_m: 0.0, flanks: right, fit_points: contour, min_flank_height_m: 0.13}

output:
  series_interval_s: 0.01
  fields: [position, radius, id, velocity, body]
