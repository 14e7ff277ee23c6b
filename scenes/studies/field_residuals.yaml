# Residuals of the main job (scenes/seedbed_finishing.yaml: one pass of the finishing device over the
# paper's soil) against the paper's field run (Table 13, data/measured/field_table13.csv): the flatness in
# the pressed track after the pass and the firmness at 50 mm, both from one run. Relative residuals, as the
# two are different quantities.
#   OMP_NUM_THREADS=1 ./build/rollsim residuals scenes/studies/field_residuals.yaml -o out/residuals_field
name: field_table13
description: flatness after the pass and firmness at 50 mm of the field run, against the main job
data: ../../data/measured/field_table13.csv
measured: measured
conditions: [quantity]
scene: ../seedbed_finishing.yaml
run_per: [field_run]
simulated: "{summary_key}"
seed_key: seed
base_seed: 2024
residual: relative
