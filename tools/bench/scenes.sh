#!/usr/bin/env bash
# Scene mode of tools/bench_peers.sh: every shipped scene's particle-steps per second beside the settled-bed
# benchmark's, on the same machine in the same run (README, "Where a scene's time goes"). There is no peer
# figure here: LIGGGHTS has no deck for these scenes; the benchmark is the yardstick (issue: each scene at >= 80 %
# of its rate per core).
#   tools/bench_peers.sh scenes [REPEATS=5]
# Pinned as the peer mode pins: 1 thread on the first CPU of the affinity mask, 2 threads one per core on the
# first two; each figure the median of REPEATS runs taken in turn (every scene and placement once per round).
# Each scene is timed at a named state (`rollsim bench scene`, its warm-up steps untimed first):
# - the stacking box at its pile at rest: out/bench_states/stacking_box/bed_end.h5, made once by running
#   scenes/stacking_box.yaml to its stop if missing (about 4 min on 2 cores);
# - the penetration clod and the seedbed's bed of loose JKR spheres at their scenes' start;
# - the field bed settled: out/field_bed/bed.h5 (`rollsim run scenes/field_bed.yaml -o out/field_bed`), made
#   into out/bench_states/field_bed/ if neither exists (long: the bed is poured and settled).
set -euo pipefail
cd "$(dirname "$0")/../.."
repeats=${1:-5}
source tools/bench/common.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
states=out/bench_states
mkdir -p "$states"

python3 tools/bench/make_packing.py 20000 0.50 0.25 0.28 0.6 "$work/init.data" 12345 > /dev/null
./build/rollsim bench settled-bed --init "$work/init.data" --settle-steps 8000 --steps 0 --warmup-steps 0 \
  --write-settled "$work/settled.data" > /dev/null

state_of() {  # NAME SCENE FILE: the state file a run of SCENE writes, made into $states/NAME once
  if [[ ! -f $states/$1/$3 ]]; then
    echo "bench scenes: making $states/$1/$3 (rollsim run $2)" >&2
    ./build/rollsim run "$2" -o "$states/$1" --threads 2 > "$states/$1.log" 2>&1 || {
      echo "bench scenes: the run of $2 failed, see $states/$1.log" >&2
      exit 1
    }
  fi
  echo "$states/$1/$3"
}
stacking_state=$(state_of stacking_box scenes/stacking_box.yaml bed_end.h5)
field_state=out/field_bed/bed.h5
[[ -f $field_state ]] || field_state=$(state_of field_bed scenes/field_bed.yaml bed.h5)

# label | scene | state file ("" = the scene's own start) | timed steps | warm-up steps
rows=(
  "stacking box (its pile at rest)|scenes/stacking_box.yaml|$stacking_state|2000|200"
  "penetration (the 90 mm bonded clod as set down)|scenes/penetration.yaml||2000|200"
  "seedbed_finishing (52 000 JKR spheres as filled)|scenes/seedbed_finishing.yaml||500|50"
  "field_bed (the settled bed of bonded clods)|scenes/field_bed.yaml|$field_state|200|20"
)

pinned() {  # CPUS THREADS ARGS...
  local cpus=$1 threads=$2
  shift 2
  taskset -c "$cpus" env OMP_PROC_BIND=close OMP_PLACES=cores ./build/rollsim bench "$@" --threads "$threads" 2> /dev/null | rate
}
bench_rate() {  # CPUS THREADS
  pinned "$1" "$2" settled-bed --init "$work/settled.data" --settle-steps 0 --steps 3000
}
scene_rate() {  # CPUS THREADS ROW
  local label scene state steps warmup
  IFS='|' read -r label scene state steps warmup <<< "$3"
  local from=()
  [[ -n $state ]] && from=(--from-state "$state")
  pinned "$1" "$2" scene "$scene" "${from[@]}" --steps "$steps" --warmup-steps "$warmup"
}

declare -A one two
for ((k = 1; k <= repeats; ++k)); do
  one[bench]+="$(bench_rate $cpu_a 1) " two[bench]+="$(bench_rate $both 2) "
  for i in "${!rows[@]}"; do
    one[$i]+="$(scene_rate $cpu_a 1 "${rows[$i]}") " two[$i]+="$(scene_rate $both 2 "${rows[$i]}") "
  done
  echo "round $k of $repeats done" >&2
done

b1=$(median ${one[bench]}) b2=$(median ${two[bench]})
printf 'medians of %s runs; 1 thread on cpu %s, 2 threads on cpus %s\n' "$repeats" "$cpu_a" "$both"
printf '| scene (state) | 1 thread, particle-steps/s | of the benchmark | 2 threads | of the benchmark |\n|---|---|---|---|---|\n'
printf '| settled-bed benchmark (20 000 spheres, settled) | %.4g | 100 %% | %.4g | 100 %% |\n' "$b1" "$b2"
for i in "${!rows[@]}"; do
  r1=$(median ${one[$i]}) r2=$(median ${two[$i]})
  printf '| %s | %.4g | %.0f %% | %.4g | %.0f %% |\n' "${rows[$i]%%|*}" "$r1" "$(calc "100 * $r1 / $b1")" "$r2" \
    "$(calc "100 * $r2 / $b2")"
done
