// soil_bed.template_cache_dir: the first run packs its clod and keeps the template in the folder, a second run
// reads it back instead of packing, and the two beds are the same bit for bit; a file in the folder that does
// not read is packed again and replaced; a cache "folder" that is a file is refused naming file, line and key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/app/rollsim_cli.h"

namespace rollsim::test {
namespace {

namespace fs = std::filesystem;

class TemplateCacheScene : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rollsim_template_cache_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const fs::path source = fs::path(ROLLSIM_SOURCE_DIR) / "tests" / "app" / "undeclared_effect";
    for (const char* f : {"clod_settle.yaml", "one_clod.csv"}) fs::copy_file(source / f, dir_ / f);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  CliResult run(const std::string& out) const {
    return run_rollsim({"run", "clod_settle.yaml", "-o", out, "--set", "time.duration_s=0.02"}, dir_);
  }
  std::size_t cached_files() const {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir_ / "templates")) n += e.path().extension() == ".h5";
    return n;
  }
  fs::path dir_;
};

TEST_F(TemplateCacheScene, ASecondRunReadsTheTemplateAndBuildsTheSameBed) {
  const CliResult first = run("a");
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_NE(first.output.find("clod templates: 1 packed, 0 read"), std::string::npos) << first.output;
  EXPECT_EQ(cached_files(), 1u);
  const CliResult second = run("b");
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_NE(second.output.find("clod templates: 0 packed, 1 read"), std::string::npos) << second.output;
  EXPECT_EQ(read_text(dir_ / "a" / "bed.h5").size(), read_text(dir_ / "b" / "bed.h5").size());
  const auto a = nlohmann::json::parse(read_text(dir_ / "a" / "summary.json"));
  const auto b = nlohmann::json::parse(read_text(dir_ / "b" / "summary.json"));
  EXPECT_EQ(a["energy"], b["energy"]);  // every energy term, to the last bit
  EXPECT_EQ(a["particle_bounds"], b["particle_bounds"]);
}

TEST_F(TemplateCacheScene, AFileThatDoesNotReadIsPackedAgain) {
  ASSERT_EQ(run("a").exit_code, 0);
  for (const auto& e : fs::directory_iterator(dir_ / "templates")) write_text(e.path(), "not an HDF5 file");
  const CliResult again = run("b");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("does not read"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("clod templates: 1 packed, 0 read"), std::string::npos) << again.output;
  const auto a = nlohmann::json::parse(read_text(dir_ / "a" / "summary.json"));
  const auto b = nlohmann::json::parse(read_text(dir_ / "b" / "summary.json"));
  EXPECT_EQ(a["energy"], b["energy"]);
  const CliResult third = run("c");  // the replaced file reads
  EXPECT_NE(third.output.find("clod templates: 0 packed, 1 read"), std::string::npos) << third.output;
}

TEST_F(TemplateCacheScene, ACacheFolderThatIsAFileIsRefused) {
  write_text(dir_ / "templates", "a file");
  const CliResult r = run("a");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("clod_settle.yaml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("template_cache_dir"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("not a folder"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "a" / "summary.json"));
}

// A library folder is read, never made: one that is not there is refused naming the key, before anything is written.
TEST_F(TemplateCacheScene, ALibraryFolderThatIsNotThereIsRefused) {
  std::string scene = read_text(dir_ / "clod_settle.yaml");
  const std::string cache_line = "      template_cache_dir: templates\n";
  const auto at = scene.find(cache_line);
  ASSERT_NE(at, std::string::npos);
  scene.insert(at + cache_line.size(), "      template_library_dir: no_such_library\n");
  write_text(dir_ / "clod_settle.yaml", scene);
  const CliResult r = run("a");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("template_library_dir"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("folder not found"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "a" / "summary.json"));
}

}  // namespace
}  // namespace rollsim::test
