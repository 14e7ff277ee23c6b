# The paper's first calibration (section 3.3): Hertz-Mindlin with JKR contact parameters of the clay
# clods against the measured stacking angle of 39.0 deg, by a rotatable central composite design
# (Table 5: 16 factorial + 8 axial at alpha = 2 + 6 centre runs) and a quadratic response surface.
#   rollsim calibrate scenes/calibration/stacking_angle_jkr.cal.yaml --jobs 4
# The factor keys are docs/scene-format.md's `interactions` entries, with [soil, soil] listed first and
# [soil, steel] second as in scenes/materials/paper_clay.yaml (the stacking box's materials file); the
# response key is the one the stacking box writes into summary.json. JKR needs `contact_law.cohesion: jkr`.
# Each run takes about 2 min on one core (two at once with jobs: 2 and OMP_NUM_THREADS=1).
# The design is replicated: every one of its 30 runs at 4 packing seeds (120 runs, then 4 to verify), because
# one setting's piles scatter by 8 to 20 deg of SD between packings (six centre runs of the paper's single
# design: 27.3 to 48.1 deg), more than the factors' effects; the fit takes its pure error from the replicates.
# The paper ran each point once (Table 5); rollsim's run of that, `replicates: 1`, is data/runs/stacking_ccd/,
# the replicated one data/runs/stacking_ccd_x4/ (docs/calibration-results.md):
#   OMP_NUM_THREADS=1 rollsim calibrate scenes/calibration/stacking_angle_jkr.cal.yaml -o data/runs/stacking_ccd_x4
name: stacking angle (Hertz-Mindlin with JKR), paper section 3.3
description: >
  Soil-soil static and rolling friction, soil-steel static friction and the JKR surface energy of the
  clods, calibrated so that the simulated pile angle matches the measured 39.0 deg.
scene: ../stacking_box.yaml
response: {key: lab.stacking_angle_deg, name: stacking_angle_deg}
target: {value: 39.0}
jobs: 2
set: {output.snapshot_interval_s: 1.0}   # a design run needs the final pile, not a film of it
factors:   # low and high are the paper's Table 3 levels -1 and +1
  - {name: mu_s_soil_soil, key: interactions.0.friction_static, low: 0.3, high: 0.9}
  - {name: mu_r_soil_soil, key: interactions.0.friction_rolling, low: 0.05, high: 0.15}
  - {name: mu_s_soil_steel, key: interactions.1.friction_static, low: 0.4, high: 0.6}
  - {name: surface_energy_J_m2, key: interactions.0.surface_energy_J_m2, low: 3.0, high: 9.0}
response_surface: {design: central_composite, alpha: rotatable, centre_points: 6, model: quadratic, replicates: 4}
optimize: {region: cube, alternatives: 5}
verify: {replicates: 4}      # as the paper repeats the test; it verified with one run (41.0 deg, +5.1 %)
bootstrap: {replicates: 1000, seed: 1}
