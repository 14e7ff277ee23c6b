// `rollsim measure DIR`: a finished run measured again from its final state with the scene's measure section
// as it is now, through the real executable. The figures are those the measuring routine gives on the state
// file itself; the run's own figures are kept; a folder that is not a finished run and a scene that measures
// nothing are refused with nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <nlohmann/json.hpp>

#include "dem/io/state_file.h"
#include "lab/pile_angle.h"
#include "tests/app/reduced_stacking_scene.h"
#include "tests/app/rollsim_cli.h"
#include "tests/support/scratch_dir.h"

namespace rollsim::test {
namespace {

std::string with_measure(std::string scene, const std::string& measure_line) {
  const std::string old = "  stacking_angle: {column_width_m: 0.01, x_min_m: 0.0}";
  const auto at = scene.find(old);
  EXPECT_NE(at, std::string::npos);
  return scene.replace(at, old.size(), measure_line);
}

TEST(MeasureCommand, AFinishedRunIsMeasuredAgainWithTheSceneAsItIsNow) {
  ScratchDir dir;
  write_text(dir / "pile.yaml", reduced_stacking_scene(0.3, 0.05));
  // the fill of 900 spheres and the first 0.8 s of the baffle's lift: a fill with a face that has not yet
  // become a slope is what the two fit rules part on
  const CliResult run = run_rollsim({"run", "pile.yaml", "-o", "pile", "--set", "output.state_file=end.h5", "--set",
                                     "time.stop_when.min_time_s=1.1", "--set", "time.stop_when.max_time_s=1.2"},
                                    dir.path());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto before = nlohmann::json::parse(read_text(dir / "pile" / "summary.json"));
  EXPECT_EQ(before.at("lab").at("stacking").at("fit_points"), "column_tops");

  write_text(dir / "contour.yaml",
             with_measure(reduced_stacking_scene(0.3, 0.05),
                          "  stacking_angle: {column_width_m: 0.01, x_min_m: 0.0, flanks: right, fit_points: contour, "
                          "min_flank_height_m: 0.02}"));
  const CliResult again = run_rollsim({"measure", "pile", "--scene", "contour.yaml"}, dir.path());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  const auto after = nlohmann::json::parse(read_text(dir / "pile" / "summary.json"));
  EXPECT_EQ(after.at("lab").at("stacking").at("fit_points"), "contour");
  EXPECT_EQ(after.at("lab_before_measured_again"), before.at("lab"));  // the run's own figures are kept
  EXPECT_EQ(after.at("lab_measured_again").at("scene_file"), "contour.yaml");
  EXPECT_EQ(after.at("steps"), before.at("steps"));  // the rest of the summary is the run's
  EXPECT_TRUE(std::filesystem::exists(dir / "pile" / "lab" / "pile_fit_points.csv"));

  // the same figure as the routine gives on the state file with those options
  const dem::State state = dem::io::read_state_file(dir.path() / "pile" / "end.h5");
  lab::PileAngleOptions o;
  o.column_width_m = 0.01;
  o.x_min_m = 0.0;
  o.flanks = lab::PileFlanks::right;
  o.fit_points = lab::PileFitPoints::contour;
  o.min_flank_height_m = 0.02;
  const lab::PileAngle direct = lab::measure_pile_angle(state.particles.position, state.particles.radius, o);
  ASSERT_TRUE(direct.angle_deg().has_value());
  EXPECT_DOUBLE_EQ(after.at("lab").at("stacking_angle_deg").get<double>(), *direct.angle_deg());
  EXPECT_FALSE(after.at("lab").at("stacking").at("flanks").contains("left"));
  // 1.2 s: the fill stands 0.09 m high in the box, the baffle's edge 40 mm up, a few spheres ran out. Column
  // tops give no line (the face is one column's step, fewer than 3 tops in the band); the contour has the face.
  EXPECT_FALSE(before.at("lab").contains("stacking_angle_deg"));
  EXPECT_GT(*direct.angle_deg(), 60.0);
  EXPECT_GT(after.at("lab").at("stacking").at("flanks").at("right").at("largest_step_m").get<double>(), 0.05);
  std::printf("contour: %.1f deg, largest step %.3f m\n", *direct.angle_deg(), direct.right.largest_step_m);

  // measured a second time: the run's own figures stay the ones kept
  const CliResult third = run_rollsim({"measure", "pile"}, dir.path());  // the scene the summary names
  ASSERT_EQ(third.exit_code, 0) << third.output;
  const auto back = nlohmann::json::parse(read_text(dir / "pile" / "summary.json"));
  EXPECT_EQ(back.at("lab"), before.at("lab"));
  EXPECT_EQ(back.at("lab_before_measured_again"), before.at("lab"));

  // another soil: the angle reads only positions and radii, so it is measured, and the difference is named
  write_text(dir / "other_soil.yaml", reduced_stacking_scene(0.9, 0.05));
  const CliResult other = run_rollsim({"measure", "pile", "--scene", "other_soil.yaml"}, dir.path());
  EXPECT_EQ(other.exit_code, 0) << other.output;
  EXPECT_NE(other.output.find("differs from the scene"), std::string::npos) << other.output;
  EXPECT_NE(other.output.find("in interactions"), std::string::npos) << other.output;
}

TEST(MeasureCommand, WhatIsNotAFinishedRunOrMeasuresNothingIsRefused) {
  ScratchDir dir;
  const CliResult nowhere = run_rollsim({"measure", "no_such_run"}, dir.path());
  EXPECT_NE(nowhere.exit_code, 0);
  EXPECT_NE(nowhere.output.find("no_such_run/summary.json"), std::string::npos) << nowhere.output;
  EXPECT_NE(nowhere.output.find("not a finished run's folder"), std::string::npos) << nowhere.output;

  // a run without a final state
  write_text(dir / "pile.yaml", reduced_stacking_scene(0.3, 0.05));
  ASSERT_EQ(run_rollsim({"run", "pile.yaml", "-o", "pile", "--set", "time.stop_when.min_time_s=0.04", "--set",
                         "time.stop_when.max_time_s=0.05"},
                        dir.path())
                .exit_code,
            0);
  const std::string summary = read_text(dir / "pile" / "summary.json");
  const CliResult stateless = run_rollsim({"measure", "pile"}, dir.path());
  EXPECT_NE(stateless.exit_code, 0);
  EXPECT_NE(stateless.output.find("the run wrote no final state (output.state_file)"), std::string::npos)
      << stateless.output;

  // a --set outside the measure section: the physics must stay the run's
  const CliResult physics = run_rollsim({"measure", "pile", "--set", "seed=7"}, dir.path());
  EXPECT_NE(physics.exit_code, 0);
  EXPECT_NE(physics.output.find("key 'seed': --set of `rollsim measure` may change only the scene's `measure:`"),
            std::string::npos)
      << physics.output;

  // a scene that measures nothing
  std::string bare = reduced_stacking_scene(0.3, 0.05);
  const auto at = bare.find("measure:\n");
  bare.erase(at, bare.find("output:") - at);
  write_text(dir / "bare.yaml", bare);
  const CliResult nothing = run_rollsim({"measure", "pile", "--scene", "bare.yaml"}, dir.path());
  EXPECT_NE(nothing.exit_code, 0);
  EXPECT_NE(nothing.output.find("key 'measure': the scene measures nothing"), std::string::npos) << nothing.output;
  EXPECT_EQ(read_text(dir / "pile" / "summary.json"), summary);  // nothing written
}

}  // namespace
}  // namespace rollsim::test
