// `rollsim bench scene` through the real executable: the tiny scene's 40 spheres (and the tiny bed's bonded clods)
// stepped and timed part by part; the figures a benchmark must print are there, the parts add up to the timed
// steps' time, and a scene with bonds spends time in them while one without spends none.
#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <string>

#include "tests/app/rollsim_cli.h"
#include "tests/app/tiny_bed_scene.h"
#include "tests/app/tiny_scene.h"
#include "tests/support/scratch_dir.h"

namespace rollsim::test {
namespace {

// "key: value" lines of the output; a time line's share in percent is its own entry, key + "_pct"
std::map<std::string, double> figures(const std::string& output) {
  std::map<std::string, double> out;
  const std::regex line(R"(^(\w+): ([-+0-9.eE]+)(?: \(([0-9.]+) %\))?$)");
  std::size_t start = 0;
  while (start < output.size()) {
    const std::size_t end = output.find('\n', start);
    const std::string text = output.substr(start, end == std::string::npos ? std::string::npos : end - start);
    std::smatch m;
    if (std::regex_match(text, m, line)) {
      out[m[1]] = std::stod(m[2]);
      if (m[3].matched) out[std::string(m[1]) + "_pct"] = std::stod(m[3]);
    }
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

// `rollsim bench scene scene.yaml` in dir on one thread; its figures
std::map<std::string, double> bench(const ScratchDir& dir, const std::string& steps, const std::string& warmup) {
  const CliResult r = run_rollsim(
      {"bench", "scene", "scene.yaml", "--steps", steps, "--warmup-steps", warmup, "--threads", "1"}, dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return figures(r.output);
}

TEST(BenchScene, PrintsTheFiguresAndTheStepsParts) {
  ScratchDir dir;
  write_lid_stl(dir / "lid.stl");
  write_text(dir / "scene.yaml", tiny_scene());
  const auto f = bench(dir, "30", "5");
  ASSERT_TRUE(f.count("particle_steps_per_s"));
  EXPECT_GT(f.at("particle_steps_per_s"), 0.0);
  EXPECT_EQ(f.at("threads"), 1.0);
  EXPECT_EQ(f.at("particles"), 40.0);
  EXPECT_EQ(f.at("timed_steps"), 30.0);
  EXPECT_GT(f.at("peak_memory_bytes_per_particle"), 0.0);
  // the state's arrays, which grow with the bed: within the process's peak, and the pairs and particles hold some
  EXPECT_GT(f.at("memory_bytes_per_particle"), 0.0);
  EXPECT_LT(f.at("memory_bytes_per_particle"), f.at("peak_memory_bytes_per_particle"));
  if (f.count("stepping_peak_memory_MB")) EXPECT_GT(f.at("stepping_peak_memory_MB"), 0.0);
  // the parts lie within the timed steps, each counted once: their seconds add up to no more than the timed wall
  // time (each printed to 4 significant digits), and the contacts take some
  double parts_s = 0.0;
  for (const char* part : {"kick_drift", "clump_kick_drift", "walls", "neighbor", "contacts", "bonds", "clump_forces"})
    parts_s += f.at(std::string("time_") + part + "_s");
  EXPECT_LE(parts_s, f.at("timed_wall_s") * (1 + 2e-3));
  EXPECT_GT(f.at("time_contacts_s"), 0.0);
  EXPECT_EQ(f.at("time_bonds_s"), 0.0);
  // both printed to 4 and 6 significant digits
  EXPECT_NEAR(f.at("particle_steps_per_s"), 40.0 * 30.0 / f.at("timed_wall_s"), 1e-3 * f.at("particle_steps_per_s"));
}

TEST(BenchScene, ABondedBedSpendsTimeInItsBonds) {
  ScratchDir dir;
  write_text(dir / "sizes.csv", tiny_bed_size_table());
  write_text(dir / "scene.yaml", tiny_bed_scene());
  const auto f = bench(dir, "20", "2");
  ASSERT_TRUE(f.count("bonds"));
  EXPECT_GT(f.at("bonds"), 0.0);
  EXPECT_GT(f.at("time_bonds_s"), 0.0);
}

}  // namespace
}  // namespace rollsim::test
