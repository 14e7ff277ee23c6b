#include "coupling/machine_pass.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem/energy.h"
#include "dem/simulation.h"
#include "dem/state_subset.h"
#include "support/csv_table.h"

namespace rollsim::coupling {

namespace {

// The line under a roller along its axis at t = 0 (world), from its mesh.
ProfileLine footprint(const BuiltMachine& built, std::size_t r) {
  const mbd::Pose& pose = built.spec.rollers[r].shape_pose;
  double y_lo = INFINITY, y_hi = -INFINITY, x = 0.0;
  const auto& vertices = built.rollers[r].mesh.vertices();
  for (const auto& v : vertices) {
    const Vec3 w = pose.apply(v);
    y_lo = std::min(y_lo, w.y());
    y_hi = std::max(y_hi, w.y());
    x += w.x();
  }
  x /= static_cast<double>(vertices.size());
  return {built.spec.rollers[r].body.name, Vec3(x, y_lo, 0), Vec3(x, y_hi, 0)};
}

// How far a roller must rise so that no sphere under it reaches within clearance of its surface: over the spheres
// whose centre lies under the roller, the sphere's top plus clearance minus the roller surface's lowest point above
// that centre (where a vertical line through it first meets the closed mesh from below), m; 0 or more.
double lift_to_clear(const BodyGeometry& g, const mbd::Pose& pose, const dem::Particles& p, double clearance) {
  std::vector<Vec3> w;
  w.reserve(g.mesh.vertices().size());
  Vec3 lo = Vec3::Constant(INFINITY), hi = -lo;
  for (const auto& v : g.mesh.vertices()) {
    w.push_back(pose.apply(v));
    lo = lo.cwiseMin(w.back());
    hi = hi.cwiseMax(w.back());
  }
  double lift = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& c = p.position[i];
    if (c.x() < lo.x() || c.x() > hi.x() || c.y() < lo.y() || c.y() > hi.y()) continue;
    double bottom = INFINITY;  // the lowest point of the surface above (x, y)
    for (const auto& t : g.mesh.triangles()) {
      const Vec3 &a = w[static_cast<std::size_t>(t[0])], &b = w[static_cast<std::size_t>(t[1])],
                 &d = w[static_cast<std::size_t>(t[2])];
      const double det = (b.x() - a.x()) * (d.y() - a.y()) - (d.x() - a.x()) * (b.y() - a.y());
      if (det == 0.0) continue;
      const double u = ((c.x() - a.x()) * (d.y() - a.y()) - (d.x() - a.x()) * (c.y() - a.y())) / det;
      const double v = ((b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y())) / det;
      if (u < 0.0 || v < 0.0 || u + v > 1.0) continue;
      bottom = std::min(bottom, a.z() + u * (b.z() - a.z()) + v * (d.z() - a.z()));
    }
    if (std::isfinite(bottom)) lift = std::max(lift, c.z() + p.radius[i] + clearance - bottom);
  }
  return lift;
}

double lowest_z(const BodyGeometry& g, const mbd::Pose& pose) {
  double z = INFINITY;
  for (const auto& v : g.mesh.vertices()) z = std::min(z, pose.apply(v).z());
  return z;
}

BodySummary summarize(const std::string& name, const std::vector<BodySample>& rows, double from_s) {
  BodySummary s;
  s.name = name;
  int n = 0;
  for (const auto& r : rows) {
    if (r.time_s < from_s) continue;
    ++n;
    s.mean_sinkage_m += r.sinkage_m;
    s.max_sinkage_m = std::max(s.max_sinkage_m, r.sinkage_m);
    s.mean_draft_N += r.draft_N;
    s.mean_vertical_N += r.vertical_N;
    s.mean_drive_torque_N_m += r.drive_torque_N_m;
    s.mean_drive_power_W += r.drive_power_W;
    s.mean_slip += r.slip;
    s.mean_soil_power_W += r.soil_power_W;
    s.mean_floor_load_N += r.floor_load_N;
  }
  if (n > 0) {
    const double k = 1.0 / n;
    s.mean_sinkage_m *= k, s.mean_draft_N *= k, s.mean_vertical_N *= k, s.mean_drive_torque_N_m *= k;
    s.mean_drive_power_W *= k, s.mean_slip *= k, s.mean_soil_power_W *= k, s.mean_floor_load_N *= k;
  }
  s.floor_share = s.mean_vertical_N > 0.0 ? s.mean_floor_load_N / s.mean_vertical_N : 0.0;
  return s;
}

void check_settings(const MachinePassSettings& settings) {
  if (!(settings.duration_s > 0)) throw std::invalid_argument("machine pass: duration must be > 0");
  if (!(settings.series_interval_s > 0)) throw std::invalid_argument("machine pass: series interval must be > 0");
  if (const auto& lower = settings.lower_onto_soil) {
    if (settings.prescribed_depth)
      throw std::invalid_argument("machine pass: lowered onto the soil and let float, or held at a depth: not both");
    if (!(lower->speed_m_s > 0) || !std::isfinite(lower->speed_m_s))
      throw std::invalid_argument("machine pass: the lowering speed must be > 0");
    if (!(lower->hold_s >= 0) || !std::isfinite(lower->hold_s))
      throw std::invalid_argument("machine pass: the time the soil must carry the machine before it is let go must be >= 0");
  }
}

}  // namespace

