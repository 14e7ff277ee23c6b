#include "app/checkpoint.h"

#include <fstream>
#include <sstream>

#include "app/synced_file.h"
#include "dem/io/io_error.h"
#include "dem/io/state_file.h"
#include "support/atomic_file.h"

namespace rollsim::app {

namespace fs = std::filesystem;

namespace {

// H5Fclose does not sync: the state file is synced here before its directory is renamed into place.
void sync_file(const fs::path& file) {
  if (const std::string why = support::try_sync_file(file); !why.empty()) throw dem::io::OutputError(file, why);
}

// A checkpoint is a directory of three files swapped in whole (checkpoint.new -> checkpoint, the previous one kept
// as checkpoint.old until then): a directory rename, which the whole-file writes of support/ do not cover.
void rename_or_throw(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::rename(from, to, ec);
  if (ec) throw dem::io::OutputError(from, "cannot rename it to " + to.filename().string() + ": " + ec.message());
}

bool whole(const fs::path& dir) {
  return fs::exists(dir / "state.h5") && fs::exists(dir / "neighbor_lists.bin") && fs::exists(dir / "run_loop.json");
}

void write_simulation(const fs::path& dir, const std::string& prefix, const dem::Simulation& sim) {
  dem::io::write_state_file(dir / (prefix + "state.h5"), sim.state());
  sync_file(dir / (prefix + "state.h5"));
  sim.write_neighbor_lists(dir / (prefix + "neighbor_lists.bin"));
}

// The bed's files into a checkpoint of the pass: links to the current checkpoint's when it is whole and has
// them (the same bed: a run's checkpoints are its own), else written.
void write_bed(const fs::path& fresh, const fs::path& current, const dem::Simulation& bed) {
  const char* names[] = {"bed_state.h5", "bed_neighbor_lists.bin"};
  if (whole(current) && fs::exists(current / names[0]) && fs::exists(current / names[1])) {
    std::error_code ec;
    for (const char* name : names) {
      fs::create_hard_link(current / name, fresh / name, ec);
      if (ec) break;
    }
    if (!ec) return;
    for (const char* name : names) fs::remove(fresh / name, ec);
  }
  write_simulation(fresh, "bed_", bed);
}

}  // namespace

void write_checkpoint(const fs::path& run_dir, const dem::Simulation& sim, const nlohmann::json& run_loop,
                      const dem::Simulation* bed) {
  const fs::path fresh = run_dir / "checkpoint.new", current = run_dir / "checkpoint", old = run_dir / "checkpoint.old";
  std::error_code ec;
  fs::remove_all(fresh, ec);
  fs::create_directories(fresh, ec);
  if (ec) throw dem::io::OutputError(fresh, "cannot create it: " + ec.message());
  write_simulation(fresh, "", sim);
  if (bed) write_bed(fresh, current, *bed);
  write_file_synced(fresh / "run_loop.json", run_loop.dump() + "\n");
  fs::remove_all(old, ec);
  if (fs::exists(current)) rename_or_throw(current, old);
  rename_or_throw(fresh, current);
  fs::remove_all(old, ec);
}

fs::path find_checkpoint(const fs::path& run_dir) {
  for (const char* name : {"checkpoint", "checkpoint.old"})
    if (whole(run_dir / name)) return run_dir / name;
  throw dem::io::InputError(run_dir, 0,
                            "no checkpoint to resume from (checkpoint/ with state.h5, neighbor_lists.bin and "
                            "run_loop.json): was the run started with output.checkpoint_interval_s or "
                            "output.checkpoint_wall_minutes, and did it reach its first checkpoint?");
}

nlohmann::json read_checkpoint_run_loop(const fs::path& checkpoint_dir) {
  const fs::path file = checkpoint_dir / "run_loop.json";
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  try {
    nlohmann::json j = nlohmann::json::parse(text.str());
    if (j.value("format", "") != "rollsim-checkpoint 1")
      throw dem::io::InputError(file, 0, "not a rollsim checkpoint (format is not 'rollsim-checkpoint 1')");
    return j;
  } catch (const nlohmann::json::exception& e) {
    throw dem::io::InputError(file, 0, std::string("damaged checkpoint: ") + e.what());
  }
}

dem::State read_checkpoint_state(const fs::path& checkpoint_dir) {
  return dem::io::read_state_file(checkpoint_dir / "state.h5");
}

dem::State read_checkpoint_bed_state(const fs::path& checkpoint_dir) {
  return dem::io::read_state_file(checkpoint_dir / "bed_state.h5");
}

}  // namespace rollsim::app
