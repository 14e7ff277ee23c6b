// `rollsim run` refuses a bad scene before it writes anything: each case below runs the real executable
// on the tiny scene with one line changed and asserts a non-zero exit, a message naming the file, the
// line and the key, and no output folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "tests/app/refused_scene.h"
#include "tests/app/rollsim_cli.h"
#include "tests/app/tiny_scene.h"
#include "tests/support/scratch_dir.h"

namespace rollsim::test {
namespace {

class SceneErrors : public ::testing::Test {
 protected:
  SceneErrors() { write_lid_stl(dir_ / "lid.stl"); }

  // Runs the scene with `replaced` lines; expects the refusal at `line` of scene.yaml naming `key` and
  // saying `reason`.
  void expect_refused(const std::map<int, std::string>& replaced, int line, const std::string& key,
                      const std::string& reason, const std::vector<std::string>& extra_args = {}) {
    expect_scene_refused(dir_.path(), tiny_scene(replaced), line, key, reason, extra_args);
  }

  ScratchDir dir_;
};

TEST_F(SceneErrors, TheTinySceneItselfRuns) {
  // The cases below fail because of their one change, not because the scene was broken to start with.
  write_text(dir_ / "scene.yaml", tiny_scene());
  const CliResult r = run_rollsim({"run", "scene.yaml", "-o", "out"}, dir_.path());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / "summary.json"));
}

TEST_F(SceneErrors, UnknownKeyNamesItsLineAndSuggestsTheKnownOne) {
  expect_refused({{12, "    restituton: 0.45"}}, 12, "interactions[0].restituton",
                 "unknown key; did you mean 'restitution'?");
}

TEST_F(SceneErrors, UnknownTopLevelKey) {
  expect_refused({{2, "sede: 5"}}, 2, "sede", "unknown key; did you mean 'seed'?");
}

TEST_F(SceneErrors, WrongType) {
  expect_refused({{33, "      count: many"}}, 33, "particles[0].fill.count", "must be an integer, got 'many'");
}

TEST_F(SceneErrors, NegativeRadius) {
  expect_refused({{32, "        - radius_m: -0.005"}}, 32, "particles[0].fill.sizes[0].radius_m", "must be > 0, got -0.005");
}

TEST_F(SceneErrors, RestitutionAboveOne) {
  expect_refused({{12, "    restitution: 1.5"}}, 12, "interactions[0].restitution", "must be in (0, 1], got 1.5");
}

TEST_F(SceneErrors, NegativeFriction) {
  expect_refused({{17, "    friction_static: -0.2"}}, 17, "interactions[1].friction_static", "must be >= 0, got -0.2");
}

TEST_F(SceneErrors, TimeStepAboveTheStableBoundIsRefusedWithTheRayleighTime) {
  // T_R of a 5 mm soil sphere is 7.9e-4 s, the bound 0.4 T_R = 3.2e-4 s.
  expect_refused({{4, "  step_s: 4.0e-4"}}, 4, "time.step_s", "above the stable bound 0.4 T_R = 0.0003");
  expect_refused({{4, "  step_s: 4.0e-4"}}, 4, "time.step_s", "Rayleigh time T_R = 0.00079");
}

TEST_F(SceneErrors, TimeStepAboveTheBoundRunsWhenAllowed) {
  write_text(dir_ / "scene.yaml", tiny_scene({{4, "  step_s: 4.0e-4\n  allow_unstable_step: true"}}));
  const CliResult r = run_rollsim({"run", "scene.yaml", "-o", "out"}, dir_.path());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("running anyway"), std::string::npos) << r.output;  // the warning
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / "summary.json"));
}

TEST_F(SceneErrors, AutoStepWithASafetyFractionAboveTheBound) {
  expect_refused({{4, "  step_s: auto\n  safety_fraction: 0.5"}}, 5, "time.safety_fraction", "above the stable bound");
}

TEST_F(SceneErrors, MissingMeshFile) {
  expect_refused({{26, "    shape: {type: mesh, file: no_such_lid.stl, scale: 0.001}"}}, 26, "walls[1].shape.file",
                 "file not found: 'no_such_lid.stl'");
}

TEST_F(SceneErrors, MissingInteractionPairIsNamed) {
  expect_refused({{15, ""}, {16, ""}, {17, ""}, {18, ""}}, 11, "interactions",
                 "no interaction for the pair [soil, steel] (particles of 'soil' meet wall 'box' of 'steel')");
}

TEST_F(SceneErrors, UnknownMaterialOfAWall) {
  expect_refused({{21, "    material: stell"}}, 21, "walls[0].material", "unknown material 'stell'");
}

TEST_F(SceneErrors, RegionTooSmallForItsCount) {
  // 150 spheres would fill 57 % of the region: more than random addition reaches (~38 %)
  expect_refused({{33, "      count: 150"}}, 33, "particles[0].fill.count", "region fill: placed only");
  // 4000 would need 15 times its volume: refused before anything is allocated
  expect_refused({{33, "      count: 4000"}}, 33, "particles[0].fill.count", "more than the region of 0.0001375 m^3 can hold");
}

TEST_F(SceneErrors, BadValueFromSetNamesTheOverride) {
  expect_refused({}, 12, "interactions[0].restitution", "(set by --set interactions[0].restitution=1.5)",
                 {"--set", "interactions[0].restitution=1.5"});
}

TEST_F(SceneErrors, UnknownKeyAddedBySet) {
  const CliResult r = [&] {
    write_text(dir_ / "scene.yaml", tiny_scene());
    return run_rollsim({"run", "scene.yaml", "-o", "out", "--set", "time.duraton_s=1"}, dir_.path());
  }();
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("key 'time.duraton_s': unknown key; did you mean 'duration_s'?"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out"));
}

}  // namespace
}  // namespace rollsim::test
