// The stacking test at reduced scale through the real executable: the baffle lifts, the spheres run out,
// the run stops on the kinetic-energy criterion and measures the pile's angle as the paper does; the angle (the
// mean of two packings) rises with sliding friction and with rolling friction.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

#include "tests/app/reduced_stacking_scene.h"
#include "tests/app/rollsim_cli.h"
#include "tests/support/scratch_dir.h"

namespace rollsim::test {
namespace {

struct PileRun {
  double angle_deg = 0.0;
  std::string stop_reason;
  double time_s = 0.0;
};

PileRun run_one_pile(const ScratchDir& dir, const std::string& name, double mu_s, double mu_r, int seed) {
  write_text(dir / (name + ".yaml"), reduced_stacking_scene(mu_s, mu_r));
  const CliResult r = run_rollsim({"run", name + ".yaml", "-o", name, "--set", "seed=" + std::to_string(seed)}, dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto s = nlohmann::json::parse(read_text(dir / name / "summary.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / name / "lab" / "pile_boundary.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / name / "lab" / "pile_side_view.svg"));
  PileRun p;
  p.angle_deg = s.at("lab").at("stacking_angle_deg").get<double>();
  p.stop_reason = s.at("stop_reason").get<std::string>();
  p.time_s = s.at("simulated_time_s").get<double>();
  std::printf("mu_s %.2f mu_r %.2f seed %d: %.1f deg, stopped at %.2f s (%s)\n", mu_s, mu_r, seed, p.angle_deg, p.time_s,
              p.stop_reason.c_str());
  return p;
}

// A pile of a few hundred spheres is chaotic: one run's angle is not the pile's (at mu_s 0.3 / 0.9 and mu_r 0.05,
// one packing gave 29.8 and 28.7 deg where seeds 1 to 3 give 26.6 and 31.7 on average). The claims are on the mean
// of two packings (seeds 1 and 2); the stop reason is every run's.
PileRun run_pile(const ScratchDir& dir, const std::string& name, double mu_s, double mu_r) {
  PileRun mean;
  mean.stop_reason = "kinetic_energy_below";
  for (const int seed : {1, 2}) {
    const PileRun p = run_one_pile(dir, name + "_" + std::to_string(seed), mu_s, mu_r, seed);
    mean.angle_deg += 0.5 * p.angle_deg;
    mean.time_s = std::max(mean.time_s, p.time_s);
    if (p.stop_reason != "kinetic_energy_below") mean.stop_reason = p.stop_reason;
  }
  std::printf("mu_s %.2f mu_r %.2f: mean %.1f deg\n", mu_s, mu_r, mean.angle_deg);
  return mean;
}

TEST(StackingScene, PileAngleRisesWithSlidingAndRollingFriction) {
  ScratchDir dir;
  const PileRun base = run_pile(dir, "base", 0.3, 0.05);
  const PileRun sliding = run_pile(dir, "sliding", 0.9, 0.05);
  const PileRun rolling = run_pile(dir, "rolling", 0.3, 0.3);
  EXPECT_EQ(base.stop_reason, "kinetic_energy_below");  // at rest, not at the time limit
  EXPECT_GT(base.angle_deg, 5.0);
  EXPECT_LT(base.angle_deg, 60.0);
  EXPECT_GT(sliding.angle_deg, base.angle_deg + 1.0);
  EXPECT_GT(rolling.angle_deg, base.angle_deg + 1.0);
}

// stop_when.released_by_wall: the kinetic-energy stop waits until the lifted baffle touches no sphere. Without
// it (and without min_time_s) the settled fill is at rest before the baffle has moved and the run stops there;
// with it the run goes on until the baffle's lower edge (at 0.05 (t - 0.4) m) has passed the fill's spheres
// and the pile has come to rest. The threshold is 5e-5 J here, not the scene's 2e-5: the settled fill's kinetic
// energy at 0.40 s, the last check before the lift, is 1.94e-5 J with one build and 2.06e-5 J with another (the same
// physics, round-off apart, in a chaotic fill), so at 2e-5 the claim hung on the fifth digit; below 5e-5 it is from
// 0.38 s in both, and with the condition both stop at 2.12 s.
TEST(StackingScene, TheStopWaitsUntilTheBaffleHasReleasedTheSoil) {
  ScratchDir dir;
  write_text(dir / "pile.yaml", reduced_stacking_scene(0.3, 0.05));
  auto stop_time = [&](const std::string& name, const std::vector<std::string>& sets) {
    std::vector<std::string> args = {"run", "pile.yaml", "-o", name, "--set", "time.stop_when.min_time_s=0",
                                     "--set", "time.stop_when.kinetic_energy_below_J=5e-5"};
    for (const auto& set : sets) args.insert(args.end(), {"--set", set});
    const CliResult r = run_rollsim(args, dir.path());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const auto s = nlohmann::json::parse(read_text(dir / name / "summary.json"));
    EXPECT_EQ(s.at("stop_reason").get<std::string>(), "kinetic_energy_below");
    return s.at("simulated_time_s").get<double>();
  };
  const double unconditioned = stop_time("at_rest", {});
  const double released = stop_time("released", {"time.stop_when.released_by_wall=baffle"});
  std::printf("stopped at %.2f s without the condition, %.2f s with it\n", unconditioned, released);
  EXPECT_LT(unconditioned, 0.45);  // the fill at rest before the lift
  // the fill of 900 spheres in the 0.1 x 0.1 m box stands more than 5 cm: the baffle's edge passes it after 1.4 s
  EXPECT_GT(released, 1.4);

  write_text(dir / "typo.yaml", reduced_stacking_scene(0.3, 0.05));
  const CliResult typo = run_rollsim({"run", "typo.yaml", "-o", "typo", "--set", "time.stop_when.released_by_wall=bafle"},
                                     dir.path());
  EXPECT_NE(typo.exit_code, 0);
  EXPECT_NE(typo.output.find("key 'time.stop_when.released_by_wall': no wall is named 'bafle' (walls: back, baffle, "
                             "base_plate, side_left, side_right)"),
            std::string::npos)
      << typo.output;
}

}  // namespace
}  // namespace rollsim::test
