// The scene keys of clods, bonds, soil beds and state files (docs/scene-format.md): `rollsim run` refuses each
// bad value before it writes anything. Each case runs the real executable on the tiny bed scene with one line
// (or the size table) changed and asserts a non-zero exit, a message naming the file, the line and the key, and
// no output folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/app/refused_scene.h"
#include "tests/app/rollsim_cli.h"
#include "tests/app/tiny_bed_scene.h"
#include "tests/support/scratch_dir.h"

namespace rollsim::test {
namespace {

class BedSceneErrors : public ::testing::Test {
 protected:
  BedSceneErrors() { write_text(dir_ / "sizes.csv", tiny_bed_size_table()); }

  // Runs the scene with `replaced` lines; expects the refusal at `line` of scene.yaml naming `key` and saying
  // `reason`.
  void expect_refused(const std::map<int, std::string>& replaced, int line, const std::string& key,
                      const std::string& reason) {
    expect_scene_refused(dir_.path(), tiny_bed_scene(replaced), line, key, reason);
  }

  ScratchDir dir_;
};

TEST_F(BedSceneErrors, TheTinyBedSceneItselfRunsAndWritesItsState) {
  // The cases below fail because of their one change, not because the scene was broken to start with.
  write_text(dir_ / "scene.yaml", tiny_bed_scene());
  const CliResult r = run_rollsim({"run", "scene.yaml", "-o", "out"}, dir_.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / "bed.h5"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out" / "bed.h5.partial"));
  const auto summary = nlohmann::json::parse(read_text(dir_ / "out" / "summary.json"));
  EXPECT_EQ(summary["files"]["state"], "bed.h5");
}

TEST_F(BedSceneErrors, FilesRelativeToResolvesTheSceneFilesInAnotherFolder) {
  // the discrepancy loop's extended model lives in its output folder and names the original's files
  std::filesystem::create_directories(dir_ / "elsewhere");
  write_text(dir_ / "elsewhere" / "scene.yaml", "files_relative_to: ..\n" + tiny_bed_scene());
  const CliResult r = run_rollsim({"run", "elsewhere/scene.yaml", "-o", "out"}, dir_.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / "bed.h5"));
  write_text(dir_ / "elsewhere" / "plain.yaml", tiny_bed_scene());  // without it the table is looked for beside the scene
  const CliResult refused = run_rollsim({"run", "elsewhere/plain.yaml", "-o", "out2"}, dir_.path());
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.output.find("file not found: 'sizes.csv'"), std::string::npos) << refused.output;
}

// --- bonds ---

TEST_F(BedSceneErrors, MisspeltBondKeySuggestsTheKnownOne) {
  expect_refused({{18, "      normal_stifness_N_m3: 2.1e6"}}, 18, "interactions[0].bond.normal_stifness_N_m3",
                 "unknown key; did you mean 'normal_stiffness_N_m3'?");
}

TEST_F(BedSceneErrors, NegativeBondStiffness) {
  expect_refused({{19, "      shear_stiffness_N_m3: -2.2e6"}}, 19, "interactions[0].bond.shear_stiffness_N_m3",
                 "must be > 0");
}

TEST_F(BedSceneErrors, BondStrengthOfTheWrongType) {
  expect_refused({{20, "      normal_strength_Pa: strong"}}, 20, "interactions[0].bond.normal_strength_Pa",
                 "must be a number, got 'strong'");
}

TEST_F(BedSceneErrors, MissingBondRadius) {
  // reported at the bond map, where the key is missing
  expect_refused({{22, ""}}, 18, "interactions[0].bond.disc_radius_m", "required key missing");
}

TEST_F(BedSceneErrors, BondYieldWithoutItsPlasticDisplacementOrWithANegativeOne) {
  expect_refused({{22, "      disc_radius_m: 0.012\n      yield: {}"}}, 23, "interactions[0].bond.yield.break_plastic_displacement_m",
                 "required key missing");
  expect_refused({{22, "      disc_radius_m: 0.012\n      yield: {break_plastic_displacement_m: -0.001}"}}, 23,
                 "interactions[0].bond.yield.break_plastic_displacement_m", ">= 0");
}

TEST_F(BedSceneErrors, OneClodFaceWithoutOneClod) {
  expect_refused({{39, "      templates_per_class: 1\n      one_clod_face: flattest"}}, 40,
                 "particles[0].soil_bed.one_clod_face", "only with one_clod: true");
}

TEST_F(BedSceneErrors, BondWithoutTheBondPart) {
  expect_refused({{6, "  bond: none"}, {7, ""}}, 17, "interactions[0].bond",
                 "has no effect without contact_law.bond 'parallel_bond'");
}

TEST_F(BedSceneErrors, ContactRadiusFactorOutOfRange) {
  expect_refused({{7, "  bond_contact_radius_factor: 0.5"}}, 7, "contact_law.bond_contact_radius_factor",
                 "must be in [1, 2], got 0.5");
}

TEST_F(BedSceneErrors, UnknownBondPart) {
  expect_refused({{6, "  bond: glue"}}, 6, "contact_law.bond", "got 'glue'");
}

TEST_F(BedSceneErrors, BondedClodsWithoutBondValues) {
  expect_refused({{17, ""}, {18, ""}, {19, ""}, {20, ""}, {21, ""}, {22, ""}}, 32, "particles[0].soil_bed.clod_kind",
                 "bonded clods of 'soil' need a 'bond' in the [soil, soil] interaction");
}

// --- the soil bed and its clods ---

TEST_F(BedSceneErrors, MisspeltSoilBedKeySuggestsTheKnownOne) {
  expect_refused({{39, "      templates_per_clas: 1"}}, 39, "particles[0].soil_bed.templates_per_clas",
                 "unknown key; did you mean 'templates_per_class'?");
}

TEST_F(BedSceneErrors, TemplatesPerClassOfTheWrongType) {
  expect_refused({{39, "      templates_per_class: two"}}, 39, "particles[0].soil_bed.templates_per_class",
                 "must be an integer, got 'two'");
}

TEST_F(BedSceneErrors, NegativeBinDepth) {
  expect_refused({{37, "      bin_m: [0.1, 0.1, -0.04]"}}, 37, "particles[0].soil_bed.bin_m[2]", "must be > 0, got -0.04");
}

TEST_F(BedSceneErrors, UnknownClodKind) {
  expect_refused({{38, "      clod_kind: soft"}}, 38, "particles[0].soil_bed.clod_kind", "must be one of 'bonded', 'rigid', got 'soft'");
}

TEST_F(BedSceneErrors, MissingSizeTable) {
  expect_refused({{32, "      size_table: no_such_table.csv"}}, 32, "particles[0].soil_bed.size_table",
                 "file not found: 'no_such_table.csv'");
}

TEST_F(BedSceneErrors, SizeTableWithoutTheFractionColumn) {
  write_text(dir_ / "sizes.csv", "size_class_mm,count,volume_pct\nfine,100,40.0\nclod,5,60.0\n");
  expect_refused({}, 32, "particles[0].soil_bed.size_table", "no column 'volume_fraction_pct'");
}

TEST_F(BedSceneErrors, SizeTableWithAFractionThatIsNotANumber) {
  write_text(dir_ / "sizes.csv", "size_class_mm,count,volume_fraction_pct\nfine,100,40.0\nclod,5,sixty\n");
  expect_refused({}, 32, "particles[0].soil_bed.size_table", "sizes.csv:3: volume_fraction_pct must be a number >= 0");
}

TEST_F(BedSceneErrors, SizeTableFractionsNotSummingToOne) {
  write_text(dir_ / "sizes.csv", "size_class_mm,count,volume_fraction_pct\nfine,100,40.0\nclod,5,50.0\n");
  expect_refused({}, 32, "particles[0].soil_bed.size_table", "volume fractions sum to 90.00 %, not 100 %");
}

TEST_F(BedSceneErrors, TableClassWithoutAnEntryInClasses) {
  expect_refused({{35, "        - size_class: big"}}, 32, "particles[0].soil_bed.size_table",
                 "no clod diameter given for size class 'clod'");
}

TEST_F(BedSceneErrors, ClassThatIsNotInTheTable) {
  expect_refused({{36, "          clod: {shape: sphere, diameter_m: 0.03}\n        - {size_class: huge, fines: true}"}},
                 37, "particles[0].soil_bed.classes[2].size_class", "size class 'huge' is not in sizes.csv");
}

TEST_F(BedSceneErrors, ClassGivenTwice) {
  expect_refused({{35, "        - size_class: fine"}}, 35, "particles[0].soil_bed.classes[1].size_class",
                 "size class 'fine' is given twice");
}

TEST_F(BedSceneErrors, ClassBothFinesAndClod) {
  expect_refused({{34, "        - {size_class: fine, fines: true, clod: {shape: sphere, diameter_m: 0.03}}"}}, 34,
                 "particles[0].soil_bed.classes[0].fines", "not both 'clod' and 'fines'");
}

TEST_F(BedSceneErrors, MissingClodMesh) {
  expect_refused({{36, "          clod: {shape: mesh, file: no_such_clod.stl}"}}, 36,
                 "particles[0].soil_bed.classes[1].clod.file", "file not found: 'no_such_clod.stl'");
}

TEST_F(BedSceneErrors, EllipsoidWithTwoDiameters) {
  expect_refused({{36, "          clod: {shape: ellipsoid, diameters_m: [0.03, 0.02]}"}}, 36,
                 "particles[0].soil_bed.classes[1].clod.diameters_m", "must be a list of 3 numbers [x, y, z], got a list of 2");
}

TEST_F(BedSceneErrors, ClodLargerThanTheBin) {
  expect_refused({{36, "          clod: {shape: sphere, diameter_m: 0.2}"}}, 36,
                 "particles[0].soil_bed.classes[1].clod.diameter_m", "smaller than the bin's length and width");
}

TEST_F(BedSceneErrors, BedAfterAnotherSource) {
  expect_refused({{30, "particles:\n  - fill: {region: {type: box, lo: [0, 0, 0.3], hi: [0.1, 0.1, 0.35]}, "
                       "sizes: [{diameter_m: 0.01}], count: 5, material: soil}"}},
                 33, "particles[1].soil_bed", "a soil_bed source must be the first particle source");
}

// --- state files ---

TEST_F(BedSceneErrors, StateFileNameWithAFolder) {
  expect_refused({{42, "  state_file: ../bed.h5"}}, 42, "output.state_file", "must be a file name ending in .h5");
}

TEST_F(BedSceneErrors, MissingBedFile) {
  expect_refused({{31, "  - state_file: {file: no_such_bed.h5, material: soil}"},
                  {32, ""}, {33, ""}, {34, ""}, {35, ""}, {36, ""}, {37, ""}, {38, ""}, {39, ""}, {40, ""}},
                 31, "particles[0].state_file.file", "file not found: 'no_such_bed.h5'");
}

TEST_F(BedSceneErrors, BedFileThatIsNotAStateFile) {
  write_text(dir_ / "not_a_bed.h5", "not an HDF5 file\n");
  expect_refused({{31, "  - state_file: {file: not_a_bed.h5, material: soil}"},
                  {32, ""}, {33, ""}, {34, ""}, {35, ""}, {36, ""}, {37, ""}, {38, ""}, {39, ""}, {40, ""}},
                 31, "particles[0].state_file.file", "not_a_bed.h5: cannot open as HDF5");
}

TEST_F(BedSceneErrors, BondedBedInASceneWithoutBonds) {
  write_text(dir_ / "bed.yaml", tiny_bed_scene());
  const CliResult bed = run_rollsim({"run", "bed.yaml", "-o", "bed_out"}, dir_.path());
  ASSERT_EQ(bed.exit_code, 0) << bed.output;
  // the same bin with the bed file, but neither the bond part nor bond values: the clods would fall apart
  std::map<int, std::string> replaced{{6, ""}, {7, ""}, {31, "  - state_file: {file: bed_out/bed.h5, material: soil}"}};
  for (int line : {17, 18, 19, 20, 21, 22, 32, 33, 34, 35, 36, 37, 38, 39, 40}) replaced[line] = "";
  expect_refused(replaced, 23, "particles[0].state_file.file", "bonds: the scene needs contact_law.bond 'parallel_bond'");
}

}  // namespace
}  // namespace rollsim::test
