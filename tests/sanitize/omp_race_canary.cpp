// The canary of `tools/sanitize.sh tsan`: an OpenMP loop with a deliberate data race (a shared sum without
// a reduction), built and run with the same ThreadSanitizer set-up as the real tests. The script requires
// TSan to report it; a set-up that would not see this race would pass any code, so the run stops there.
// With -DROLLSIM_CANARY_REDUCTION the loop is correct and must run without a report.
#include <cstdio>

int main() {
  double sum = 0.0;
#ifdef ROLLSIM_CANARY_REDUCTION
#pragma omp parallel for reduction(+ : sum)
#else
#pragma omp parallel for
#endif
  for (int i = 0; i < 100000; ++i) sum += i;
  std::printf("%.0f\n", sum);
  return 0;
}
