#pragma once
// Reading a response out of a run's summary.json. Keys are dotted paths ("stacking.angle_deg" is
// summary["stacking"]["angle_deg"]; an array element is a number: "flanks.0"), a literal top-level key
// containing dots is matched first, and a key starting with '/' is a JSON pointer.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace rollsim::calibration {

struct ResponseColumn {
  std::string key;     // where in summary.json
  std::string column;  // column name in the results CSV
};

// "KEY" (column named after the key) or "KEY=COLUMN".
ResponseColumn parse_response_column(std::string_view spec);

// The number at key; throws InputError naming the file and what it has instead.
double lookup_response(const nlohmann::json& summary, const std::string& key, const std::string& where);

nlohmann::json read_summary(const std::filesystem::path& path);

}  // namespace rollsim::calibration
