// `rollsim check`: a scene read and compiled without running, and the numbers it says a run will write
// (app/scene_plan.h) held against what runs of the same scene do write, both ways: every key a finished run
// always writes is planned, and every number a run wrote was planned.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "calibration/sweeps/summary_lookup.h"
#include "tests/app/reduced_seedbed_scene.h"
#include "tests/app/rollsim_cli.h"
#include "tests/app/tiny_scene.h"
#include "tests/support/scratch_dir.h"

namespace rollsim::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Plan {
  std::set<std::string> all, always;
};

Plan check(const ScratchDir& dir, const std::string& scene) {
  const CliResult r = run_rollsim({"check", scene, "--json"}, dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  // the JSON is the last thing printed (the scene's log lines come before it, on stderr)
  const json j = json::parse(r.output.substr(r.output.find("{\n")));
  Plan p;
  for (const auto& k : j.at("summary_keys")) {
    p.all.insert(k.at("key").get<std::string>());
    if (k.at("always").get<bool>()) p.always.insert(k.at("key").get<std::string>());
  }
  EXPECT_FALSE(fs::exists(dir / "out")) << "check wrote a run folder";
  return p;
}

std::set<std::string> written(const ScratchDir& dir, const std::string& scene) {
  const CliResult r = run_rollsim({"run", scene, "-o", "out"}, dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto keys = calibration::numeric_keys(json::parse(read_text(dir / "out" / "summary.json")));
  return {keys.begin(), keys.end()};
}

void expect_plan_matches_run(const Plan& plan, const std::set<std::string>& run) {
  for (const auto& key : plan.always) EXPECT_TRUE(run.count(key)) << "planned, not written: " << key;
  for (const auto& key : run) EXPECT_TRUE(plan.all.count(key)) << "written, not planned: " << key;
}

TEST(CheckCommand, PlannedKeysAreTheNumbersARunOfTheTinySceneWrites) {
  ScratchDir dir;
  write_lid_stl(dir / "lid.stl");
  write_text(dir / "scene.yaml", tiny_scene());
  const Plan plan = check(dir, "scene.yaml");
  EXPECT_TRUE(plan.always.count("walls.lid.mean_force_N.2"));
  EXPECT_TRUE(plan.always.count("particle_steps_per_s"));
  const auto run = written(dir, "scene.yaml");
  EXPECT_GT(run.size(), 50u);
  expect_plan_matches_run(plan, run);
}

// The machine's pass (each roller's figures, each profile's flatness) and the penetrometer after it.
TEST(CheckCommand, PlannedKeysAreTheNumbersAMachinesPassAndItsPenetrometerWrite) {
  ScratchDir dir;
  write_text(dir / "scene.yaml",
             reduced_seedbed_scene(
                 {{36, "measure: {penetrometer: {at_m: [0.1, 0.06], material: steel, speed_m_s: 0.05, depth_m: 0.02}}"}}));
  const Plan plan = check(dir, "scene.yaml");
  EXPECT_TRUE(plan.always.count("machine.bodies.pressure_roller.mean_sinkage_m"));
  EXPECT_TRUE(plan.always.count("machine.profiles.centre_line.flatness_after_m"));
  EXPECT_TRUE(plan.all.count("lab.firmness_kPa_at_depth_mm.20"));
  EXPECT_FALSE(plan.all.count("lab.firmness_kPa_at_depth_mm.50")) << "the needle goes 20 mm (and 50 mm more at most)";
  expect_plan_matches_run(plan, written(dir, "scene.yaml"));
}

TEST(CheckCommand, AResponseNoRunWritesFailsNamingIt) {
  ScratchDir dir;
  write_lid_stl(dir / "lid.stl");
  write_text(dir / "scene.yaml", tiny_scene());
  EXPECT_EQ(run_rollsim({"check", "scene.yaml", "--response", "walls.box.mean_force_N.2"}, dir.path()).exit_code, 0);
  const CliResult r = run_rollsim({"check", "scene.yaml", "--response", "lab.stacking_angle_deg"}, dir.path());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("no run of scene.yaml writes 'lab.stacking_angle_deg'"), std::string::npos) << r.output;
  // a scene that does not compile fails with the scene reader's message, file, line and key
  write_text(dir / "scene.yaml", tiny_scene({{33, "      count: -4"}}));
  const CliResult bad = run_rollsim({"check", "scene.yaml"}, dir.path());
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("scene.yaml:33:"), std::string::npos) << bad.output;
}

