#!/usr/bin/env bash
# Fuzzes the scene reader and the mesh loader with libFuzzer (clang 14, from Debian packages) for a bounded
# time each, starting from the committed corpora (tests/hostile/scenes, tests/hostile/meshes). Builds into
# build-fuzz/ (never build/): clang, -fsanitize=fuzzer-no-link,address,undefined over the whole build, the
# targets of tests/fuzz/ with -fsanitize=fuzzer. A crash, a sanitizer report or a slow input (over 10 s)
# stops the run with the input saved under build-fuzz/findings/; exit status non-zero then.
#   tools/fuzz.sh [SECONDS_PER_TARGET]    default 60
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}

# The libFuzzer runtime comes with clang's compiler-rt; installed here only, not by tools/setup.sh.
tools/install_packages.sh clang-14 libclang-rt-14-dev libomp-14-dev

jobs=$(nproc)
mkdir -p build-fuzz
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 \
  -DCMAKE_CXX_COMPILER=clang++-14 -DROLLSIM_NATIVE=OFF -DROLLSIM_BUILD_TESTS=OFF -DROLLSIM_FUZZ=ON \
  -DROLLSIM_SANITIZE=address,undefined -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link "${launcher[@]}" \
  > build-fuzz/configure.log 2>&1 || { cat build-fuzz/configure.log; exit 1; }
cmake --build build-fuzz -j "$jobs" --target scene_parser_fuzz mesh_loader_fuzz

mkdir -p build-fuzz/findings build-fuzz/corpus/scenes build-fuzz/corpus/meshes
status=0
run_target() {  # target, committed corpus, working corpus
  echo "fuzz: $1 for ${seconds} s"
  # -max_len: a scene or a mesh of 64 KiB is plenty to reach every path; -timeout: an input that takes over
  # 10 s is a hang; -rss_limit_mb: allocation bombs are findings too. UBSan reports are made fatal.
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ASAN_OPTIONS=detect_leaks=1 \
    LSAN_OPTIONS=suppressions=tests/fuzz/lsan.supp \
    "build-fuzz/tests/fuzz/$1" -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix=build-fuzz/findings/"$1"- -print_final_stats=1 "$3" "$2" 2>&1 | tail -n 25 || status=1
}
run_target scene_parser_fuzz tests/hostile/scenes build-fuzz/corpus/scenes
run_target mesh_loader_fuzz tests/hostile/meshes build-fuzz/corpus/meshes
if ((status)); then
  echo "fuzz: FINDINGS in build-fuzz/findings/: $(ls build-fuzz/findings)"
else
  echo "fuzz: clean"
fi
exit $status
