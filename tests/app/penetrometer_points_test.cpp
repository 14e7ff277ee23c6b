// A penetrometer read at several points through `rollsim run`: a point whose needle meets no soil (the sphere under
// it slides away before the push) is reported and left out of the means, and the other points stand; only when every
// point fails is the run an error. Two 10 mm spheres on a steel floor, one at rest, one sliding at 2 m/s.
#include <gtest/gtest.h>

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

std::string scene(const std::string& points) {
  return "name: two_points\n"
         "time: {step_s: auto, duration_s: 0.001}\n"
         "domain: {lo_m: [-1, -1, -0.01], hi_m: [2, 2, 0.5]}\n"
         "contact_law: {normal: hertz, damping: hertz_restitution, tangential: mindlin_no_slip, rolling: cdt}\n"
         "materials:\n"
         "  soil:  {density_kg_m3: 2680, shear_modulus_Pa: 1.2e6, poisson_ratio: 0.38}\n"
         "  steel: {density_kg_m3: 7850, shear_modulus_Pa: 7.0e10, poisson_ratio: 0.3}\n"
         "interactions:\n"
         "  - {pair: [soil, soil], restitution: 0.45, friction_static: 0.32, friction_rolling: 0.10}\n"
         "  - {pair: [soil, steel], restitution: 0.40, friction_static: 0.51, friction_rolling: 0.15}\n"
         "walls:\n"
         "  - {name: floor, material: steel, shape: {type: plane, normal: [0, 0, 1]}}\n"
         "particles:\n"
         "  - state_file: {file: bed.h5, material: soil}\n"
         "measure:\n"
         "  penetrometer: {points_m: " + points + ", material: steel, speed_m_s: 0.05, depth_m: 0.002, crop_half_width_m: 0.03, side_walls: \"off\"}\n";
}

TEST(PenetrometerPoints, APointThatMeetsNoSoilIsLeftOutAndTheOthersStand) {
  ScratchDir dir;
  dem::State bed;
  bed.particles.add(0, dem::Vec3(0.0, 0.0, 0.005), 0.005, 2680.0, 0, -1);  // at rest on the floor
  bed.particles.add(1, dem::Vec3(0.5, 0.5, 0.005), 0.005, 2680.0, 0, -1);
  bed.particles.velocity[1] = dem::Vec3(2.0, 0.0, 0.0);                     // slides away from under its needle
  dem::io::write_state_file(dir / "bed.h5", bed);

  write_text(dir / "scene.yaml", scene("[[0.0, 0.0], [0.5, 0.5]]"));
  const CliResult run = run_rollsim({"run", "scene.yaml", "-o", "run"}, dir.path());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("penetrometer point 2 of 2 left out of the means"), std::string::npos) << run.output;
  const json lab = json::parse(read_text(dir / "run" / "summary.json")).at("lab");
  EXPECT_EQ(lab.at("penetrometer").at("points").get<int>(), 1);
  EXPECT_EQ(lab.at("penetrometer").at("points_failed").get<int>(), 1);
  const json& at = lab.at("penetrometer").at("at");
  ASSERT_EQ(at.size(), 2u);
  EXPECT_FALSE(at[0].contains("failed"));
  EXPECT_NE(at[1].at("failed").get<std::string>().find("met no soil"), std::string::npos) << at[1];
  // the means are those of the point that was measured
  EXPECT_EQ(lab.at("firmness_kPa_at_depth_mm"), at[0].at("firmness_kPa_at_depth_mm"));

  // every point over a sliding sphere: nothing was measured, and the run says so
  write_text(dir / "sliding.yaml", scene("[[0.5, 0.5], [0.5, 0.5]]"));
  const CliResult none = run_rollsim({"run", "sliding.yaml", "-o", "none"}, dir.path());
  EXPECT_NE(none.exit_code, 0);
  EXPECT_NE(none.output.find("every one of the 2 penetrometer points failed; the first: penetrometer: the needle at"),
            std::string::npos)
      << none.output;
  EXPECT_FALSE(fs::exists(dir / "none" / "summary.json"));
}

}  // namespace
}  // namespace rollsim::test
