# Residuals of the full-scale stacking test (scenes/stacking_box.yaml) against the paper's 39.0 deg
# (data/measured/stacking_angle.csv), with two seeds as replicates: the model's own scatter.
#   OMP_NUM_THREADS=1 ./build/rollsim residuals scenes/studies/stacking_residuals.yaml -o out/residuals_stacking --jobs 2
# Each run takes about 17 min on 2 quiet cores (an hour with other jobs); the two seeds of docs/lab.md gave
# 25.2 and 20.7 deg.
name: stacking_angle
description: stacking angle of the full-scale box draw-plate test against the paper's measured 39.0 deg
data: ../../data/measured/stacking_angle.csv
measured: stacking_angle_deg
conditions: [test]
scene: ../stacking_box.yaml
run_per: [test]
simulated: lab.stacking_angle_deg
replicates: 2
seed_key: seed
base_seed: 2024
residual: absolute
