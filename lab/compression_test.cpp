#include "lab/compression_test.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "dem/simulation.h"

namespace rollsim::lab {

namespace {

using dem::Vec3;

constexpr double kContactThreshold_N = 1e-3;  // first contact: the platen's force passes 1 mN
// The platen has left the soil when its force falls to this fraction of the peak (or 1 mN): a bonded
// specimen's force falls steeply, not to an exact zero, and an adhesive one may pull on the platen first.
constexpr double kReleaseFractionOfPeak = 0.01;

}  // namespace

CompressionResult run_compression_test(const dem::Model& bed_model, dem::State specimen, const CompressionSettings& s,
                                       const std::function<void(double)>& progress) {
  const auto wall0 = std::chrono::steady_clock::now();
  if (!(s.speed_m_s > 0 && s.max_strain > 0 && s.max_strain < 1 && s.sample_interval_s > 0 && s.start_above_m >= 0 &&
        s.rest_s >= 0 && s.average_strain_window > 0))
    throw std::invalid_argument("compression test: speed, sample interval and strain window must be > 0, max strain in (0, 1)");
  const int platen_material = bed_model.material_index(s.platen_material);
  if (platen_material < 0) throw std::invalid_argument("compression test: no material '" + s.platen_material + "' in the model");
  const dem::Particles& p = specimen.particles;
  if (p.size() == 0) throw std::invalid_argument("compression test: no specimen (the bed has no particles)");

  CompressionResult out;
  Vec3 lo = Vec3::Constant(INFINITY), hi = -lo;
  for (std::size_t i = 0; i < p.size(); ++i) {
    lo = lo.cwiseMin(p.position[i] - Vec3::Constant(p.radius[i]));
    hi = hi.cwiseMax(p.position[i] + Vec3::Constant(p.radius[i]));
  }
  out.diameter_m = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  out.area_m2 = 0.25 * std::numbers::pi * out.diameter_m * out.diameter_m;
  out.particles = p.size();

  specimen.time_s = 0.0;
  specimen.step = 0;
  specimen.bonds = {};  // formed afresh at the formation time of this run
  specimen.walls.clear();  // this run's walls: the model's and the platen
  specimen.pairs = {};     // contact histories start afresh, as in the penetrometer's column
  specimen.wall_contacts = {};
  specimen.forces_from_last_step = false;
  dem::Model model = bed_model;
  dem::Wall platen;
  platen.name = "platen";
  platen.material = platen_material;
  platen.shape = dem::geometry::InfinitePlane(Vec3::Zero(), -Vec3::UnitZ());  // solid above its plane
  const double start_z = hi.z() + s.start_above_m;
  platen.position = Vec3(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()), start_z);
  platen.motion.kind = dem::WallMotion::Kind::External;  // this test drives it: down, then back up
  platen.torque_reference = platen.position;
  const std::size_t k = model.walls.size();
  model.walls.push_back(platen);
  model.domain_hi.z() = std::max(model.domain_hi.z(), start_z + 0.01);
  model.finalize();

  dem::Simulation sim(std::move(model), std::move(specimen));
  const double dt = sim.model().time_step_s;
  const auto steps_per_sample = std::max<std::int64_t>(1, std::llround(s.sample_interval_s / dt));
  {
    dem::WallState& w = sim.state().walls[k];
    w.position = platen.position;
    w.velocity = Vec3::Zero();
  }
  sim.advance(static_cast<std::int64_t>(std::ceil(s.rest_s / dt)));

  // the platen's height is z0 + signed travel, set before each step to where it is at that step's end
  double z = start_z;
  auto move = [&](double velocity_m_s, std::int64_t steps) {
    for (std::int64_t n = 0; n < steps; ++n) {
      z += velocity_m_s * dt;
      dem::WallState& w = sim.state().walls[k];
      w.position.z() = z;
      w.velocity = Vec3(0, 0, velocity_m_s);
      sim.step();
    }
  };
  auto record = [&](bool loading) {
    const dem::WallState& w = sim.state().walls[k];
    out.time_s.push_back(sim.state().time_s);
    out.platen_z_m.push_back(w.position.z());
    out.force_N.push_back(w.force.z());
    out.loading.push_back(loading ? 1 : 0);
  };
  auto strain_at = [&](double platen_z) { return (out.contact_z_m - platen_z) / out.height_m; };
  const double height_estimate = hi.z() - lo.z();
  const double most_travel = s.start_above_m + height_estimate * (s.max_strain + 0.5);
  const double sample_travel = s.speed_m_s * dt * static_cast<double>(steps_per_sample);
  double peak_force = 0.0;
  bool touched = false;
  // loading
  for (double travel = 0.0; travel < most_travel; travel += sample_travel) {
    move(-s.speed_m_s, steps_per_sample);
    const double f = sim.state().walls[k].force.z();
    if (!touched && f > kContactThreshold_N) {
      touched = true;
      // the sample before is the last without contact: the specimen's top lies between the two
      out.contact_z_m = z + sample_travel;
      out.height_m = out.contact_z_m - lo.z();
    }
    record(true);
    peak_force = std::max(peak_force, f);
    if (progress) progress(std::min(0.5, 0.5 * travel / (s.start_above_m + height_estimate * s.max_strain)));
    if (touched && strain_at(z) >= s.max_strain) break;
  }
  if (!touched) throw std::invalid_argument("compression test: the platen never met the specimen");
  out.max_strain_reached = strain_at(z);
  const dem::BondList& bonds = sim.state().bonds;
  out.bonds_broken = bonds.broken_total;
  out.bonds_formed = static_cast<std::int64_t>(bonds.size()) + bonds.broken_total;
  // unloading, at most back to the height of first contact
  if (s.unload) {
    const double release_N = std::max(kContactThreshold_N, kReleaseFractionOfPeak * peak_force);
    const double back = out.contact_z_m - z;
    for (double travel = 0.0; travel < back;) {
      move(s.speed_m_s, steps_per_sample);
      travel += sample_travel;
      record(false);
      if (progress) progress(0.5 + 0.5 * std::min(1.0, travel / back));
      if (out.force_N.back() <= release_N) {
        out.permanent_strain = std::max(0.0, strain_at(z));
        break;
      }
    }
  }
  // strains from first contact (the samples before it negative, so no stress window takes them in)
  for (const double platen_z : out.platen_z_m) out.strain.push_back(strain_at(platen_z));
  // strength and the loading curve
  for (std::size_t n = 0; n < out.force_N.size(); ++n)
    if (out.loading[n] && out.force_N[n] / out.area_m2 > out.peak_stress_Pa) {
      out.peak_stress_Pa = out.force_N[n] / out.area_m2;
      out.strain_at_peak = out.strain[n];
    }
  for (double at : s.report_strains) {
    double sum = 0.0;
    int count = 0;
    for (std::size_t n = 0; n < out.force_N.size(); ++n)
      if (out.loading[n] && std::abs(out.strain[n] - at) <= 0.5 * s.average_strain_window) sum += out.force_N[n], ++count;
    if (count > 0 && at <= out.max_strain_reached + 0.5 * s.average_strain_window)
      out.stress_at_strain_Pa.emplace_back(at, sum / count / out.area_m2);
  }
  out.steps = sim.state().step;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return out;
}

}  // namespace rollsim::lab