MachinePass::MachinePass(dem::Model model, dem::State settled, const MachinePassSettings& settings)
    : settings_(settings), wall0_(std::chrono::steady_clock::now()) {
  check_settings(settings_);
  // Place the machine: the bed's surface under the rollers, the lowest roller point clearance_m above it.
  const Vec3 provisional(settings_.pivot_m.x(), settings_.pivot_m.y(), 0.0);
  const BuiltMachine trial = build_machine(settings_.machine, provisional, model);
  double surface = 0.0, lowest = INFINITY;
  for (std::size_t r = 0; r < trial.rollers.size(); ++r) {
    const ProfileLine line = footprint(trial, r);
    const double h = mean_height_m(pin_profile(settled.particles, line.start_m, line.end_m, settings_.profile_pitch_m,
                                               settings_.pin_radius_m));
    if (!std::isfinite(h))
      throw std::invalid_argument(fmt::format("machine pass: no soil under roller '{}' (pins from ({:.3f}, {:.3f}) to "
                                              "({:.3f}, {:.3f}) met no particle)",
                                              line.name, line.start_m.x(), line.start_m.y(), line.end_m.x(), line.end_m.y()));
    surface += h / static_cast<double>(trial.rollers.size());
    lowest = std::min(lowest, lowest_point_z_m(trial, r));
  }
  out_.surface_z_m = surface;
  pivot_z_m_ = settings_.pivot_z_m ? *settings_.pivot_z_m : surface + settings_.clearance_m - lowest;
  if (!settings_.pivot_z_m && settings_.place_on == MachinePassSettings::PlaceOn::clear_of_soil) {
    // the machine at the mean surface, then raised by what its most deeply buried roller needs
    const BuiltMachine placed = build_machine(settings_.machine, Vec3(settings_.pivot_m.x(), settings_.pivot_m.y(), pivot_z_m_), model);
    double lift = 0.0;
    for (std::size_t r = 0; r < placed.rollers.size(); ++r)
      lift = std::max(lift, lift_to_clear(placed.rollers[r], placed.spec.rollers[r].shape_pose, settled.particles,
                                          settings_.clearance_m));
    pivot_z_m_ += lift;
    out_.placement_lift_m = lift;
    spdlog::info("machine placed clear of the soil: {:.1f} mm above the mean surface under its rollers", 1e3 * lift);
  }
  for (const auto& line : settings_.profiles) {
    out_.before.push_back(
        pin_profile(settled.particles, line.start_m, line.end_m, settings_.profile_pitch_m, settings_.pin_radius_m));
    out_.flatness_before_m.push_back(flatness_m(out_.before.back()));
  }
  floor_at_rest_ = floor_load(settled, model.walls.size());
  start(std::move(model), std::move(settled));
}

MachinePass::MachinePass(dem::Model model, dem::State pass_state, const MachinePassSettings& settings,
                         const MachinePassState& saved)
    : settings_(settings), wall0_(std::chrono::steady_clock::now()) {
  check_settings(settings_);
  if (saved.before.size() != settings_.profiles.size() || saved.flatness_before_m.size() != settings_.profiles.size())
    throw std::invalid_argument("machine pass: the saved state has another number of profile lines");
  out_.surface_z_m = saved.surface_z_m;
  pivot_z_m_ = saved.pivot_z_m;
  out_.before = saved.before;
  out_.flatness_before_m = saved.flatness_before_m;
  floor_at_rest_ = saved.floor_at_rest;
  start(std::move(model), std::move(pass_state));
  if (saved.series.size() != out_.series.size())
    throw std::invalid_argument("machine pass: the saved state has another number of coupled bodies");
  out_.series = saved.series;
  next_row_s_ = saved.next_row_s;
  out_.coupling_steps = saved.coupling_steps;
  wall_before_s_ = saved.wall_s;
  cosim_->restore_state(saved.cosim);
  carried_since_s_ = saved.carried_since_s;
  out_.released_at_s = saved.released_at_s;
  out_.travel_at_release_m = saved.travel_at_release_m;
  if (out_.released_at_s >= 0.0) cosim_->machine().release_hold();  // the hold is the spec's: let go again
}

