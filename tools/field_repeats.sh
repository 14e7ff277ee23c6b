#!/usr/bin/env bash
# The field run's four repeats (docs/field-run.md), as the paper ran four field tests and four simulations: for each
# bed seed the settled bed (scenes/field_bed.yaml, out/field_bed_SEED/bed.h5, about 12 min on 2 cores) and the pass
# over it with the pin board and the needle at its four points (scenes/field_run.yaml, out/field_run_SEED, about
# 25 min), then the Table 13 comparison with the mean and sd over the repeats.
#   tools/field_repeats.sh [SEED ...]        # default: 2024 2025 2026 2027
# A bed or a run that finished before (its summary.json is there) is not run again, so the script resumes where an
# interrupted one stopped; extra `rollsim run` options go in ROLLSIM_RUN_OPTIONS (e.g. "--threads 2").
set -euo pipefail
cd "$(dirname "$0")/.."
seeds=("$@")
[ ${#seeds[@]} -gt 0 ] || seeds=(2024 2025 2026 2027)
rollsim=./build/rollsim
read -r -a extra <<< "${ROLLSIM_RUN_OPTIONS:-}"
runs=()
for seed in "${seeds[@]}"; do
  bed=out/field_bed_$seed run=out/field_run_$seed
  if [ ! -f "$bed/summary.json" ]; then
    echo "== bed $seed: $bed"
    "$rollsim" run scenes/field_bed.yaml -o "$bed" --set seed="$seed" "${extra[@]}"
  fi
  if [ ! -f "$run/summary.json" ]; then
    echo "== pass over bed $seed: $run"
    "$rollsim" run scenes/field_run.yaml -o "$run" --set seed="$seed" \
      --set particles.0.state_file.file="../$bed/bed.h5" "${extra[@]}"
  fi
  runs+=(--seedbed "$run")
done
"$rollsim" compare "${runs[@]}"
