#!/usr/bin/env bash
# Side-by-side settled-bed benchmark: rollsim and LIGGGHTS 3.8 (and optionally LAMMPS) on the same deck
# (../shared/bench/settled-bed.md), the same initial packing and the same machine, in one run.
#   tools/bench_peers.sh [N=20k|100k] [REPEATS=3]
# Prints particle-steps per second for 1 and 2 threads/ranks and the ratios, each the median of REPEATS timed runs
# taken in turn (rollsim 1, rollsim 2, LIGGGHTS 1, LIGGGHTS 2, then again), so that a slow spell of a shared
# machine falls on every code alike. Needs tools/setup.sh --peers.
set -euo pipefail
cd "$(dirname "$0")/.."
size=${1:-20k}
repeats=${2:-3}
root=$(pwd)
bench_dir=$root/../shared/bench
[[ -d $bench_dir ]] || { echo "bench_peers: ../shared/bench not found" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
case $size in
  20k) n=20000; lx=0.50; ly=0.25; h=0.28; settle=8000 ;;
  100k) n=100000; lx=1.00; ly=0.50; h=0.35; settle=9000 ;;
  *) echo "bench_peers: size must be 20k or 100k" >&2; exit 1 ;;
esac
python3 "$bench_dir/gen_packing.py" $n $lx $ly $h 0.6 "$work/init_$size.data" 12345 > /dev/null
cp "$bench_dir"/*.lig "$bench_dir"/liggghts_common.in "$work/"
mkdir -p "$work/run"

rate() { awk '/^particle_steps_per_s:/ {print $2}'; }
lig_rate() { awk -v n=$n '/^Loop time/ {t=$4; s=$9} END {printf "%.4g", n * s / t}'; }

# rollsim: settle once, then time 1 and 2 threads from the same settled bed
./build/rollsim bench settled-bed --init "$work/init_$size.data" --settle-steps $settle --steps 0 --warmup-steps 0 \
  --write-settled "$work/settled_$size.data" > /dev/null
(cd "$work" && liggghts -in settle.lig -var N $size -var NSET $settle > settle.log 2>&1)

# threads pinned to cores, as Open MPI pins LIGGGHTS' ranks by default (the figure without: about 5 % lower on 2)
rollsim_rate() {
  OMP_PROC_BIND=close OMP_PLACES=cores ./build/rollsim bench settled-bed --init "$work/settled_$size.data" --settle-steps 0 --steps 3000 --threads "$1" | rate
}
liggghts_rate() {
  if [[ $1 == 1 ]]; then
    (cd "$work" && liggghts -in bench.lig -var N $size -var NSTEP 3000 2>&1 | tail -n 40 | lig_rate)
  else
    (cd "$work" && mpirun --allow-run-as-root --oversubscribe -np "$1" liggghts -in bench.lig -var N $size -var NSTEP 3000 2>&1 |
      tail -n 40 | lig_rate)
  fi
}
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : 0.5 * (v[NR / 2] + v[NR / 2 + 1])}'; }
R1=() R2=() L1=() L2=()
for ((k = 1; k <= repeats; ++k)); do
  R1+=("$(rollsim_rate 1)") R2+=("$(rollsim_rate 2)") L1+=("$(liggghts_rate 1)") L2+=("$(liggghts_rate 2)")
  echo "run $k of $repeats: rollsim ${R1[-1]} / ${R2[-1]}, LIGGGHTS ${L1[-1]} / ${L2[-1]} (1 / 2 threads or ranks)" >&2
done
r1=$(median "${R1[@]}") r2=$(median "${R2[@]}") l1=$(median "${L1[@]}") l2=$(median "${L2[@]}")

printf '| code | N | threads/ranks | particle-steps/s | per core |\n|---|---|---|---|---|\n'
printf '| rollsim | %s | 1 | %.3g | %.3g |\n' $size $r1 $r1
printf '| rollsim | %s | 2 | %.3g | %.3g |\n' $size $r2 "$(awk -v a=$r2 'BEGIN {print a / 2}')"
printf '| LIGGGHTS 3.8 | %s | 1 | %.3g | %.3g |\n' $size $l1 $l1
printf '| LIGGGHTS 3.8 | %s | 2 | %.3g | %.3g |\n' $size $l2 "$(awk -v a=$l2 'BEGIN {print a / 2}')"
printf 'rollsim / LIGGGHTS per core, 1 thread: %.2f\n' "$(awk -v a=$r1 -v b=$l1 'BEGIN {print a / b}')"
printf 'rollsim 2-thread speed-up: %.2f (LIGGGHTS 2-rank: %.2f)\n' "$(awk -v a=$r2 -v b=$r1 'BEGIN {print a / b}')" \
  "$(awk -v a=$l2 -v b=$l1 'BEGIN {print a / b}')"
printf 'medians of %d runs each\n' "$repeats"
