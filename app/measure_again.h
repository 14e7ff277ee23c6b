#pragma once
// `rollsim measure DIR`: the measurements of a finished run made again on the state it ended in, with the
// scene's `measure:` section as it is now, as EDEM's Analyst re-analyses a saved deck without simulating it
// again. A changed measuring rule (a pile angle's fit points, its band) is then applied to every finished
// design run of a calibration at the cost of reading its state, not of running it: the rows' summary.json
// take the new figures, and `rollsim calibrate` / `rollsim sweep`, which read the responses from the
// summaries each time, go on with them.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rollsim::app {

struct MeasureAgainOptions {
  std::filesystem::path run_dir;     // holds summary.json and the final state (output.state_file)
  std::filesystem::path scene_file;  // empty: the scene the run names in its summary.json
  // `measure.key=value` settings applied after the run's own overrides (a key set again takes the new value): only
  // the way of measuring may change, the physics must be the one that ran
  std::vector<std::string> overrides;
};

// Reads DIR/summary.json and the final state, rewrites DIR/lab/ and summary.json's `lab` (atomically; the
// figures it replaces are kept under `lab_before_measured_again`, the latest measurement's source under
// `lab_measured_again`), and returns the new `lab`. Refused (SceneError, dem::io::InputError), nothing
// written: a folder without summary.json or final state, a scene without `measure:`, an override outside
// `measure.`, and,
// for a penetrometer or compression test (they step the scene's model on the state), a scene that differs
// from the run's in anything other than its `measure:` section. The stacking angle reads only the state's
// positions and radii: there a difference is named in the log, not refused. A run with a machine's pass is measured
// on the bed the pass left (its state file: the finished seedbed at rest, with the bonds the pass did not break),
// as the run measured it: the same points give the same figures, bit for bit.
nlohmann::json measure_again(const MeasureAgainOptions& options);

}  // namespace rollsim::app
