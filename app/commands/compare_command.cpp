// rollsim compare [--paper-data DIR] [--stacking RUN ...] [--penetration RUN ...] [--seedbed RUN ...] [--profile LINE ...]
// [--csv FILE]: simulated against measured for every row of the paper's Tables 2, 12 and 13 and its
// stacking angle (lab/paper_comparison.h), with this tool's values read from the runs' summary.json:
//   stacking run     lab.stacking_angle_deg (several runs: their mean, with the spread in the condition)
//   penetration run  lab.block_diameter_mm and lab.firmness_kPa_at_depth_mm.{5,10,20,30,50} (runs of one size:
//                    their mean and SD, and the curve's RMSE, f(30)/f(10) and f(50) per size); with --depth cone_base
//                    lab.firmness_kPa_at_cone_base_depth_mm instead
//   seedbed run      machine.profiles.<LINE>.flatness_before_m / flatness_after_m (the mean over the run's lines, or
//                    over the --profile lines), lab.firmness_50mm_kPa (the mean over its penetrometer points; with
//                    --depth cone_base lab.firmness_kPa_at_cone_base_depth_mm.50); several
//                    runs (bed seeds) are repeats, with mean and SD
// Rows without a run print "-". Keys and the error definition: docs/lab.md.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/command_registry.h"
#include "support/atomic_file.h"
#include "support/csv_table.h"
#include "lab/paper_comparison.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct CompareOptions {
  std::string paper_data = "data/paper";  // the repository's copy, from the repository root
  std::vector<std::string> stacking;
  std::vector<std::string> penetration;
  std::vector<std::string> seedbed;
  std::vector<std::string> profile;
  std::string csv;
  // which of the penetrometer's readings the penetration runs are compared by (docs/lab.md, "Which depth, which S"):
  // the tip's depth below first contact, or the cone base's below the surface (the hand instrument's)
  std::string depth = "first_contact";
};

json read_summary(const std::string& run_dir) {
  const fs::path file = fs::path(run_dir) / "summary.json";
  std::ifstream in(file);
  if (!in) throw rollsim::app::CommandFailure{fmt::format("{}: no summary.json (a finished run's folder?)", file.string())};
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw rollsim::app::CommandFailure{fmt::format("{}: not JSON: {}", file.string(), e.what())};
  }
}

// The number at a JSON pointer ("/lab/stacking_angle_deg"), or a failure naming the file and key.
double number_at(const json& summary, const std::string& run_dir, const std::string& pointer) {
  const json::json_pointer p(pointer);
  if (!summary.contains(p) || !summary.at(p).is_number())
    throw rollsim::app::CommandFailure{fmt::format("{}/summary.json: key '{}' missing or not a number", run_dir,
                                                   pointer.substr(1))};
  return summary.at(p).get<double>();
}

