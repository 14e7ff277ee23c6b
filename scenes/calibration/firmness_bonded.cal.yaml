# The paper's second calibration (section 3.4): Hertz-Mindlin with bonding parameters of a clod against
# its measured firmness at 30 mm penetration, 201.6 kPa: Plackett-Burman screening of five bond
# parameters in 12 runs (Table 7, six dummy columns), steepest ascent of the significant ones from their
# low levels in steps of half the range (Table 9), then a Box-Behnken design around the path run nearest
# the target (Table 10) and a quadratic response surface. The non-significant strengths stay at their
# centre, as in the paper (its X7, X8 at 0.55 MPa).
#   rollsim calibrate scenes/calibration/firmness_bonded.cal.yaml --jobs 4
# The factor keys are the [soil, soil] pair's `bond` values of docs/scene-format.md ("interactions",
# "bond"), with that pair listed first in the scene; the response key is the one the penetrometer writes
# into summary.json. tests/app/shipped_cal_files_test.cpp runs this file end to end on a reduced clod.
name: clod firmness (Hertz-Mindlin with bonding), paper section 3.4
description: >
  Bond normal and tangential stiffness, normal and tangential strength and bond radius, screened and
  calibrated so that the simulated cone firmness at 30 mm depth matches the measured 201.6 kPa.
scene: ../penetration.yaml
response: {key: lab.firmness_kPa_at_depth_mm.30, name: firmness_kPa}
target: {value: 201.6}
jobs: 2
# The levels are rollsim's own, not the paper's Table 3 (S_n, S_t 1e6 to 7e6 N/m^3, strengths 0.1 to 1 MPa, R_B
# 11 to 15 mm): with those no bond can break (a stretch of 0.1 to 1 m, ten times the needle's load), and the
# clod is an elastic ball whatever the strengths (docs/contact-models.md, "Bonds that break under the needle").
# Here a bond is a few times as stiff as the spheres' Hertz contact, breaks at a stretch of about 0.07 to 7 mm
# under one to ten newtons, and its disc is no wider than the 5 mm sphere; the measured 90 mm curve lies
# between the strengths 3e4 and 1e5 Pa at S 1e8 and R_B 4 mm. The paper's values stay runnable in
# scenes/materials/paper_clay.yaml.
factors:   # levels -1 and +1, in SI units
  - {name: bond_kn_N_m3, key: interactions.0.bond.normal_stiffness_N_m3, low: 3.0e7, high: 3.0e8}
  - {name: bond_kt_N_m3, key: interactions.0.bond.shear_stiffness_N_m3, low: 3.0e7, high: 3.0e8}
  - {name: bond_sigma_n_Pa, key: interactions.0.bond.normal_strength_Pa, low: 2.0e4, high: 2.0e5}
  - {name: bond_sigma_t_Pa, key: interactions.0.bond.shear_strength_Pa, low: 2.0e4, high: 2.0e5}
  - {name: bond_radius_m, key: interactions.0.bond.disc_radius_m, low: 0.003, high: 0.005}
screening: {design: plackett_burman, runs: 12, significance: 0.05}
steepest_ascent: {points: 5, step: 0.5, origin: low}
response_surface: {design: box_behnken, centre_points: 5, model: quadratic}
optimize: {region: cube, alternatives: 5}
# Table 12: the calibrated bonds verified on each clod size against its own measurement at 30 mm, four
# repeats each (the seed turns the clod on the plate); the pooled mean is compared with the target 201.6 kPa,
# the mean of the three. The one key of the clod's size selects everything else (scenes/penetration.yaml).
verify:
  replicates: 4
  conditions:
    - {name: clod_50mm, set: {"particles[0].soil_bed.classes[0].clod.diameter_m": 0.05}, target: 202.9}
    - {name: clod_90mm, set: {"particles[0].soil_bed.classes[0].clod.diameter_m": 0.09}, target: 195.4}
    - {name: clod_130mm, set: {"particles[0].soil_bed.classes[0].clod.diameter_m": 0.13}, target: 206.5}
# Beyond the paper: the whole measured curve (Table 2's average over the three clods, as the target 201.6 kPa is),
# each depth its own quadratic surface over the Box-Behnken runs, the settings minimising the sum of squared
# misses in kPa (equal sd: the RMSE), then the same verification at those settings.
curve:
  points:
    - {key: lab.firmness_kPa_at_depth_mm.5, target: 91.1}
    - {key: lab.firmness_kPa_at_depth_mm.10, target: 128.5}
    - {key: lab.firmness_kPa_at_depth_mm.20, target: 178.0}
    - {key: lab.firmness_kPa_at_depth_mm.30, target: 201.6}
    - {key: lab.firmness_kPa_at_depth_mm.50, target: 283.9}
bootstrap: {replicates: 1000, seed: 1}