void MachinePass::start(dem::Model model, dem::State state) {
  scene_model_ = model;
  floor_margin_m_ = 0.0;
  for (double r : state.particles.radius) floor_margin_m_ = std::max(floor_margin_m_, r);
  built_ = build_machine(settings_.machine, Vec3(settings_.pivot_m.x(), settings_.pivot_m.y(), pivot_z_m_), model);
  if (const auto& held = settings_.prescribed_depth) {
    std::size_t r = 0;
    while (r < built_.rollers.size() && built_.spec.rollers[r].body.name != held->roller) ++r;
    if (r == built_.rollers.size())
      throw std::invalid_argument("machine pass: prescribed depth of a roller the machine does not have: '" + held->roller + "'");
    // the travel that takes the roller's lowest point from where it was placed to depth_m below the surface: the true
    // surface's, its largest radius below its axis (horizontal, the frame level), not the inscribed mesh's, which
    // turns under it and reads up to the chord tolerance less (the sinkage of the series)
    mbd::HitchHold hold;
    const double lowest = built_.spec.rollers[r].shape_pose.position.z() - built_.rollers[r].max_radius_m;
    hold.target_travel_m = (out_.surface_z_m - held->depth_m) - lowest;
    hold.lowering_s = held->lowering_s;
    built_.spec.hitch.hold = hold;
    out_.hold_target_travel_m = hold.target_travel_m;
  }
  if (const auto& lower = settings_.lower_onto_soil) {
    // lowered at the speed towards the bed's bottom (the lowest sphere's underside; no lower than the linkage's
    // travel allows), to be let go on the way once the soil carries the machine
    double bottom = INFINITY, lowest = INFINITY;
    for (std::size_t i = 0; i < state.particles.size(); ++i)
      bottom = std::min(bottom, state.particles.position[i].z() - state.particles.radius[i]);
    for (std::size_t r = 0; r < built_.rollers.size(); ++r) lowest = std::min(lowest, lowest_point_z_m(built_, r));
    mbd::HitchHold hold;
    hold.target_travel_m = std::max(std::min(0.0, bottom - lowest), built_.spec.hitch.travel_min_m);
    hold.lowering_s = -hold.target_travel_m / lower->speed_m_s;
    built_.spec.hitch.hold = hold;
    out_.hold_target_travel_m = hold.target_travel_m;
  }
  out_.carried_weight_N = mbd::carried_mass_kg(built_.spec) * settings_.world.gravity_m_s2.norm();
  cosim_ = std::make_unique<CoSimulation>(std::move(model), std::move(state), built_.spec, settings_.world,
                                          built_.coupled, settings_.coupling);
  const std::size_t n = cosim_->coupled_count();
  out_.series.resize(n);
  for (std::size_t c = 0; c < n; ++c) out_.body_names.push_back(cosim_->machine().body_name(cosim_->body_of(c)));
}

bool MachinePass::done() const { return !(cosim_->time_s() < settings_.duration_s - 0.5 * cosim_->coupling_step_s()); }

void MachinePass::step() {
  cosim_->step();
  ++out_.coupling_steps;
  release_when_carried();
  if (cosim_->time_s() >= next_row_s_ - 1e-12) {
    sample();
    while (next_row_s_ <= cosim_->time_s() + 1e-12) next_row_s_ += settings_.series_interval_s;
  }
}

void MachinePass::release_when_carried() {
  if (!settings_.lower_onto_soil || out_.released_at_s >= 0.0) return;
  double carried = 0.0;  // N, upward: what the soil carries of the machine now
  for (std::size_t c = 0; c < cosim_->coupled_count(); ++c) carried += cosim_->exchange(c).force_N.z();
  const double t = cosim_->time_s();
  if (!(carried >= out_.carried_weight_N)) {
    carried_since_s_ = -1.0;
    return;
  }
  if (carried_since_s_ < 0.0) carried_since_s_ = t;
  if (t - carried_since_s_ < settings_.lower_onto_soil->hold_s - 0.5 * cosim_->coupling_step_s()) return;
  cosim_->machine().release_hold();
  out_.released_at_s = t;
  out_.travel_at_release_m = cosim_->machine().hitch_travel_m();
  spdlog::info("machine let go at {:.3f} s: the soil carries its {:.1f} N, {:.1f} mm of lowering", t,
               out_.carried_weight_N, -1e3 * out_.travel_at_release_m);
}

