#!/usr/bin/env bash
# Sanitizer runs, each in its own build folder (never build/), with the ROLLSIM_SANITIZE CMake option:
#   tools/sanitize.sh asan [GTEST_FILTER]   AddressSanitizer + UndefinedBehaviorSanitizer (GCC), build-asan/:
#                                           the fast test executables (DEM, MBD, coupling, calibration, lab,
#                                           discrepancy), every test or the filter
#   tools/sanitize.sh asan-all [FILTER]     the same and app_tests, which runs the sanitized rollsim
#                                           executable on whole scenes (slow: an hour on 2 cores)
#   tools/sanitize.sh tsan [GTEST_FILTER]   ThreadSanitizer on the OpenMP force loop, build-tsan/: clang with
#                                           LLVM's libomp and its TSan tool Archer (libarcher.so),
#                                           dem_thread_tests (tests/dem/CMakeLists.txt: the tests that drive
#                                           the OpenMP loops) on 4 threads
# Why clang for TSan: GCC's libgomp is not built with TSan, so TSan cannot see its barriers and reports every
# OpenMP loop as a race. LLVM's libomp with OMP_TOOL_LIBRARIES=libarcher.so tells TSan about the runtime's
# synchronisation (Debian: libomp-14-dev ships libarcher.so), so what is left is in our code.
# ignore_noninstrumented_modules=1, as Archer asks: Debian's libomp.so itself is not built with TSan, and
# without it TSan reports the runtime's own mutex set-up (pthread_mutex_init in a worker against
# pthread_mutex_lock in the main thread, both inside libomp); our code is instrumented and still checked.
# A report fails the run (halt_on_error); exit status non-zero then.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-asan}
jobs=$(nproc)
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)

case "$mode" in
  asan|asan-all)
    filter=${2:-*}
    targets=(dem_tests mbd_tests coupling_tests calibration_tests lab_tests discrepancy_tests)
    [[ $mode == asan-all ]] && targets+=(app_tests rollsim)
    mkdir -p build-asan
    cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DROLLSIM_NATIVE=OFF \
      -DROLLSIM_SANITIZE=address,undefined "${launcher[@]}" > build-asan/configure.log 2>&1 ||
      { cat build-asan/configure.log; exit 1; }
    cmake --build build-asan -j "$jobs" --target "${targets[@]}"
    export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:halt_on_error=1
    export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
    status=0
    for t in "${targets[@]}"; do
      [[ $t == rollsim ]] && continue
      folder=${t%_tests}
      echo "sanitize $mode: $t"
      "build-asan/tests/$folder/$t" --gtest_filter="$filter" --gtest_brief=1 || status=1
    done
    ;;
  tsan)
    filter=${2:-Conservation.ResultIsIndependentOfThreadCount:*CheckpointContinuation*}
    archer=/usr/lib/llvm-14/lib/libarcher.so
    [[ -f $archer ]] || { echo "sanitize tsan: $archer missing (apt-get install libomp-14-dev)"; exit 1; }
    mkdir -p build-tsan
    cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DROLLSIM_NATIVE=OFF \
      -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 -DROLLSIM_SANITIZE=thread "${launcher[@]}" \
      > build-tsan/configure.log 2>&1 || { cat build-tsan/configure.log; exit 1; }
    cmake --build build-tsan -j "$jobs" --target dem_thread_tests
    export OMP_NUM_THREADS=4 OMP_TOOL_LIBRARIES=$archer
    export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:ignore_noninstrumented_modules=1
    # the canary first (tests/sanitize/omp_race_canary.cpp): the set-up must see a deliberate race
    canary=tests/sanitize/omp_race_canary.cpp
    clang++-14 -O1 -g -fopenmp -fsanitize=thread "$canary" -o build-tsan/omp_race_canary
    clang++-14 -O1 -g -fopenmp -fsanitize=thread -DROLLSIM_CANARY_REDUCTION "$canary" -o build-tsan/omp_reduction_canary
    if build-tsan/omp_race_canary > build-tsan/omp_race_canary.log 2>&1; then
      echo "sanitize tsan: the canary's deliberate race went unreported: this set-up cannot check anything"; exit 1
    fi
    build-tsan/omp_reduction_canary > /dev/null ||
      { echo "sanitize tsan: the canary's correct reduction was reported: the set-up gives false reports"; exit 1; }
    echo "sanitize tsan: canary ok (the deliberate race is reported, the reduction is not)"
    echo "sanitize tsan: dem_thread_tests --gtest_filter=$filter on 4 threads"
    status=0
    build-tsan/tests/dem/dem_thread_tests --gtest_filter="$filter" || status=1
    ;;
  *)
    echo "usage: tools/sanitize.sh asan|asan-all|tsan [GTEST_FILTER]"; exit 2 ;;
esac
if ((status)); then echo "sanitize $mode: REPORTS (see above)"; else echo "sanitize $mode: clean"; fi
exit $status
