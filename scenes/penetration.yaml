# The paper's cone-penetrometer firmness test (docs/source-study.md; its section 2.2.4): one bonded clod of 10 mm spheres
# with the calibrated bonds rests on a steel plate; a conical steel needle of radius 6 mm is pushed down into it
# at 0.01 m/s; firmness P = F / (pi r^2) against depth, with the values at 5, 10, 20, 30 and 50 mm (Table 2) in
# summary.json's lab and the curve against the paper's points in lab/firmness_curve.svg.
#   ./build/rollsim run scenes/penetration.yaml
#   ./build/rollsim compare --penetration out/penetration
# One key selects the clod (90 mm here): the bin, the bed (one clod: soil_bed.one_clod), the label
# lab.block_diameter_mm and Table 2's column follow from it. For the 50 mm clod:
#   ./build/rollsim run scenes/penetration.yaml -o out/penetration_50 \
#     --set 'particles[0].soil_bed.classes[0].clod.diameter_m=0.05'
# The seed turns the clod (its orientation on the plate), so repeats at seeds 2024, 2025, ... put the needle into
# different parts of its packing, as the lab's four penetrations of four clods. The clod settles on the plate for
# 0.3 s; the needle goes in at its top (at_m: highest: a round clod may roll a little on the plate). at_m:
# centre_of_mass pushes it at its middle instead, as a hand tester does: on 10 mm spheres the highest sphere is 6 to
# 12 mm off the 90 mm clod's centre, and the readings move by more than the calibration's target with it
# (docs/calibration-results.md, "Where the needle goes in"); every committed chain ran with highest.
name: penetration
description: cone penetrometer (6 mm, 0.01 m/s) into one bonded 90 mm clod on a steel plate
seed: 2024

# auto: half the critical step of the stiffest bond (0.096 T_R with the paper's bonds: a sphere with 12 bonds
# turns at 0.193 T_R's limit, and the push blew up at 0.2 T_R), or 0.2 T_R where the bonds are softer
time:
  step_s: auto
  # the clod is set down on the plate and the test starts once it is at rest: its centre of mass slower than a
  # tenth of the needle (whatever its size) at every check for 0.05 s; a stiff bonded clod rings on its few
  # plate contacts for a while, and passes through slow moments at its turning points. Not the spheres' RMS speed:
  # a few spheres held by a bond alone, where no contact damps them, ring on undamped (EDEM's bonds have no damping)
  # and kept it above 1 mm/s to the 3 s limit in a settled clod of 5 mm spheres (two spheres at 58 and 21 mm/s held
  # 90 % of its sum m v^2; the clod's centre of mass at 0.04 mm/s)
  stop_when: {bulk_speed_below_m_s: 0.001, check_every_s: 0.005, hold_s: 0.05, min_time_s: 0.05, max_time_s: 3.0}

# The clod lies alone on the plate, as in the paper (no side walls: measure.penetrometer.side_walls auto); a piece
# the needle breaks off may roll away across the plate, and one that leaves this room is removed, as EDEM does.
domain: {lo_m: [-0.3, -0.3, -0.02], hi_m: [0.45, 0.45, 0.4], outside: remove}

contact_law:
  normal: hertz
  damping: hertz_restitution
  tangential: mindlin_no_slip
  rolling: cdt
  cohesion: jkr
  bond: parallel_bond
  bond_formation_time_s: 0.0
  bond_contact_radius_factor: 1.2

materials_file: materials/paper_clay.yaml   # the paper's soil and steel, friction, JKR and bonds in one place

walls:
  - {name: plate, material: steel, shape: {type: plane, normal: [0, 0, 1]}}

particles:
  - soil_bed:
      size_table: one_clod.csv
      one_clod: true                  # the bed is one clod; its bin (diameter + 50 mm across) follows from its size
      one_clod_face: random           # turned by the seed; flattest: set down on its flattest face (docs/scene-format.md)
      classes:
        - {size_class: clod, clod: {shape: sphere, diameter_m: 0.09}}   # the one key of the clod's size
      loose_solid_fraction: 0.2
      sphere_diameter_m: 0.010
      clod_kind: bonded
      templates_per_class: 1
      template_cache_dir: ../out/clod_templates   # packed once per clod size, read back by later runs
      template_library_dir: ../data/clod_templates   # the shipped templates (data/clod_templates/README.md), read first
      material: soil

measure:
  penetrometer: {at_m: highest, material: steel, speed_m_s: 0.01, depth_m: 0.06}   # the clod's top
  # column auto: Table 2's column of the clod's size (block_90mm_kPa here); lab.block_diameter_mm is the clod's
  measured_firmness: {file: ../data/paper/table2_firmness_vs_depth.csv, column: auto}

output:
  series_interval_s: 0.005
  fields: [position, radius, id, velocity, body]
