# The firmness calibration of firmness_bonded.cal.yaml with the two effects its verification found missing
# (docs/calibration-results.md, "The small clod leaves the needle"): bonds that yield at their strength and break
# only after a plastic displacement d_p (docs/contact-models.md, "Yielding bonds"), d_p a sixth factor; and the
# clod set down on its flattest face, as the paper's clods were "placed horizontally" (section 2.2.4). The chain is
# the paper's: Plackett-Burman screening (12 runs), steepest ascent from the low levels, Box-Behnken on the
# significant factors, optimisation to 201.6 kPa at 30 mm, verification on the 50, 90 and 130 mm clods with four
# repeats each, then the whole measured curve.
#   rollsim calibrate scenes/calibration/firmness_ductile.cal.yaml -o data/runs/firmness_ductile_cal_x4 --jobs 2
# The Box-Behnken design is replicated: each of its 17 runs at 4 packing seeds (68 runs), because one setting's
# five centre runs read 21 to 360 kPa when each point ran once (its run with `replicates: 1` is
# data/runs/firmness_ductile_cal/; docs/calibration-results.md), more than the factors move it.
# tests/app/shipped_cal_files_test.cpp runs this file end to end on a reduced clod.
name: clod firmness (Hertz-Mindlin with yielding bonds), paper section 3.4
description: >
  Bond normal and tangential stiffness, normal and tangential strength, bond radius and the bond's plastic
  displacement at break, screened and calibrated so that the simulated cone firmness at 30 mm depth matches the
  measured 201.6 kPa, the clod on its flattest face.
scene: ../penetration.yaml
set: {"particles[0].soil_bed.one_clod_face": flattest}
response: {key: lab.firmness_kPa_at_depth_mm.30, name: firmness_kPa}
target: {value: 201.6}
jobs: 2
# The levels: stiffnesses and disc radius as firmness_bonded.cal.yaml's. The strengths are lower: at that chain's
# solution (sigma 58.3 kPa, tau 85.9 kPa) the ductile bonds of d_p 1 mm read 478 kPa at 30 mm on the 90 mm clod on
# its flattest face (four seeds), so the target lies below. d_p from 0.2 mm (about half the elastic stretch at
# break, nearly brittle) to 2 mm (a fifth of the 10 mm between sphere centres).
factors:   # levels -1 and +1, in SI units
  - {name: bond_kn_N_m3, key: interactions.0.bond.normal_stiffness_N_m3, low: 3.0e7, high: 3.0e8}
  - {name: bond_kt_N_m3, key: interactions.0.bond.shear_stiffness_N_m3, low: 3.0e7, high: 3.0e8}
  - {name: bond_sigma_n_Pa, key: interactions.0.bond.normal_strength_Pa, low: 1.0e4, high: 1.0e5}
  - {name: bond_sigma_t_Pa, key: interactions.0.bond.shear_strength_Pa, low: 1.0e4, high: 1.0e5}
  - {name: bond_radius_m, key: interactions.0.bond.disc_radius_m, low: 0.003, high: 0.005}
  - {name: bond_plastic_m, key: interactions.0.bond.yield.break_plastic_displacement_m, low: 0.0002, high: 0.002}
screening: {design: plackett_burman, runs: 12, significance: 0.05}
steepest_ascent: {points: 5, step: 0.5, origin: low}
response_surface: {design: box_behnken, centre_points: 5, model: quadratic, replicates: 4}
optimize: {region: cube, alternatives: 5}
verify:
  replicates: 4
  conditions:
    - {name: clod_50mm, set: {"particles[0].soil_bed.classes[0].clod.diameter_m": 0.05}, target: 202.9}
    - {name: clod_90mm, set: {"particles[0].soil_bed.classes[0].clod.diameter_m": 0.09}, target: 195.4}
    - {name: clod_130mm, set: {"particles[0].soil_bed.classes[0].clod.diameter_m": 0.13}, target: 206.5}
curve:
  points:
    - {key: lab.firmness_kPa_at_depth_mm.5, target: 91.1}
    - {key: lab.firmness_kPa_at_depth_mm.10, target: 128.5}
    - {key: lab.firmness_kPa_at_depth_mm.20, target: 178.0}
    - {key: lab.firmness_kPa_at_depth_mm.30, target: 201.6}
    - {key: lab.firmness_kPa_at_depth_mm.50, target: 283.9}
bootstrap: {replicates: 1000, seed: 1}