void MachinePass::sample() {
  const CoSimulation& cosim = *cosim_;
  const mbd::Machine& m = cosim.machine();
  const FloorLoad floor_now = floor_load(cosim.dem().state(), scene_model_.walls.size());
  for (std::size_t c = 0; c < cosim.coupled_count(); ++c) {
    const std::size_t body = cosim.body_of(c);
    const std::size_t roller = body - mbd::Machine::kFirstRoller;
    const mbd::BodyState s = m.body_state(body);
    const BodyExchange& e = cosim.exchange(c);
    BodySample row;
    row.time_s = cosim.time_s();
    row.position_m = s.pose.position;
    row.sinkage_m = out_.surface_z_m - lowest_z(built_.rollers[roller], m.shape_pose(body));
    row.draft_N = -e.force_N.x();
    row.lateral_N = e.force_N.y();
    row.vertical_N = e.force_N.z();
    row.drive_torque_N_m = m.roller_drive_torque_N_m(roller);
    row.spin_rad_s = m.roller_speed_rad_s(roller);
    row.drive_power_W = row.drive_torque_N_m * row.spin_rad_s;
    row.forward_speed_m_s = s.velocity.x();
    const double rim = s.angular_velocity.y() * built_.rollers[roller].max_radius_m, v = row.forward_speed_m_s;
    const double scale = std::max(std::abs(rim), std::abs(v));
    row.slip = scale > 1e-9 ? (rim - v) / scale : 0.0;
    row.soil_power_W = e.soil_power_W;
    const mbd::Pose pose = m.shape_pose(body);  // the body's plan: the x-y box of its surface now
    double lo_x = INFINITY, hi_x = -INFINITY, lo_y = INFINITY, hi_y = -INFINITY;
    for (const auto& vertex : built_.rollers[roller].mesh.vertices()) {
      const Vec3 w = pose.apply(vertex);
      lo_x = std::min(lo_x, w.x()), hi_x = std::max(hi_x, w.x()), lo_y = std::min(lo_y, w.y()), hi_y = std::max(hi_y, w.y());
    }
    // grown by the largest sphere's radius: a sphere the body presses on has its centre, and the point where it
    // touches the floor, within a radius of the body's surface
    const double g = floor_margin_m_;
    lo_x -= g, hi_x += g, lo_y -= g, hi_y += g;
    row.floor_load_N = floor_now.within(lo_x, hi_x, lo_y, hi_y) - floor_at_rest_.within(lo_x, hi_x, lo_y, hi_y);
    out_.series[c].push_back(row);
  }
}

double MachinePass::wall_s() const {
  return wall_before_s_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
}

MachinePassState MachinePass::save_state() const {
  MachinePassState s;
  s.surface_z_m = out_.surface_z_m;
  s.pivot_z_m = pivot_z_m_;
  s.before = out_.before;
  s.flatness_before_m = out_.flatness_before_m;
  s.series = out_.series;
  s.floor_at_rest = floor_at_rest_;
  s.next_row_s = next_row_s_;
  s.coupling_steps = out_.coupling_steps;
  s.carried_since_s = carried_since_s_;
  s.released_at_s = out_.released_at_s;
  s.travel_at_release_m = out_.travel_at_release_m;
  s.wall_s = wall_s();
  s.cosim = cosim_->save_state();
  return s;
}

