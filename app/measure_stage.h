#pragma once
// The last stage of a run with a `measure:` section (app/measure_section.h): on the bed as the run left it,
// the stacking angle and/or the penetrometer; writes DIR/lab/ (pile_boundary.csv, pile_side_view.svg,
// penetration.csv, firmness_curve.svg) and returns summary.json's `lab`.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/measure_section.h"
#include "dem/bonds.h"
#include "dem/model.h"
#include "dem/particles.h"
#include "dem/state.h"

namespace rollsim::app {

// Throws std::invalid_argument (no soil under the probe) and dem::io::OutputError (a file that cannot be
// written); calibration::InputError for a measured-firmness CSV without its columns.
// bonds: the bed's bonds as the run left them (their particle indices those of `bed`), or nullptr; the
// penetrometer keeps them, and forms the bed's bonds afresh without them.
// contacts: the run's state whose particles `bed` are (same indexing), or nullptr: its contact histories and wall
// contacts go with a sample the penetrometer takes whole (a lone clod), which then does not start again from
// fresh contacts.
nlohmann::json run_measure_stage(const MeasureSectionSpec& measure, const dem::Model& model, const dem::Particles& bed,
                                 const dem::BondList* bonds, const std::filesystem::path& output_dir,
                                 const dem::State* contacts = nullptr);

}  // namespace rollsim::app
