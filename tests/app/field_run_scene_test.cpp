// The field run's two scenes through the real executable, reduced by --set: scenes/field_bed.yaml settles a
// 0.7 x 0.12 x 0.06 m bed of Table 1 with bonded clods of 30, 40 and 50 mm (one template each), and
// scenes/field_run.yaml takes its bed.h5 for a 0.2 s pass of the device as the machine-scene test reduces it (the
// cone halved, an 80 mm slice of the pressure roller, 3 kg of frame), placed clear of the clods standing out, then
// reads the finished bed at two penetrometer points. What the pass broke stays broken for the needle, and the soil
// is counted in Table 1's size classes before and after. `rollsim measure` reads the same finished bed again.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "dem/io/state_file.h"
#include "tests/app/rollsim_cli.h"
#include "tests/support/scratch_dir.h"

namespace rollsim::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kScenes = fs::path(ROLLSIM_SOURCE_DIR) / "scenes";

TEST(FieldRunScene, AReducedBedPassedAndReadAtTwoPointsKeepsWhatThePassBroke) {
  ScratchDir dir;
  const CliResult bed = run_rollsim({"run", (kScenes / "field_bed.yaml").string(), "-o", "bed",
                                     "--set", "particles.0.soil_bed.bin_m=[0.7, 0.12, 0.06]",
                                     "--set", "particles.0.soil_bed.classes.2.clod.diameter_m=0.03",
                                     "--set", "particles.0.soil_bed.classes.3.clod.diameter_m=0.04",
                                     "--set", "particles.0.soil_bed.classes.4.clod.diameter_m=0.05",
                                     "--set", "particles.0.soil_bed.templates_per_class=1",
                                     // the cache is relative to the scene file: in the scratch folder, not the source tree
                                     "--set", "particles.0.soil_bed.template_cache_dir=" + (dir / "templates").string(),
                                     // bonds that a roller can break: a 0.5 mm stretch at the paper's stiffness
                                     "--set", "interactions.0.bond.normal_strength_Pa=1000",
                                     "--set", "interactions.0.bond.shear_strength_Pa=1000",
                                     "--set", "walls.2.position_m=[0.7, 0, 0]",
                                     "--set", "walls.4.position_m=[0, 0.12, 0]",
                                     "--set", "domain.hi_m=[0.72, 0.14, 0.5]",
                                     "--set", "time.stop_when.kinetic_energy_below_J=1e-5",
                                     "--set", "time.stop_when.min_time_s=0.25",
                                     "--set", "time.stop_when.max_time_s=0.45",
                                     "--set", "output.snapshot_interval_s=1.0"},
                                    dir.path());
  ASSERT_EQ(bed.exit_code, 0) << bed.output;
  const std::string machine = "machine.set.";
  const CliResult run = run_rollsim(
      {"run", (kScenes / "field_run.yaml").string(), "-o", "run",
       "--set", "particles.0.state_file.file=" + (dir / "bed" / "bed.h5").string(),
       "--set", "interactions.0.bond.normal_strength_Pa=1000",
       "--set", "interactions.0.bond.shear_strength_Pa=1000",
       "--set", "walls.2.position_m=[0.7, 0, 0]",
       "--set", "walls.4.position_m=[0, 0.12, 0]",
       "--set", "domain.hi_m=[0.72, 0.14, 0.5]",
       "--set", machine + "rollers/0/shape/radius_m=0.1125",
       "--set", machine + "rollers/0/shape/wall_thickness_m=0.004",
       "--set", machine + "rollers/0/position_m=[-0.35, 0.000625, -0.3375]",
       "--set", machine + "rollers/1/shape/length_m=0.08",
       "--set", machine + "frame/mass_kg=3.0",
       "--set", machine + "hitch/slider_mass_kg=1.0",
       "--set", "machine.pivot_m=[0.86, 0.06, auto]",
       "--set", "machine.duration_s=0.2",
       "--set", "machine.steady_from_s=0.1",
       "--set", "machine.profiles=[{name: across, start_m: [0.12, 0.01, 0], end_m: [0.12, 0.11, 0]}]",
       "--set", "measure.penetrometer.points_m=[[0.1, 0.04], [0.1, 0.08]]",
       "--set", "measure.penetrometer.speed_m_s=0.05",
       "--set", "measure.penetrometer.depth_m=0.02", "--set", "measure.penetrometer.depth_from=first_contact",
       "--set", "output.snapshot_interval_s=1.0",
       "--set", "output.state_file=finished.h5"},
      dir.path());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const json s = json::parse(read_text(dir / "run" / "summary.json"));
  const json& m = s.at("machine");
  const json& soil = m.at("soil");
  std::printf("placed %.1f mm above the mean surface; bonds %lld -> %lld; pieces >= 110 / 70-109 / 30-69 / 10-29 / "
              "<= 10 mm after: %lld / %lld / %lld / %lld / %lld\n",
              1e3 * m.at("placement_lift_m").get<double>(), soil.at("bonds_before").get<long long>(),
              soil.at("bonds_after").get<long long>(), soil["size_classes"]["ge110"]["count_after"].get<long long>(),
              soil["size_classes"]["70_109"]["count_after"].get<long long>(),
              soil["size_classes"]["30_69"]["count_after"].get<long long>(),
              soil["size_classes"]["10_29"]["count_after"].get<long long>(),
              soil["size_classes"]["le10"]["count_after"].get<long long>());
  // the finished bed rested 0.2 s without the machine before the needle and the state file
  EXPECT_NEAR(m.at("settled_after_pass_s").get<double>(), 0.2, 1e-3);
  // the clods stand out of the settled bed: placed at the mean surface the rollers would start inside them
  EXPECT_GT(m.at("placement_lift_m").get<double>(), 0.0);
  // the pass broke bonds, and the broken clods gave pieces: more fines than before, the mass shares sum to one
  EXPECT_GT(soil.at("bonds_broken").get<long long>(), 0);
  EXPECT_EQ(soil.at("bonds_before").get<long long>() - soil.at("bonds_after").get<long long>(),
            soil.at("bonds_broken").get<long long>());
  EXPECT_GT(soil["size_classes"]["le10"]["count_after"].get<long long>(),
            soil["size_classes"]["le10"]["count_before"].get<long long>());
  // the run's state file is the finished bed, not the bed before the pass
  const dem::State finished = dem::io::read_state_file(dir / "run" / "finished.h5");
  EXPECT_EQ(static_cast<long long>(finished.bonds.size()), soil.at("bonds_after").get<long long>());
  double share = 0.0;
  for (const auto& [label, c] : soil.at("size_classes").items()) share += c.at("mass_fraction_after").get<double>();
  EXPECT_NEAR(share, 1.0, 1e-9);
  // Bekker's compaction resistance beside the draft: W 3 sqrt(z / D) / ((3 - n)(n + 1)), n = 1, D = 0.13 m
  const json& roller = m.at("bodies").at("pressure_roller");
  const double z = std::max(0.0, roller.at("mean_sinkage_m").get<double>()), W = roller.at("mean_vertical_N").get<double>();
  EXPECT_NEAR(roller.at("bekker_compaction_resistance_N").get<double>(), W * 3.0 * std::sqrt(z / 0.13) / 4.0,
              1e-9 * (1.0 + std::abs(W)));
  // two points, each its own push into the same finished bed; the curve is their mean
  const json& lab = s.at("lab");
  const json& at = lab.at("penetrometer").at("at");
  ASSERT_EQ(at.size(), 2u);
  EXPECT_EQ(lab.at("penetrometer").at("points").get<int>(), 2);
  for (const char* depth : {"5", "10", "20"}) {
    const double a = at[0]["firmness_kPa_at_depth_mm"][depth].get<double>();
    const double b = at[1]["firmness_kPa_at_depth_mm"][depth].get<double>();
    EXPECT_NEAR(lab["firmness_kPa_at_depth_mm"][depth].get<double>(), 0.5 * (a + b), 1e-9 * (1 + a + b));
    EXPECT_NEAR(lab["firmness_kPa_sd_at_depth_mm"][depth].get<double>(), std::abs(a - b) / std::sqrt(2.0),
                1e-9 * (1 + a + b));
  }
  // each point's column brought its bonds to the push (the bed as the pass left it, not re-formed)
  for (const json& p : at) {
    EXPECT_GT(p["penetrometer"]["bonds_at_push"].get<double>(), 0.0);
    EXPECT_GT(p["penetrometer"]["fixed_particles"].get<double>(), 0.0);  // held by a frozen shell of the bed
  }
  EXPECT_TRUE(fs::exists(dir / "run" / "lab" / "point_1_penetration.csv"));
  EXPECT_TRUE(fs::exists(dir / "run" / "lab" / "point_2_firmness_curve.svg"));
  // measured again from the run's state file (the finished bed) at the second point alone: the same push, the same
  // figures to the bit, and the run's own two points kept beside them
  const CliResult again = run_rollsim({"measure", "run", "--set", "measure.penetrometer.points_m=[[0.1, 0.08]]"},
                                      dir.path());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  const json s2 = json::parse(read_text(dir / "run" / "summary.json"));
  ASSERT_EQ(s2.at("lab").at("penetrometer").at("points").get<int>(), 1);
  for (const char* depth : {"5", "10", "20"})
    EXPECT_EQ(s2["lab"]["firmness_kPa_at_depth_mm"][depth].get<double>(),
              at[1]["firmness_kPa_at_depth_mm"][depth].get<double>())
        << depth << " mm";
  EXPECT_EQ(s2.at("lab_before_measured_again"), lab);
  // and `rollsim compare` reads the run as one repeat of Table 13's field run
  const CliResult cmp = run_rollsim({"compare", "--paper-data", std::string(ROLLSIM_SOURCE_DIR) + "/data/paper",
                                     "--seedbed", "run", "--seedbed", "run"},
                                    dir.path());
  ASSERT_EQ(cmp.exit_code, 0) << cmp.output;
  EXPECT_NE(cmp.output.find("flatness_after_finishing_mm"), std::string::npos);
  EXPECT_NE(cmp.output.find("cannot be an S_d"), std::string::npos);
}

}  // namespace
}  // namespace rollsim::test
