# Shared by tools/bench_peers.sh and tools/bench/scenes.sh (sourced): reading a rate, medians, arithmetic, and the
# CPUs the runs are pinned to.
rate() { awk '/^particle_steps_per_s:/ {print $2}'; }
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : 0.5 * (v[NR / 2] + v[NR / 2 + 1])}'; }
calc() { awk "BEGIN {print $1}"; }
# the first two CPUs this process may run on (the same one twice on a single CPU)
read -r cpu_a cpu_b < <(python3 -c 'import os; c = sorted(os.sched_getaffinity(0)); print(c[0], c[1] if len(c) > 1 else c[0])')
both=$cpu_a,$cpu_b