// `rollsim calibrate` refuses a misspelt response before the first run: no run folder is made.
TEST(CheckCommand, CalibrateRefusesAResponseNoRunWritesBeforeAnyRun) {
  ScratchDir dir;
  write_lid_stl(dir / "lid.stl");
  write_text(dir / "scene.yaml", tiny_scene());
  write_text(dir / "tiny.cal.yaml",
             "name: tiny\nscene: scene.yaml\nresponse: {key: lab.stacking_angel_deg}\ntarget: {value: 39.0}\n"
             "factors:\n  - {name: mu, key: interactions.0.friction_static, low: 0.2, high: 0.6}\n"
             "response_surface: {design: central_composite, alpha: rotatable, centre_points: 2, model: quadratic}\n");
  const CliResult r = run_rollsim({"calibrate", "tiny.cal.yaml", "-o", "out"}, dir.path());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("tiny.cal.yaml: key 'response': no run of"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("'lab.stacking_angel_deg'"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "1-response-surface" / "sweep")) << r.output;
}

// `rollsim sweep` the same, with its fixed --set values applied to the scene it compiles.
TEST(CheckCommand, SweepRefusesAResponseNoRunWritesBeforeAnyRun) {
  ScratchDir dir;
  write_lid_stl(dir / "lid.stl");
  write_text(dir / "scene.yaml", tiny_scene());
  write_text(dir / "design.csv", "run,interactions.0.friction_static\n1,0.3\n2,0.5\n");
  const CliResult r = run_rollsim({"sweep", "scene.yaml", "--design", "design.csv", "--response",
                                   "walls.lid.mean_force_N.2", "--response", "walls.lids.mean_force_N.2", "-o", "out"},
                                  dir.path());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--response 'walls.lids.mean_force_N.2': no run of scene.yaml writes it"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("nearest: walls.lid"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "runs")) << r.output;
  // a fixed --set the scene refuses fails the same way, before any run
  const CliResult bad = run_rollsim({"sweep", "scene.yaml", "--design", "design.csv", "--response",
                                     "walls.lid.mean_force_N.2", "--set", "time.duration_s=-1", "-o", "out"},
                                    dir.path());
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("sweep: the scene does not compile"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "runs")) << bad.output;
}

// Every shipped scene and CAL file reads and compiles (a copy of scenes/ with the machine files, the paper's data and
// the clod template library it reads, so a template not in the library would be packed into the copy's own cache,
// not the source tree's).
TEST(CheckCommand, EveryShippedSceneAndCalFileCompiles) {
  ScratchDir dir;
  const fs::path source(ROLLSIM_SOURCE_DIR);
  for (const char* folder : {"scenes", "machines", "data/paper", "data/clod_templates"}) {
    fs::create_directories(dir / folder);
    fs::copy(source / folder, dir / folder, fs::copy_options::recursive);
  }
  const CliResult r = run_rollsim({"check", "--all", "scenes"}, dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("ok   scenes/stacking_box.yaml"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ok   scenes/calibration/firmness_bonded.cal.yaml (CAL file)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" 0 failed"), std::string::npos) << r.output;
  // every clod the shipped scenes and CAL files place is in the shipped library (data/clod_templates/README.md):
  // none is packed, so the check takes seconds on a fresh machine and every machine places the same spheres
  EXPECT_NE(r.output.find("from the library"), std::string::npos) << r.output;
  const auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (auto at = r.output.find(what); at != std::string::npos; at = r.output.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_GT(count(" packed, "), 0u) << r.output;
  EXPECT_EQ(count("clod templates: 0 packed, "), count(" packed, ")) << r.output;
}

}  // namespace
}  // namespace rollsim::test