MachinePassResult MachinePass::finish() {
  MachinePassResult out = std::move(out_);
  out_ = {};
  const CoSimulation& cosim = *cosim_;
  out.simulated_s = cosim.time_s();
  out.final_bed = cosim.dem().state();
  dem::keep_first_walls(out.final_bed, scene_model_.walls.size());
  if (settings_.settle_after_s > 0.0) {
    const auto steps = static_cast<std::int64_t>(std::ceil(settings_.settle_after_s / scene_model_.time_step_s));
    spdlog::info("the bed left by the pass steps on without the machine for {} s ({} steps)", settings_.settle_after_s,
                 steps);
    dem::Simulation rest(scene_model_, std::move(out.final_bed));
    rest.advance(steps);
    out.final_bed = rest.state();
    out.settled_after_pass_s = static_cast<double>(steps) * scene_model_.time_step_s;
    out.kinetic_energy_after_settling_J = dem::kinetic_energy(out.final_bed);
  }
  for (const auto& line : settings_.profiles) {
    out.after.push_back(pin_profile(out.final_bed.particles, line.start_m, line.end_m, settings_.profile_pitch_m,
                                    settings_.pin_radius_m));
    out.flatness_after_m.push_back(flatness_m(out.after.back()));
  }
  for (std::size_t c = 0; c < out.series.size(); ++c) {
    BodySummary s = summarize(out.body_names[c], out.series[c], settings_.steady_from_s);
    s.max_frequency_ratio = cosim.stability(c).max_frequency_ratio;
    s.max_added_mass_ratio = cosim.stability(c).max_added_mass_ratio;
    const double n = settings_.bekker_sinkage_exponent, D = 2.0 * built_.rollers[c].max_radius_m;
    s.bekker_compaction_resistance_N =
        s.mean_vertical_N * 3.0 * std::sqrt(std::max(0.0, s.mean_sinkage_m) / D) / ((3.0 - n) * (n + 1.0));
    out.summaries.push_back(s);
  }
  out.wall_s = wall_s();
  return out;
}

MachinePassResult run_machine_pass(dem::Model model, dem::State settled, const MachinePassSettings& settings,
                                   const std::function<void(double)>& progress, const PassObserver& after_step) {
  MachinePass pass(std::move(model), std::move(settled), settings);
  while (!pass.done()) {
    pass.step();
    if (progress) progress(std::min(1.0, pass.cosim().time_s() / settings.duration_s));
    if (after_step) after_step(pass.cosim());
  }
  return pass.finish();
}

// Every table written whole under a temporary name and renamed into place (support::write_csv, which makes the
// folder), its numbers in the shortest text that reads back as the same double.
void MachinePassResult::write_csv(const std::filesystem::path& dir) const {
  using support::number_cells;
  for (std::size_t c = 0; c < series.size(); ++c) {
    std::vector<std::vector<std::string>> rows;
    rows.reserve(series[c].size());
    for (const auto& r : series[c])
      rows.push_back(number_cells({r.time_s, r.position_m.x(), r.position_m.y(), r.position_m.z(), r.sinkage_m,
                                   r.draft_N, r.lateral_N, r.vertical_N, r.drive_torque_N_m, r.drive_power_W,
                                   r.spin_rad_s, r.forward_speed_m_s, r.slip, r.soil_power_W, r.floor_load_N}));
    support::write_csv(dir / ("body_" + body_names[c] + ".csv"),
                       {"time_s", "x_m", "y_m", "z_m", "sinkage_m", "draft_N", "lateral_N", "vertical_N",
                        "drive_torque_N_m", "drive_power_W", "spin_rad_s", "forward_speed_m_s", "slip",
                        "soil_power_W", "floor_load_N"},
                       rows);
  }
  std::vector<std::vector<std::string>> profile_rows;
  for (std::size_t l = 0; l < before.size(); ++l)
    for (std::size_t k = 0; k < before[l].distance_m.size(); ++k)
      profile_rows.push_back(number_cells({static_cast<double>(l), before[l].distance_m[k], before[l].height_m[k],
                                           l < after.size() ? after[l].height_m[k]
                                                            : std::numeric_limits<double>::quiet_NaN()}));
  support::write_csv(dir / "profiles.csv", {"line", "distance_m", "height_before_m", "height_after_m"}, profile_rows);
  std::vector<std::vector<std::string>> summary_rows;
  for (const auto& s : summaries) {
    summary_rows.push_back({s.name});
    for (std::string& cell : number_cells({s.mean_sinkage_m, s.max_sinkage_m, s.mean_draft_N, s.mean_vertical_N,
                                           s.mean_drive_torque_N_m, s.mean_drive_power_W, s.mean_slip,
                                           s.mean_soil_power_W, s.max_frequency_ratio, s.max_added_mass_ratio,
                                           s.bekker_compaction_resistance_N, s.mean_floor_load_N, s.floor_share}))
      summary_rows.back().push_back(std::move(cell));
  }
  support::write_csv(dir / "machine_summary.csv",
                     {"body", "mean_sinkage_m", "max_sinkage_m", "mean_draft_N", "mean_vertical_N",
                      "mean_drive_torque_N_m", "mean_drive_power_W", "mean_slip", "mean_soil_power_W",
                      "max_frequency_ratio", "max_added_mass_ratio", "bekker_compaction_resistance_N",
                      "mean_floor_load_N", "floor_share"},
                     summary_rows);
}

}  // namespace rollsim::coupling
