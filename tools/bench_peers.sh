#!/usr/bin/env bash
# Side-by-side settled-bed benchmark: rollsim and LIGGGHTS 3.8 on the same deck (tools/bench/README.md), the same
# initial packing and the same machine, in one run.
#   tools/bench_peers.sh [N=20k|100k] [REPEATS=3]
#   tools/bench_peers.sh scenes [REPEATS=5]     every shipped scene beside the benchmark (tools/bench/scenes.sh)
# Prints particle-steps per second for 1 thread/rank on each of the first two CPUs of the affinity mask and for
# 2 threads/ranks on both, with the ratios; each figure is the median of REPEATS timed runs taken in turn (every
# code and placement once per round), so that a slow spell of a shared machine falls on every code alike.
# Why each core alone: the two vCPUs of a cloud machine need not be equal (seen here: a stream over an L2-sized
# array 0.56 s on one and 0.89 s on the other, alone), and a 1-thread run left to the scheduler lands on either, so
# a speed-up "from 1 to 2 threads" depends on which core the 1-thread run got. Pinning every 1-thread run to a
# named core makes the comparison the same for both codes, and the sum of the two cores' 1-thread rates is the
# most any code can reach on 2 threads. Besides the medians it prints the fastest run of each (the run least
# disturbed by the host: a shared machine only ever slows a run down), with the same ratios. Needs
# tools/setup.sh --peers.
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ ${1:-} == scenes ]]; then exec tools/bench/scenes.sh "${@:2}"; fi
source tools/bench/common.sh
size=${1:-20k}
repeats=${2:-3}
root=$(pwd)
bench_dir=$root/tools/bench
command -v liggghts > /dev/null || { echo "bench_peers: liggghts not found (bash tools/setup.sh --peers)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
case $size in
  20k) n=20000; lx=0.50; ly=0.25; h=0.28; settle=8000 ;;
  100k) n=100000; lx=1.00; ly=0.50; h=0.35; settle=9000 ;;
  *) echo "bench_peers: size must be 20k or 100k" >&2; exit 1 ;;
esac
python3 "$bench_dir/make_packing.py" $n $lx $ly $h 0.6 "$work/init_$size.data" 12345 > /dev/null
cp "$bench_dir"/*.lig "$work/"
mkdir -p "$work/run"

lig_rate() { awk -v n=$n '/^Loop time/ {t=$4; s=$9} END {printf "%.4g", n * s / t}'; }

# rollsim: settle once, then time 1 and 2 threads from the same settled bed
./build/rollsim bench settled-bed --init "$work/init_$size.data" --settle-steps $settle --steps 0 --warmup-steps 0 \
  --write-settled "$work/settled_$size.data" > /dev/null
(cd "$work" && liggghts -in settle.lig -var N $size -var NSET $settle > settle.log 2>&1)

# the 1-thread runs are pinned to each of the first two CPUs (cpu_a, cpu_b: tools/bench/common.sh), the 2-thread runs to both
# rollsim's two threads are pinned one per core (OMP_PLACES=cores), as Open MPI pins LIGGGHTS' ranks by default
rollsim_rate() {  # CPUS THREADS
  taskset -c "$1" env OMP_PROC_BIND=close OMP_PLACES=cores ./build/rollsim bench settled-bed \
    --init "$work/settled_$size.data" --settle-steps 0 --steps 3000 --threads "$2" | rate
}
liggghts_rate() {  # CPUS RANKS
  if [[ $2 == 1 ]]; then
    (cd "$work" && taskset -c "$1" liggghts -in bench.lig -var N $size -var NSTEP 3000 2>&1 | tail -n 40 | lig_rate)
  else
    (cd "$work" && taskset -c "$1" mpirun --allow-run-as-root --oversubscribe -np "$2" liggghts -in bench.lig \
      -var N $size -var NSTEP 3000 2>&1 | tail -n 40 | lig_rate)
  fi
}
RA=() RB=() R2=() LA=() LB=() L2=()
for ((k = 1; k <= repeats; ++k)); do
  RA+=("$(rollsim_rate $cpu_a 1)") RB+=("$(rollsim_rate $cpu_b 1)") R2+=("$(rollsim_rate $both 2)")
  LA+=("$(liggghts_rate $cpu_a 1)") LB+=("$(liggghts_rate $cpu_b 1)") L2+=("$(liggghts_rate $both 2)")
  echo "run $k of $repeats: rollsim ${RA[-1]} (cpu $cpu_a) ${RB[-1]} (cpu $cpu_b) ${R2[-1]} (2 threads)," \
    "LIGGGHTS ${LA[-1]} (cpu $cpu_a) ${LB[-1]} (cpu $cpu_b) ${L2[-1]} (2 ranks)" >&2
done
ra=$(median "${RA[@]}") rb=$(median "${RB[@]}") r2=$(median "${R2[@]}")
la=$(median "${LA[@]}") lb=$(median "${LB[@]}") l2=$(median "${L2[@]}")

report() {  # TITLE ra rb r2 la lb l2
  local ra=$2 rb=$3 r2=$4 la=$5 lb=$6 l2=$7
  printf '%s\n| code | N | threads/ranks (CPUs) | particle-steps/s | per core |\n|---|---|---|---|---|\n' "$1"
  printf '| rollsim | %s | 1 (cpu %s) | %.3g | %.3g |\n' $size $cpu_a $ra $ra
  printf '| rollsim | %s | 1 (cpu %s) | %.3g | %.3g |\n' $size $cpu_b $rb $rb
  printf '| rollsim | %s | 2 (cpus %s) | %.3g | %.3g |\n' $size $both $r2 "$(calc "$r2 / 2")"
  printf '| LIGGGHTS 3.8 | %s | 1 (cpu %s) | %.3g | %.3g |\n' $size $cpu_a $la $la
  printf '| LIGGGHTS 3.8 | %s | 1 (cpu %s) | %.3g | %.3g |\n' $size $cpu_b $lb $lb
  printf '| LIGGGHTS 3.8 | %s | 2 (cpus %s) | %.3g | %.3g |\n' $size $both $l2 "$(calc "$l2 / 2")"
  printf 'rollsim / LIGGGHTS per core, 1 thread: %.2f on cpu %s, %.2f on cpu %s; 2 threads: %.2f\n' \
    "$(calc "$ra / $la")" $cpu_a "$(calc "$rb / $lb")" $cpu_b "$(calc "$r2 / $l2")"
  printf 'cpu %s / cpu %s, 1 thread: rollsim %.2f, LIGGGHTS %.2f\n' $cpu_b $cpu_a "$(calc "$rb / $ra")" "$(calc "$lb / $la")"
  printf 'speed-up from 1 thread on cpu %s to 2: rollsim %.2f, LIGGGHTS %.2f\n' $cpu_a "$(calc "$r2 / $ra")" "$(calc "$l2 / $la")"
  printf 'speed-up over the mean of the two 1-thread rates (2 = the sum of the cores): rollsim %.2f, LIGGGHTS %.2f\n\n' \
    "$(calc "2 * $r2 / ($ra + $rb)")" "$(calc "2 * $l2 / ($la + $lb)")"
}
best() { printf '%s\n' "$@" | sort -g | tail -n 1; }
report "medians of $repeats runs" $ra $rb $r2 $la $lb $l2
report "fastest of $repeats runs" "$(best "${RA[@]}")" "$(best "${RB[@]}")" "$(best "${R2[@]}")" \
  "$(best "${LA[@]}")" "$(best "${LB[@]}")" "$(best "${L2[@]}")"
