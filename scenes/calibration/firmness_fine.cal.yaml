# The firmness calibration of firmness_ductile.cal.yaml on the resolved clod, read as the hand instrument reads depth:
# spheres of 5 mm instead of 10 mm; the needle over the clod's centre of mass (a hand tester pushes a lone clod at its
# middle) instead of under its highest sphere; and depth as the cone base's below the clod's surface (0 when the base
# is flush with it, as a hand cone penetrometer is read: lab.firmness_kPa_at_cone_base_depth_mm) instead of the tip's
# below first contact. All three were measured at the ductile chain's level set (docs/calibration-results.md, "Where
# the needle goes in" and "Which depth Table 2 counts"): on 10 mm spheres the highest sphere stands 6 to 12 mm off the
# 90 mm clod's centre of mass and the needle loads a protrusion that gives way; on 5 mm spheres over the centre of mass
# the clod stays put (1 to 4 mm); and read at the cone base's depth its curve has the measured shape (5, 10, 20, 30
# mm at 0.46, 0.57, 0.83 and 1 of the 30 mm reading; measured 0.46, 0.62, 0.87, 1), where from the tip's first contact
# the first centimetre reads almost nothing. Each level is the ductile file's moved to the smaller spheres with each
# bond's S L, R_B / r and d_p / L kept (S x 2, R_B and d_p / 2; strengths kept). The chain is the paper's:
# Plackett-Burman screening (12 runs), steepest ascent from the low levels, Box-Behnken on the significant factors at
# 4 packing seeds per point, optimisation to 201.6 kPa at 30 mm, verification on the 50, 90 and 130 mm clods with four
# repeats each, then the measured curve at 5 to 30 mm (the 60 mm push reaches a cone-base depth of 50 mm only where
# the tip met soil 12.4 mm or more below the surface: that point is left out).
#   rollsim calibrate scenes/calibration/firmness_fine.cal.yaml -o data/runs/firmness_fine_static --jobs 2
# (data/runs/firmness_fine_cal/ is this chain on the build before EDEM's rolling resistance became a static law and
# the sample's settle a stop by its centre of mass: docs/calibration-results.md; it is kept as that law's record.)
# A 90 mm clod of 5 mm spheres is 3441 spheres and 16 413 bonds: 5 to 40 min a run on one core (the stiffest bonds
# take the shortest step), so the chain takes many hours; it resumes where it stopped (rows with a summary.json are
# kept). tests/app/shipped_cal_files_test.cpp runs this file end to end on a reduced clod (of 10 mm spheres).
name: clod firmness on 5 mm spheres (Hertz-Mindlin with yielding bonds), paper section 3.4
description: >
  Bond normal and tangential stiffness, normal and tangential strength, bond radius and the bond's plastic
  displacement at break, screened and calibrated so that the simulated cone firmness at a cone-base depth of 30 mm
  matches the measured 201.6 kPa, the clod of 5 mm spheres on its flattest face, the needle over its centre of mass.
scene: ../penetration.yaml
set:
  "particles[0].soil_bed.one_clod_face": flattest
  "particles[0].soil_bed.sphere_diameter_m": 0.005
  "measure.penetrometer.at_m": centre_of_mass
response: {key: lab.firmness_kPa_at_cone_base_depth_mm.30, name: firmness_kPa}
target: {value: 201.6}
jobs: 2
factors:   # levels -1 and +1, in SI units: firmness_ductile.cal.yaml's for spheres of half the size
  - {name: bond_kn_N_m3, key: interactions.0.bond.normal_stiffness_N_m3, low: 6.0e7, high: 6.0e8}
  - {name: bond_kt_N_m3, key: interactions.0.bond.shear_stiffness_N_m3, low: 6.0e7, high: 6.0e8}
  - {name: bond_sigma_n_Pa, key: interactions.0.bond.normal_strength_Pa, low: 1.0e4, high: 1.0e5}
  - {name: bond_sigma_t_Pa, key: interactions.0.bond.shear_strength_Pa, low: 1.0e4, high: 1.0e5}
  - {name: bond_radius_m, key: interactions.0.bond.disc_radius_m, low: 0.0015, high: 0.0025}
  - {name: bond_plastic_m, key: interactions.0.bond.yield.break_plastic_displacement_m, low: 0.0001, high: 0.001}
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
    - {key: lab.firmness_kPa_at_cone_base_depth_mm.5, target: 91.1}
    - {key: lab.firmness_kPa_at_cone_base_depth_mm.10, target: 128.5}
    - {key: lab.firmness_kPa_at_cone_base_depth_mm.20, target: 178.0}
    - {key: lab.firmness_kPa_at_cone_base_depth_mm.30, target: 201.6}
bootstrap: {replicates: 1000, seed: 1}
