// The penetration test at reduced scale through the real executable: one bonded 50 mm clod of 10 mm spheres
// settles on a steel plate and the 6 mm needle goes 20 mm into it from its top; the firmness grows with depth
// and with the bonds' stiffness. One clod is a handful of spheres under the needle: where the tip meets the
// top sphere decides a single curve (seen over 6 packings: 31 to 131 kPa over 0-20 mm for one stiffness, and
// the firmness falling with depth in 3 of the 12 curves), so the claims are made on the mean over distinct
// packings, as the lab averages repeated penetrations.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <filesystem>
#include <numbers>
#include <vector>
#include <nlohmann/json.hpp>

#include "support/csv_table.h"
#include "tests/app/one_clod_scene.h"
#include "tests/app/rollsim_cli.h"
#include "tests/support/scratch_dir.h"

namespace rollsim::test {
namespace {

std::string one_clod_scene(double bond_stiffness_N_m3, int template_seed) {
  OneClodScene scene;
  scene.bond_stiffness_N_m3 = bond_stiffness_N_m3;
  scene.template_seed = template_seed;
  return scene.text();
}

struct Curve {
  std::vector<double> depth_m, firmness_kPa;
  double mean_between(double a, double b) const {
    double sum = 0;
    int n = 0;
    for (std::size_t k = 0; k < depth_m.size(); ++k)
      if (depth_m[k] >= a && depth_m[k] < b) sum += firmness_kPa[k], ++n;
    return n ? sum / n : 0.0;
  }
};

Curve run_clod(const ScratchDir& dir, const std::string& name, double stiffness, int template_seed) {
  write_text(dir / (name + ".yaml"), one_clod_scene(stiffness, template_seed));
  const CliResult r = run_rollsim({"run", name + ".yaml", "-o", name}, dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto summary = nlohmann::json::parse(read_text(dir / name / "summary.json"));
  EXPECT_EQ(summary.at("lab").at("block_diameter_mm").get<double>(), 50.0);
  const auto t = support::read_csv(dir / name / "lab" / "penetration.csv");
  Curve c;
  double shift = 0.0;  // the sample's centre of mass across, its largest in the record and in the summary
  for (std::size_t row = 0; row < t.row_count(); ++row) {
    shift = std::max(shift, t.number(row, t.column("sample_shift_m")));
    if (t.number(row, t.column("depth_m")) >= 0) {
      c.depth_m.push_back(t.number(row, t.column("depth_m")));
      c.firmness_kPa.push_back(t.number(row, t.column("firmness_kPa")));
    }
  }
  EXPECT_NEAR(shift, summary.at("lab").at("penetrometer").at("max_sample_shift_m").get<double>(), 1e-12);
  std::printf("S_n = S_t = %.2g N/m^3, packing %d: mean firmness 0-10 mm %.1f kPa, 10-20 mm %.1f kPa\n", stiffness,
              template_seed, c.mean_between(0, 0.01), c.mean_between(0.01, 0.02));
  return c;
}

// Mean firmness over [a, b) m of depth, averaged over the clods of one stiffness.
double ensemble_mean(const std::vector<Curve>& clods, double a, double b) {
  double sum = 0;
  for (const Curve& c : clods) sum += c.mean_between(a, b);
  return sum / static_cast<double>(clods.size());
}

TEST(PenetrationScene, FirmnessGrowsWithDepthAndWithBondStiffness) {
  ScratchDir dir;
  write_text(dir / "one_clod.csv", "size_class_mm,volume_fraction_pct\n50,100\n");
  constexpr int kPackings = 4;  // template seeds 1 to 4: four distinct 50 mm clods
  std::vector<Curve> soft, stiff;
  for (int seed = 1; seed <= kPackings; ++seed) {
    soft.push_back(run_clod(dir, fmt::format("soft{}", seed), 1.0e6, seed));
    stiff.push_back(run_clod(dir, fmt::format("stiff{}", seed), 8.0e6, seed));
  }
  EXPECT_GT(ensemble_mean(soft, 0.01, 0.02), ensemble_mean(soft, 0.0, 0.01));
  EXPECT_GT(ensemble_mean(stiff, 0.01, 0.02), ensemble_mean(stiff, 0.0, 0.01));
  EXPECT_GT(ensemble_mean(stiff, 0.0, 0.02), ensemble_mean(soft, 0.0, 0.02));
}

// The bonds bound the step (dem/time_step.h): a sphere of the packed 50 mm clod with the paper's disc radius turns
// faster than its Hertz contact allows for, so `auto` takes half the bonds' critical step instead of the asked
// 0.3 T_R, and a step under 0.4 T_R but above the bonds' bound is refused with the bond named.
TEST(PenetrationScene, TheBondsBoundTheTimeStep) {
  ScratchDir dir;
  write_text(dir / "one_clod.csv", "size_class_mm,volume_fraction_pct\n50,100\n");
  std::string scene = one_clod_scene(2.2e6, 1);
  const std::string time_line = "time: {step_s: auto, safety_fraction: 0.1, duration_s: 0.15}";
  ASSERT_NE(scene.find(time_line), std::string::npos);
  write_text(dir / "auto.yaml", std::string(scene).replace(scene.find(time_line), time_line.size(),
                                                           "time: {step_s: auto, safety_fraction: 0.3, duration_s: 0.01}"));
  const CliResult r = run_rollsim({"run", "auto.yaml", "-o", "auto"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto s = nlohmann::json::parse(read_text(dir / "auto" / "summary.json"));
  const double fraction = s.at("time_step_rayleigh_fraction").get<double>();
  const double bound = s.at("time_step_stable_bound_s").get<double>() / s.at("rayleigh_time_s").get<double>();
  std::printf("auto: %.3f T_R, bound %.3f T_R, set by the %s\n", fraction, bound,
              s.at("time_step_bound_set_by").get<std::string>().c_str());
  EXPECT_NE(s.at("time_step_bound_set_by").get<std::string>().find("bond rotation"), std::string::npos);
  EXPECT_LT(fraction, 0.3);
  EXPECT_NEAR(fraction / bound, 0.5 / 0.8, 1e-9);  // half the critical step, the bound 0.8 of it
  EXPECT_NE(r.output.find("half the critical step of the stiffest spring"), std::string::npos) << r.output;

  write_text(dir / "explicit.yaml", std::string(scene).replace(scene.find(time_line), time_line.size(),
                                                               "time: {step_s: 2.4e-4, duration_s: 0.01}"));
  const CliResult refused = run_rollsim({"run", "explicit.yaml", "-o", "explicit"}, dir.path());
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.output.find("explicit.yaml:2:"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("set by the bond rotation (sphere id"), std::string::npos) << refused.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "explicit" / "summary.json"));
}

// Bonds that break under the needle, and where (lab.penetrometer.bonds_broken, lab/broken_bonds.csv): with the
// paper's bonds (a break stretch of 0.26 m) none breaks; with a bond of S 1e8 N/m^3, 3e4 Pa, R_B 4 mm (break at
// 0.3 mm and 1.5 N) the needle breaks its way in, and the bonds it breaks lie along its path.
TEST(PenetrationScene, TheNeedleBreaksBondsThatCanBreakAlongItsPath) {
  ScratchDir dir;
  write_text(dir / "one_clod.csv", "size_class_mm,volume_fraction_pct\n50,100\n");
  OneClodScene paper;
  paper.needle_depth_m = 0.03;
  write_text(dir / "paper.yaml", paper.text());
  OneClodScene weak = paper;
  weak.bond_stiffness_N_m3 = 1e8;
  weak.bond_strength_Pa = 3e4;
  weak.bond_disc_radius_m = 0.004;
  write_text(dir / "weak.yaml", weak.text());
  for (const char* name : {"paper", "weak"}) {
    const CliResult r = run_rollsim({"run", std::string(name) + ".yaml", "-o", name}, dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const auto p = nlohmann::json::parse(read_text(dir / "paper" / "summary.json")).at("lab").at("penetrometer");
  const auto w = nlohmann::json::parse(read_text(dir / "weak" / "summary.json")).at("lab").at("penetrometer");
  std::printf("paper's bonds: %d of %d broken; weak bonds: %d of %d broken, %d within two needle radii\n",
              p.at("bonds_broken").get<int>(), p.at("bonds_at_push").get<int>(), w.at("bonds_broken").get<int>(),
              w.at("bonds_at_push").get<int>(), w.at("bonds_broken_within_two_needle_radii").get<int>());
  EXPECT_GT(p.at("bonds_at_push").get<int>(), 100);
  EXPECT_EQ(p.at("bonds_broken").get<int>(), 0);
  EXPECT_GT(w.at("bonds_broken").get<int>(), 0);
  const auto t = support::read_csv(dir / "weak" / "lab" / "broken_bonds.csv");
  ASSERT_EQ(t.row_count(), w.at("bonds_broken").get<std::size_t>());
  double mean_from_axis = 0.0;
  for (std::size_t row = 0; row < t.row_count(); ++row) mean_from_axis += t.number(row, t.column("from_axis_m"));
  mean_from_axis /= static_cast<double>(t.row_count());
  std::printf("mean distance of a broken bond from the axis: %.1f mm (clod radius 25 mm)\n", 1e3 * mean_from_axis);
  // a point anywhere in a 25 mm ball lies on average 3 pi R / 16 = 14.7 mm from an axis through its centre (the
  // needle enters at the top sphere, near it): the broken bonds are nearer the needle's path (9.3 mm measured)
  EXPECT_LT(mean_from_axis, 3 * std::numbers::pi * 0.025 / 16);
  // the break map at the calibration's depth: the needle went 30 mm in, so every bond it broke broke by then (the
  // snapshot is taken as the tip passes 30 mm, at the push's last sample), and the map is drawn
  std::size_t by_30mm = 0;
  for (std::size_t row = 0; row < t.row_count(); ++row) by_30mm += t.number(row, t.column("broken_by_30mm")) == 1.0;
  EXPECT_EQ(w.at("bonds_broken_by_30mm").get<std::size_t>(), by_30mm);
  EXPECT_GT(by_30mm, 0u);
  EXPECT_TRUE(std::filesystem::exists(dir / "weak" / "lab" / "broken_bonds.svg"));
}

}  // namespace
}  // namespace rollsim::test
