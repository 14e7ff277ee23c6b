#pragma once
// One DEM run: a Model, its State, the neighbour search, and the step as named stages.
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <vector>

#include "dem/model.h"
#include "dem/neighbors/neighbor_search.h"
#include "dem/state.h"
#include "dem/step_profile.h"

namespace rollsim::dem {

// Thrown when the run cannot go on (particles outside the domain, non-finite state, ...).
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Simulation {
 public:
  Simulation(Model model, State state);

  // Advances one time step:
  //   bonds at their formation time -> half kick + drift (spheres, then rigid clumps) -> move walls ->
  //   neighbour list if needed -> forces (contacts, walls, bonds, gravity) + half kick (spheres, then clumps)
  void step();
  void advance(std::int64_t steps);

  const Model& model() const { return model_; }
  const State& state() const { return state_; }
  State& state() { return state_; }
  const NeighborSearch& neighbors() const { return neighbors_; }

  // Every later step adds its parts' wall-clock seconds to *profile (dem/step_profile.h); nullptr stops it.
  void set_profile(StepProfile* profile) { profile_ = profile; }

  // Called with the particle permutation (new k <- old order[k]) after every neighbour rebuild, so that
  // state kept outside the particle arrays can follow.
  void on_reorder(std::function<void(const std::vector<ParticleIndex>&)> callback) {
    reorder_callbacks_.push_back(std::move(callback));
  }

  // Forces for the current positions without advancing time (after set-up or after the caller moved
  // particles or walls by hand).
  void refresh_forces();

  // A checkpoint's neighbour lists (dem/io/neighbor_list_file.h): saved with the state file, put back into a
  // Simulation made from that state, so that it rebuilds its lists when the saved run would have, in the
  // same order: the resumed run is then bit for bit the uninterrupted one.
  void write_neighbor_lists(const std::filesystem::path& file) const;
  void read_neighbor_lists(const std::filesystem::path& file);

  // Time is time_origin_s + (step - time_origin_step) * dt. A run resumed from a checkpoint takes the origin
  // of the run it continues, so that its times are the same doubles.
  double time_origin_s() const { return start_time_s_; }
  std::int64_t time_origin_step() const { return start_step_; }
  void set_time_origin(double time_s, std::int64_t step) {
    start_time_s_ = time_s;
    start_step_ = step;
  }

 private:
  // The pair list stores the history slots the law's parts keep (dem/neighbors/pair_histories.h).
  void keep_law_history_slots();
  void update_walls(double t);
  // max_displacement_m < 0: measure it here.
  void rebuild_if_needed(bool force, double max_displacement_m = -1.0);

  Model model_;
  State state_;
  NeighborSearch neighbors_;
  // time is start + (step - start_step) * dt, not a running sum, so long runs do not drift
  double start_time_s_;
  std::int64_t start_step_;
  std::vector<std::function<void(const std::vector<ParticleIndex>&)>> reorder_callbacks_;
  StepProfile* profile_ = nullptr;
};

}  // namespace rollsim::dem
