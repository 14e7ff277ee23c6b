// Hostile scene files (tests/hostile/scenes/, also the fuzzer's seed corpus, tools/fuzz.sh) through the real
// executable: malformed YAML, empty files, garbage bytes, nesting and alias bombs, huge, infinite and NaN
// values. Each must end within seconds with exit status 1 and a message that names the file (and, where
// there is one, the line and key) and the problem, never a crash, a hang or an output folder; the one valid
// scene among them (a domain 10^300 m wide) must run.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <map>
#include <string>

#include "tests/app/rollsim_cli.h"
#include "tests/app/rollsim_process.h"
#include "tests/support/scratch_dir.h"

namespace rollsim::test {
namespace {

namespace fs = std::filesystem;

const fs::path kScenes = fs::path(ROLLSIM_SOURCE_DIR) / "tests" / "hostile" / "scenes";

// What each message must say beyond the file's name: the class of the problem, in the user's words.
const std::map<std::string, std::string> kExpected = {
    {"empty.yaml", "empty"},
    {"whitespace_only.yaml", "empty"},
    {"not_a_map.yaml", "must be a map"},
    {"unclosed_bracket.yaml", "YAML syntax error"},
    {"tab_indentation.yaml", "YAML syntax error"},
    {"duplicate_key.yaml", "duplicate key"},
    {"binary_garbage.yaml", "must be a map"},
    {"deep_nesting.yaml", "YAML syntax error"},
    {"deep_map_nesting.yaml", "YAML syntax error"},
    {"alias_bomb.yaml", "unknown key"},
    {"huge_count.yaml", "count"},
    {"huge_count_fits_int.yaml", "more than the region"},
    {"huge_radius.yaml", "more than the region"},
    {"nan_value.yaml", "must be a number, got '.nan'"},
    {"infinite_domain.yaml", "must be a number, got '.inf'"},
    {"huge_domain.yaml", "ok"},  // a valid scene: 10^300 m wide, a sparse grid; it runs
    {"too_many_steps.yaml", "steps, more than 10^12"},
    {"tiny_density.yaml", "above the stable bound"},
};

TEST(HostileInput, EveryHostileSceneEndsWithAClearErrorAndWritesNothing) {
  ScratchDir dir;
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(kScenes)) {
    const std::string name = entry.path().filename().string();
    ++files;
    const fs::path log = dir / (name + ".log");
    RollsimProcess run({"run", entry.path().string(), "-o", "out_" + name}, dir.path(), log);
    const bool ended = run.wait_for([] { return false; }, 30.0) || run.exited();
    if (!ended) {
      run.signal(SIGKILL);
      run.wait();
      ADD_FAILURE() << name << ": still running after 30 s (a hang)";
      continue;
    }
    const int code = run.wait();
    const std::string output = read_text(log);
    const auto it = kExpected.find(name);
    ASSERT_NE(it, kExpected.end()) << name << ": a corpus file without an expected message";
    if (it->second == "ok") {  // hostile but valid: it must run to its end
      EXPECT_EQ(code, 0) << name << ":\n" << output;
      continue;
    }
    EXPECT_EQ(code, 1) << name << ":\n" << output;
    EXPECT_NE(output.find("rollsim: error: "), std::string::npos) << name << ":\n" << output;
    EXPECT_NE(output.find(name), std::string::npos) << name << ": the message does not name the file:\n" << output;
    EXPECT_NE(output.find(it->second), std::string::npos) << name << ": expected '" << it->second << "' in:\n" << output;
    EXPECT_FALSE(fs::exists(dir / ("out_" + name))) << name << ": an output folder was created";
  }
  EXPECT_EQ(files, kExpected.size());
}

}  // namespace
}  // namespace rollsim::test
