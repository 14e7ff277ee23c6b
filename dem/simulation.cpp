#include "dem/simulation.h"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "dem/contact/contact_forces.h"
#include "dem/integrator.h"
#include "dem/io/neighbor_list_file.h"

namespace rollsim::dem {

namespace {
double default_skin(const Particles& p) {
  double r_min = std::numeric_limits<double>::infinity();
  for (double r : p.radius) r_min = std::min(r_min, r);
  return std::isfinite(r_min) ? 0.2 * r_min : 1e-3;
}
}  // namespace

Simulation::Simulation(Model model, State state)
    : model_(std::move(model)),
      state_(std::move(state)),
      neighbors_(model_.domain_lo, model_.domain_hi,
                 model_.skin_m > 0 ? model_.skin_m : default_skin(state_.particles)),
      start_time_s_(state_.time_s),
      start_step_(state_.step) {
  if (model_.pair_constants.empty()) model_.finalize();
  neighbors_.set_contact_range_extra(contact_range_extra_m(model_, state_.particles));
  neighbors_.set_remove_outside(model_.remove_outside);
  keep_law_history_slots();
  // bounds of EDEM's rolling resistance a state brings from a run of that law mean nothing under another: the
  // clumps' kick would brake with them (the spheres' and the force loop do not read them then)
  if (!uses_rolling_bounds(model_.law)) {
    std::fill(state_.particles.rolling_bound.begin(), state_.particles.rolling_bound.end(), 0.0);
    std::fill(state_.clumps.rolling_bound.begin(), state_.clumps.rolling_bound.end(), 0.0);
  }
  if (state_.walls.size() != model_.walls.size()) {  // a fresh run (a restart brings its wall states)
    state_.walls.assign(model_.walls.size(), WallState{});
    for (size_t w = 0; w < model_.walls.size(); ++w) {
      state_.walls[w].position = model_.walls[w].position;
      state_.walls[w].orientation = model_.walls[w].orientation;
      state_.walls[w].torque_reference = model_.walls[w].torque_reference;
    }
  }
  update_walls(state_.time_s);
  if (state_.forces_from_last_step) {
    state_.forces_from_last_step = false;  // a saved state: its forces are those the run stepped with
  } else {
    refresh_forces();
  }
}

void Simulation::update_walls(double t) {
  for (size_t w = 0; w < model_.walls.size(); ++w) kinematic_pose(model_.walls[w], t, state_.walls[w]);
}

void Simulation::rebuild_if_needed(bool force, double max_displacement_m) {
  if (!force) {
    const bool needed = max_displacement_m >= 0
                            ? neighbors_.needs_rebuild(max_displacement_m, model_.walls, state_.walls)
                            : neighbors_.needs_rebuild(state_.particles, model_.walls, state_.walls);
    if (!needed) return;
  }
  const size_t count_before = state_.particles.size();
  const auto& order = neighbors_.rebuild(state_.particles, state_.pairs, state_.wall_contacts, model_.walls,
                                         state_.walls, state_.step);
  state_.bonds.remap(order, count_before);
  state_.clumps.remap(order, count_before, state_.particles);
  for (auto& cb : reorder_callbacks_) cb(order);
  const auto& outside = neighbors_.outside();
  if (!outside.empty()) {
    const size_t i = static_cast<size_t>(outside.front());
    const Vec3& x = state_.particles.position[i];
    throw SimulationError(fmt::format(
        "particle {} left the domain at t = {:.6g} s (step {}): position ({:.4g}, {:.4g}, {:.4g}) m, "
        "velocity {:.3g} m/s; {} particle(s) outside. Enlarge domain or check the time step and stiffness.",
        state_.particles.id[i], state_.time_s, state_.step, x.x(), x.y(), x.z(),
        state_.particles.velocity[i].norm(), outside.size()));
  }
}

void Simulation::refresh_forces() {
  rebuild_if_needed(state_.pairs.row_start.size() != state_.particles.size() + 1);
  compute_forces(model_, state_);
  if (!state_.clumps.empty()) gather_clump_forces(state_.clumps, state_.particles);
}

void Simulation::step() {
  const double dt = model_.time_step_s;
  // the profile's clock: read only when a profile is set (one branch per part otherwise)
  StepProfile* const prof = profile_;
  double mark = prof ? omp_get_wtime() : 0.0;
  auto lap = [&](double StepProfile::*part) {
    if (!prof) return;
    const double now = omp_get_wtime();
    prof->*part += now - mark;
    mark = now;
  };
  // bonds inside clods form once, unstressed, at the bond formation time
  if (model_.law.bond == BondPart::ParallelBond && !state_.bonds.formed &&
      state_.time_s >= model_.law.bond_formation_time_s)
    form_bonds(model_, state_.particles, state_.bonds);
  // opening half kick and drift, measuring how far particles moved since the neighbour list was built
  double max_sq = kick_drift(state_.particles, dt, neighbors_.build_positions(), state_.force_loop_blocks,
                             state_.pairs.row_start, uses_rolling_bounds(model_.law));
  lap(&StepProfile::kick_drift_s);
  // rigid clumps move their members (which the sphere kick above moved too, to be overwritten here)
  if (!state_.clumps.empty())
    max_sq = std::max(max_sq, clump_kick_drift(state_.clumps, state_.particles, dt, neighbors_.build_positions()));
  lap(&StepProfile::clump_kick_drift_s);
  ++state_.step;
  state_.time_s = start_time_s_ + static_cast<double>(state_.step - start_step_) * dt;
  update_walls(state_.time_s);
  lap(&StepProfile::walls_s);
  const std::int64_t rebuilds_before = neighbors_.stats().rebuilds;
  rebuild_if_needed(false, std::sqrt(max_sq));
  lap(&StepProfile::neighbor_s);
  // forces at the new positions, and the closing half kick in the same pass
  double bond_s = 0.0;
  compute_forces(model_, state_, dt, prof ? &bond_s : nullptr);
  if (prof) {
    lap(&StepProfile::contacts_s);
    prof->contacts_s -= bond_s;
    prof->bonds_s += bond_s;
  }
  if (!state_.clumps.empty()) {
    gather_clump_forces(state_.clumps, state_.particles);
    clump_kick(state_.clumps, state_.particles, dt);
  }
  lap(&StepProfile::clump_forces_s);
  if (prof) {
    ++prof->steps;
    prof->neighbor_rebuilds += neighbors_.stats().rebuilds - rebuilds_before;
  }
}

void Simulation::write_neighbor_lists(const std::filesystem::path& file) const {
  io::write_neighbor_lists(file, state_, neighbors_);
}

void Simulation::read_neighbor_lists(const std::filesystem::path& file) {
  io::read_neighbor_lists(file, state_, neighbors_);
  keep_law_history_slots();  // the file holds whole records
}

void Simulation::keep_law_history_slots() {
  // the pairs keep the history slots of this law's parts only: the rolling spring's torque for EPSD rolling, the
  // normal part's value for EEPA (a settled Hertz-Mindlin bed: 24 bytes a pair instead of 56)
  state_.pairs.history.keep(part_keeps_history(ContactSlot::Rolling, static_cast<int>(model_.law.rolling)),
                            part_keeps_history(ContactSlot::Normal, static_cast<int>(model_.law.normal)));
}

void Simulation::advance(std::int64_t steps) {
  for (std::int64_t s = 0; s < steps; ++s) step();
}

}  // namespace rollsim::dem
