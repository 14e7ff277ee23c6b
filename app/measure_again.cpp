#include "app/measure_again.h"

#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <string>
#include <vector>

#include "app/measure_stage.h"
#include "app/run_driver.h"
#include "app/scene_compiler.h"
#include "app/yaml_document.h"
#include "support/atomic_file.h"
#include "support/input_error.h"
#include "calibration/sweeps/summary_lookup.h"
#include "dem/io/hdf5_run_reader.h"
#include "dem/io/io_error.h"
#include "dem/io/state_file.h"
#include "rollsim_version.h"

namespace rollsim::app {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The top-level keys in which two scene texts differ, `measure` left out: the run's physics must be the one
// measured, only the way of measuring may change.
std::vector<std::string> keys_that_differ(const std::string& ran, const std::string& now) {
  const YAML::Node a = YAML::Load(ran), b = YAML::Load(now);
  std::vector<std::string> keys;
  auto dump = [](const YAML::Node& n) { return n ? YAML::Dump(n) : std::string(); };
  for (const YAML::Node* from : {&a, &b})
    for (const auto& entry : *from) {
      const auto key = entry.first.as<std::string>();
      if (key == "measure" || std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
      if (dump(a[key]) != dump(b[key])) keys.push_back(key);
    }
  return keys;
}

bool is_measure_override(const std::string& o) { return o.rfind("measure.", 0) == 0 || o.rfind("measure=", 0) == 0; }

}  // namespace

json measure_again(const MeasureAgainOptions& options) {
  const fs::path summary_file = options.run_dir / "summary.json";
  if (!fs::exists(summary_file))
    throw dem::io::InputError(summary_file, 0, "cannot read: not a finished run's folder (no summary.json)");
  json summary = calibration::read_summary(summary_file);
  const fs::path scene_file =
      options.scene_file.empty() ? fs::path(summary.value("scene_file", std::string())) : options.scene_file;
  if (scene_file.empty()) throw dem::io::InputError(summary_file, 0, "scene_file: missing; give --scene");
  // the run's overrides, then the new measurement's (a later --set of a key wins)
  std::vector<std::string> overrides = summary.value("overrides", std::vector<std::string>{});
  for (const auto& o : options.overrides) {
    if (!is_measure_override(o))
      throw SceneError(scene_file.string(), 0, 0, o.substr(0, o.find('=')),
                       "--set of `rollsim measure` may change only the scene's `measure:` section (measure.KEY=VALUE): "
                       "the physics must be the one the run had");
    overrides.push_back(o);
  }
  const SceneSpec spec = load_scene(scene_file, overrides);
  if (!spec.measure) throw SceneError(scene_file.string(), 0, 0, "measure", "the scene measures nothing: nothing to measure again");
  const std::string state_name = summary.contains("files") ? summary["files"].value("state", std::string()) : std::string();
  if (state_name.empty())
    throw dem::io::InputError(summary_file, 0, "files.state: the run wrote no final state (output.state_file) to measure");
  const fs::path state_file = options.run_dir / state_name;
  const dem::io::RunMetadata ran = dem::io::read_run_metadata(state_file);
  // The stacking angle reads only the positions and radii of the state; the penetrometer and the compression
  // test step the scene's model on it, so for them the model must be the one the run had.
  const bool steps_the_model = spec.measure->steps_the_model();
  if (const auto differ = keys_that_differ(ran.scene_text, spec.scene_text); !differ.empty()) {
    std::string list;
    for (const auto& k : differ) list += (list.empty() ? "" : ", ") + k;
    if (steps_the_model)
      throw SceneError(scene_file.string(), 0, 0, differ.front(),
                       "differs from the scene " + state_file.string() + " was run with in " + list +
                           ": a penetrometer or compression test steps the scene's model, so only `measure:` may "
                           "change when this run is measured again");
    spdlog::warn("{} differs from the scene {} was run with in {}: the stacking angle reads only the state's "
                 "positions and radii, so it is measured all the same",
                 scene_file.string(), state_file.string(), list);
  }
  const dem::State state = dem::io::read_state_file(state_file);
  const CompiledScene compiled = compile(spec);  // the model (materials, laws, walls) the measurements use
  spdlog::info("measuring {} again: {} spheres from {}, the measure section of {}", options.run_dir.string(),
               state.particles.size(), state_file.string(), scene_file.string());
  json lab = run_measure_stage(*spec.measure, compiled.model, state, options.run_dir);
  if (summary.contains("lab") && !summary.contains("lab_before_measured_again"))
    summary["lab_before_measured_again"] = summary["lab"];  // the run's own figures, kept once
  summary["lab"] = lab;
  summary["lab_measured_again"] = {{"scene_file", scene_file.string()}, {"version", ROLLSIM_VERSION},
                                   {"overrides", options.overrides}};
  support::write_file_atomically(summary_file, summary.dump(2) + "\n");
  return lab;
}

}  // namespace rollsim::app
