#pragma once
// The check every scene-error test makes: `rollsim run scene.yaml` in a folder refuses the scene with a
// non-zero exit, a message naming the file, the line and the key and saying why, and creates no output folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/rollsim_cli.h"

namespace rollsim::test {

// `lines` with some (1-based) replaced; a replacement may hold several lines, or none ("").
inline std::string with_lines_replaced(const std::vector<std::string>& lines, const std::map<int, std::string>& replaced) {
  std::ostringstream out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto it = replaced.find(static_cast<int>(i) + 1);
    if (it == replaced.end())
      out << lines[i] << "\n";
    else if (!it->second.empty())
      out << it->second << "\n";
  }
  return out.str();
}

// Writes `scene` to dir/scene.yaml, runs it into dir/out and expects the refusal at `line` naming `key` and
// saying `reason`.
inline void expect_scene_refused(const std::filesystem::path& dir, const std::string& scene, int line,
                                 const std::string& key, const std::string& reason,
                                 const std::vector<std::string>& extra_args = {}) {
  write_text(dir / "scene.yaml", scene);
  std::vector<std::string> args{"run", "scene.yaml", "-o", "out"};
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  const CliResult r = run_rollsim(args, dir);
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("scene.yaml:" + std::to_string(line) + ":"), std::string::npos)
      << "expected line " << line << " in:\n" << r.output;
  EXPECT_NE(r.output.find("key '" + key + "'"), std::string::npos) << "expected key " << key << " in:\n" << r.output;
  EXPECT_NE(r.output.find(reason), std::string::npos) << "expected '" << reason << "' in:\n" << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out")) << "the output folder was created for a refused scene";
}

}  // namespace rollsim::test
