# The paper's stacking (repose) test (docs/source-study.md; its section 2.2.3): a steel box 400 x 350 x 400 mm filled with
# the soil's clods as rigid multi-sphere bodies (Table 1 sizes: 50/90/130 mm clods of 10 mm spheres, fines
# loose), a baffle plate 440 x 400 mm forming its +x side lifted at 0.05 m/s, the clods running out onto the
# base plate (1000 x 1200 mm: the floor here is an unbounded plane, and the domain leaves room for a clod
# that rolls off it). The
# run stops when the pile is at rest (kinetic-energy criterion), then measures the angle as the paper does:
# the side view's boundary points, a least-squares line, atan of its slope (measure.stacking_angle).
#   ./build/rollsim run scenes/stacking_box.yaml
# writes lab/pile_boundary.csv, lab/pile_side_view.svg and summary.json's lab.stacking_angle_deg
# (rollsim compare --stacking out/stacking_box). The box's walls (and the baffle) reach 1.0 m so that the loose
# clods, placed above the box before they fall (soil_bed: loose solid fraction 0.35, about 0.7 m tall), fall into
# it; the box is filled to its rim (0.4 m) and the baffle is lifted once they have settled.
# The fill: the soil_bed counts its spheres from bin_m and bed_solid_fraction, and rigid Table 1 clods settle in
# this narrow box at a bulk solid fraction of about 0.355 (mean top of 20 mm columns: 0.422 m for a count made for
# 0.3 m at 0.5, 0.303 m for one made for 0.3 m at 0.355; seed 2024), so the count is made for 0.4 m at 0.355.
# The fill settles within 0.5 s (its mean top changed by less than 2 mm from 0.5 s to 1.5 s), so the baffle
# starts at 0.8 s. The run stops once the baffle touches no sphere (it has released the soil, whatever height
# the clods sticking out of the fill reach) and the kinetic energy is below 1e-3 J.
# The soil's values are in scenes/materials/paper_clay.yaml (mu_s 0.32, mu_r 0.10 soil-soil, mu_s 0.51 soil-steel,
# JKR 5.5 J/m^2: the paper's calibration until rollsim's own replaces them); its bonds are not used here.
name: stacking_box
description: the paper's stacking test, rigid Table 1 clods in a 400 x 350 x 400 mm box, baffle lifted at 0.05 m/s
seed: 2024

time:
  step_s: auto
  safety_fraction: 0.1        # as the paper's JKR bed (docs/clods.md)
  stop_when:
    kinetic_energy_below_J: 1.0e-3
    check_every_s: 0.05
    released_by_wall: baffle  # not while the baffle still holds a sphere (it starts at 0.8 s)
    max_time_s: 15.0

# The base plate and room around it: a fine has rolled 1.2 m sideways off the plate (seed 2025), and a design
# run that stops on a sphere outside the domain is lost, so one that gets out is removed. The cell grid covers
# only the spheres' bounding box: the room costs nothing until a sphere goes far (its cells then grow, within 64
# cells per sphere: 11 mm still with one 4 m off).
# The Verlet skin: half a sphere diameter. The default (a fifth of the radius, 1 mm) rebuilt the neighbour lists every
# 4 steps while the fill fell in and every 23 steps over a whole run (6658 rebuilds in 152 356 steps), and the
# rebuild was 39 % of the time (perf, 1 thread): with few contacts per sphere (0.3 to 0.4: most are inside their
# clods) listing pairs costs more than evaluating them. Measured on the first 0.4 s (5058 steps, 1 thread, with the
# calibration running on the other core): skin 1 / 2 / 4 / 6 / 8 mm, 1231 / 656 / 338 / 228 / 173 rebuilds, 28.1 /
# 19.2 / 14.3 / 13.7 / 14.6 s of CPU. A larger skin lists more pairs but loses none: the physics is the same.
neighbor: {skin_m: 0.005}

domain: {lo_m: [-3.0, -3.0, -0.02], hi_m: [4.0, 3.35, 1.1], outside: remove}   # a sphere that gets out is removed, as in EDEM

