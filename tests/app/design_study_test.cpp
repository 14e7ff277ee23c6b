// The design-study path of scenes/studies/ end to end, through the real executable at reduced scale:
// `rollsim doe` writes a 3 x 3 full factorial over the pressure roller's radius and the ballast, `rollsim
// sweep` runs the reduced seedbed-finishing scene once per row (the same bed for every row: a constant seed
// column), collecting sinkage, draft, drive power and flatness into one table, and `rollsim fit` draws the
// response surfaces. The table says what Bekker's scaling says in direction: more ballast sinks deeper.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/reduced_seedbed_scene.h"
#include "tests/app/rollsim_cli.h"
#include "tests/support/scratch_dir.h"

namespace rollsim::test {
namespace {

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::size_t column(const std::string& name) const {
    for (std::size_t c = 0; c < columns.size(); ++c)
      if (columns[c] == name) return c;
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

Table read_csv(const std::filesystem::path& file) {
  Table t;
  std::ifstream in(file);
  auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    return cells;
  };
  std::string line;
  if (std::getline(in, line)) t.columns = split(line);
  while (std::getline(in, line))
    if (!line.empty()) t.rows.push_back(split(line));
  return t;
}

TEST(DesignStudy, RadiusByBallastGridGivesOneTableAndResponseSurfaces) {
  ScratchDir dir;
  write_text(dir / "study.yaml", reduced_seedbed_scene());
  CliResult r = run_rollsim({"doe", "full-factorial", "--levels", "3", "--factor", "pressure_roller_radius_m=0.05:0.08",
                             "--factor", "ballast_kg=0:6", "-o", "design.csv"},
                            dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // one bed for every row: a seed column the sweep passes as the scene's seed
  Table design = read_csv(dir / "design.csv");
  ASSERT_EQ(design.rows.size(), 9u);
  {
    std::ofstream out(dir / "design_seeded.csv");
    for (std::size_t c = 0; c < design.columns.size(); ++c) out << design.columns[c] << ',';
    out << "seed\n";
    for (const auto& row : design.rows) {
      for (const auto& cell : row) out << cell << ',';
      out << "7\n";
    }
  }
  r = run_rollsim({"sweep", "study.yaml", "--design", "design_seeded.csv", "--map",
                   "pressure_roller_radius_m=machine.set.rollers/1/shape/radius_m", "--map",
                   "ballast_kg=machine.set.frame/ballast/mass_kg", "--set", "time.duration_s=0.2", "--set",
                   "machine.duration_s=0.15", "--set", "machine.steady_from_s=0.08", "--response",
                   "machine.bodies.pressure_roller.mean_sinkage_m=sinkage_m", "--response",
                   "machine.bodies.pressure_roller.mean_draft_N=draft_N", "--response",
                   "machine.bodies.pressure_roller.mean_drive_power_W=drive_power_W", "--response",
                   "machine.profiles.centre_line.flatness_after_m=flatness_m", "--jobs", "2", "-o", "study"},
                  dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Table t = read_csv(dir / "study" / "results.csv");
  ASSERT_EQ(t.rows.size(), 9u);
  const std::size_t radius = t.column("pressure_roller_radius_m"), ballast = t.column("ballast_kg"),
                    sinkage = t.column("sinkage_m"), power = t.column("drive_power_W");
  // mean sinkage per level of each factor (each a mean over the other factor's three levels)
  std::map<double, double> by_radius, by_ballast;
  for (const auto& row : t.rows) {
    const double z = std::stod(row[sinkage]);
    ASSERT_TRUE(std::isfinite(z));
    EXPECT_GT(z, 0.0);
    EXPECT_GT(std::stod(row[power]), 0.0);
    by_radius[std::stod(row[radius])] += z / 3;
    by_ballast[std::stod(row[ballast])] += z / 3;
  }
  std::printf("sinkage by radius: %.4f %.4f %.4f m; by ballast: %.4f %.4f %.4f m\n", by_radius.begin()->second,
              std::next(by_radius.begin())->second, by_radius.rbegin()->second, by_ballast.begin()->second,
              std::next(by_ballast.begin())->second, by_ballast.rbegin()->second);
  EXPECT_GT(by_ballast.rbegin()->second, by_ballast.begin()->second);  // 6 kg of ballast sinks deeper than none
  // The radius is not asserted: on this machine a larger pressure roller is also heavier (steel, its mass
  // grows with r) and, placed with the lowest roller point on the surface, takes a larger share of the
  // frame from the cone, so its net effect is not Bekker's at constant load (that is tested with one
  // roller at constant load in tests/coupling/roller_on_bed_test.cpp).
  EXPECT_GT(by_ballast[3.0], by_ballast.begin()->second);
  r = run_rollsim({"fit", "study/results.csv", "--response", "sinkage_m", "--factors",
                   "pressure_roller_radius_m,ballast_kg", "--model", "quadratic", "--plots", "plots"},
                  dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::size_t svgs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "plots")) svgs += entry.path().extension() == ".svg";
  EXPECT_GE(svgs, 2u) << r.output;
}

}  // namespace
}  // namespace rollsim::test