void add_compare_command(CLI::App& root) {
  auto* cmd = root.add_subcommand("compare", "Simulated against measured: the paper's Tables 2, 12, 13 and stacking angle");
  auto o = std::make_shared<CompareOptions>();
  cmd->add_option("--paper-data", o->paper_data, "Folder of the paper's table CSVs")->capture_default_str();
  cmd->add_option("--stacking", o->stacking, "Run folder of a stacking-box run (repeatable: seeds, mean and spread)");
  cmd->add_option("--penetration", o->penetration,
                  "Run folder of a penetration run (repeatable: runs of one clod size are repeats, with mean and SD)");
  cmd->add_option("--seedbed", o->seedbed,
                  "Run folder of a seedbed-finishing run (repeatable: bed seeds are repeats, with mean and SD)");
  cmd->add_option("--profile", o->profile,
                  "Pin-board line of the seedbed runs for flatness (repeatable; default: every line of the run, their mean)");
  cmd->add_option("--csv", o->csv, "Also write the rows as CSV");
  cmd->add_option("--depth", o->depth,
                  "Penetrometer reading of penetration and seedbed runs: first_contact (the tip's depth below where it "
                  "met soil) or cone_base (the cone base's depth below the surface, as a hand penetrometer is read)")
      ->check(CLI::IsMember({"first_contact", "cone_base"}))
      ->capture_default_str();
  cmd->callback([o] {
    const bool cone_base = o->depth == "cone_base";  // the hand instrument's reading instead of the tip's
    std::vector<rollsim::lab::ComparisonRow> rows;
    try {
      rows = rollsim::lab::paper_rows(o->paper_data);
    } catch (const std::exception& e) {
      throw rollsim::app::CommandFailure{fmt::format("--paper-data {}: {}", o->paper_data, e.what())};
    }
    rollsim::lab::SimulatedValues v;
    for (const std::string& run : o->stacking)
      v.stacking_angles_deg.push_back(number_at(read_summary(run), run, "/lab/stacking_angle_deg"));
    for (const std::string& run : o->penetration) {
      const json s = read_summary(run);
      const int block = static_cast<int>(std::lround(number_at(s, run, "/lab/block_diameter_mm")));
      std::vector<std::pair<int, double>> by_depth;
      for (int depth : {5, 10, 20, 30, 50}) {
        const std::string key = fmt::format(
            "/lab/{}/{}", cone_base ? "firmness_kPa_at_cone_base_depth_mm" : "firmness_kPa_at_depth_mm",
            depth);
        if (s.contains(json::json_pointer(key)) && s.at(json::json_pointer(key)).is_number())
          by_depth.emplace_back(depth, s.at(json::json_pointer(key)).get<double>());
      }
      v.firmness_kPa.emplace_back(block, by_depth);
    }
    for (const std::string& run : o->seedbed) {
      const json s = read_summary(run);
      const json::json_pointer profiles("/machine/profiles");
      if (!s.contains(profiles) || s.at(profiles).empty())
        throw rollsim::app::CommandFailure{fmt::format("{}/summary.json: no machine.profiles (a run with a machine "
                                                       "section and pin-board lines?)", run)};
      std::vector<std::string> lines = o->profile;
      if (lines.empty())
        for (auto it = s.at(profiles).begin(); it != s.at(profiles).end(); ++it) lines.push_back(it.key());
      double before = 0.0, after = 0.0;
      for (const std::string& line : lines) {
        before += 1e3 * number_at(s, run, "/machine/profiles/" + line + "/flatness_before_m");
        after += 1e3 * number_at(s, run, "/machine/profiles/" + line + "/flatness_after_m");
      }
      v.flatness_before_mm.push_back(before / static_cast<double>(lines.size()));
      v.flatness_after_mm.push_back(after / static_cast<double>(lines.size()));
      const std::string firmness_key =
          cone_base ? "/lab/firmness_kPa_at_cone_base_depth_mm/50" : "/lab/firmness_50mm_kPa";
      if (s.contains(json::json_pointer(firmness_key)))
        v.firmness_50mm_kPa.push_back(number_at(s, run, firmness_key));
    }
    rollsim::lab::fill_simulated(rows, v);
    std::cout << rollsim::lab::comparison_table(rows);
    std::cout << rollsim::lab::firmness_curve_checks_text(rollsim::lab::firmness_curve_checks(rows));
    if (!o->seedbed.empty())
      std::cout << "Table 13's unlevelled flatness (270.7 mm measured, 300.5 the paper's simulation) cannot be an S_d of "
                   "the paper's pin board of 350 mm pins (at most about 176 mm; docs/lab.md): rollsim's row is the S_d of "
                   "the bed before the pass, the same measure as after it, not the same quantity as the paper's\n";
    if (!o->csv.empty()) {
      namespace support = rollsim::support;
      auto cell = [](const std::optional<double>& x) { return x ? support::format_number(*x) : std::string(); };
      std::vector<std::vector<std::string>> out;
      for (const auto& r : rows)
        out.push_back({r.table, r.quantity, r.condition, support::format_number(r.measured), cell(r.paper_simulated),
                       cell(r.paper_error_pct), cell(r.simulated), cell(r.error_pct()), cell(r.simulated_sd),
                       std::to_string(r.simulated_runs)});
      support::write_file_atomically(o->csv, support::csv_text({"table", "quantity", "condition", "measured", "paper_simulated",
                                                         "paper_error_pct", "simulated", "error_pct", "simulated_sd",
                                                         "simulated_runs"},
                                                        out));
    }
  });
}

const rollsim::app::CommandRegistration registration{"compare", &add_compare_command};

}  // namespace
