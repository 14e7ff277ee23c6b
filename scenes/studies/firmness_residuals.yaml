# Residuals of the cone-penetrometer firmness against the paper's Table 2 (data/measured/firmness_vs_depth.csv:
# 14 observations, three clod sizes x five depths, the 50 mm clod's 50 mm depth left out): one run of
# scenes/penetration.yaml per clod size gives every depth (the scene sizes its bin from the clod).
#   ./build/rollsim residuals scenes/studies/firmness_residuals.yaml -o out/residuals_firmness --jobs 2
# writes residuals.csv, diagnosis.json and residual plots (docs/discrepancy.md).
name: firmness_vs_depth
description: penetrometer firmness in one bonded clod of 50, 90 and 130 mm at 5-50 mm depth, against Table 2
data: ../../data/measured/firmness_vs_depth.csv
measured: firmness_kPa
conditions: [block_mm, depth_mm]
scene: ../penetration.yaml
run_per: [block_mm]
set:
  # one key selects the clod: the bin, the bed of one clod, the label and Table 2's column follow from it
  - {key: "particles[0].soil_bed.classes[0].clod.diameter_m", column: block_mm, scale: 0.001}
simulated: lab.firmness_kPa_at_depth_mm.{depth_mm}
seed_key: seed
base_seed: 2024
residual: absolute