# A rigid clod of the paper's soft soil (G = 1.2 MPa) weighs up to 1.3 kg on 10 mm spheres: a fine caught
# between it and the plate carries the clod's weight on one contact (Hertz: 0.6 r at rest, more in the
# landing), and a clod landing on another at 1 m/s gives a single contact more than the sphere's radius. The
# default blow-up limit (the smaller radius) is for free spheres; the kinetic-energy jump check stays.
# The checks every 100 steps (8 ms), not 10: each check copies the particles for the error report and weighs the
# system's energy, 4 % of this scene's step at 10 (perf, the flow after the baffle lifts); they only watch.
checks: {max_overlap_fraction: 2.0, check_every_steps: 100}

# EDEM's rolling friction with each clod member's own arm (rolling_arm: sphere_centre): EDEM's help leaves open
# whether a multi-sphere particle's element contact takes the particle's centre of mass or the element's; at the
# paper's EDEM-calibrated values (its EDEM pile 41.0 deg) four seeds stand at 39.5, 39.7, 45.0 and 20.4 deg with
# the element's arm and at 82.3, 80.3, 70.6 and 53.4 deg with the clod's (docs/calibration-results.md, "The
# standing block was creeping"), so this test takes the element's.
contact_law: {normal: hertz, damping: hertz_restitution, tangential: mindlin_no_slip, rolling: cdt, cohesion: jkr, rolling_arm: sphere_centre}

materials_file: materials/paper_clay.yaml   # soil and steel, friction and JKR (the calibration sets interactions.0/1)

walls:   # the box [0, 0.4] x [0, 0.35], the baffle its +x face
  - {name: base_plate, material: steel, shape: {type: plane, normal: [0, 0, 1]}}
  - {name: back, material: steel, shape: {type: plate, size_m: [0.35, 1.0], normal: [1, 0, 0], axis_u: [0, 1, 0]}, position_m: [0, 0.175, 0.5]}
  - {name: side_right, material: steel, shape: {type: plate, size_m: [0.4, 1.0], normal: [0, 1, 0], axis_u: [1, 0, 0]}, position_m: [0.2, 0, 0.5]}
  - {name: side_left, material: steel, shape: {type: plate, size_m: [0.4, 1.0], normal: [0, 1, 0], axis_u: [1, 0, 0]}, position_m: [0.2, 0.35, 0.5]}
  - name: baffle             # 440 mm wide, lifted at 0.05 m/s from 0.8 s (the clods have fallen and settled)
    material: steel
    shape: {type: plate, size_m: [0.44, 1.0], normal: [1, 0, 0], axis_u: [0, 1, 0]}
    position_m: [0.4, 0.175, 0.5]
    motion: {velocity_m_s: [0, 0, 0.05], start_s: 0.8}

particles:
  - soil_bed:
      size_table: ../data/paper/table1_clod_size_distribution.csv
      classes:
        - {size_class: "<=10", fines: true}
        - {size_class: "10-29", fines: true}
        - {size_class: "30-69", clod: {shape: sphere, diameter_m: 0.05}}
        - {size_class: "70-109", clod: {shape: sphere, diameter_m: 0.09}}
        - {size_class: "110-150", clod: {shape: sphere, diameter_m: 0.13}}
      bin_m: [0.4, 0.35, 0.4]          # the box, filled to its rim
      bed_solid_fraction: 0.355        # as these clods settle in this box (see the top of this file)
      loose_solid_fraction: 0.35       # the densest loose arrangement: the lowest fall
      sphere_diameter_m: 0.010
      clod_kind: rigid          # the paper's stacking test: rigid multi-sphere clods
      templates_per_class: 2
      template_cache_dir: ../out/clod_templates   # packed once (70 to 90 s on one core), read back by later runs
      template_library_dir: ../data/clod_templates   # the shipped templates (data/clod_templates/README.md), read first
      material: soil

# The angle as the paper takes it from its photograph: a line through points along the pile's outer contour
# (fit_points: contour), so that where the soil stands as a block its face is in the fit, as it is in the
# picture; the band starts no lower than the largest clod's diameter (130 mm), so that the apron of clods lying
# one deep on the plate beyond the pile is not taken for its face; only the flank the baffle opened (+x) is a
# flank: left of the crest the fill stands against the box's back wall (docs/lab.md, "The measuring rule").
measure:
  stacking_angle: {column_width_m: 0.02, x_min_m: 0.0, flanks: right, fit_points: contour, min_flank_height_m: 0.13}

output:
  snapshot_interval_s: 0.5
  series_interval_s: 0.01
  fields: [position, radius, id, velocity, body]
  state_file: bed_end.h5     # the pile at rest: scenes/stacking_measure.yaml measures it again
