#include "mbd/machine_spec.h"

#include <cmath>
#include <stdexcept>

namespace rollsim::mbd {

double TractorMotion::distance_m(double t) const {
  const double s = t - start_s;
  if (s <= 0) return 0.0;
  if (s < ramp_s) return 0.5 * speed_m_s * s * s / ramp_s;
  return speed_m_s * (s - 0.5 * ramp_s);
}

double TractorMotion::speed_at(double t) const {
  const double s = t - start_s;
  if (s < 0) return 0.0;
  if (s < ramp_s) return speed_m_s * s / ramp_s;
  return speed_m_s;
}

double TractorMotion::acceleration_at(double t) const {
  const double s = t - start_s;
  return (s >= 0 && s < ramp_s) ? speed_m_s / ramp_s : 0.0;
}

namespace {
[[noreturn]] void refuse(const MachineSpec& m, const std::string& what) {
  throw std::invalid_argument("machine '" + m.name + "': " + what);
}
bool unit_quaternion(const Quat& q) { return q.coeffs().allFinite() && std::abs(q.norm() - 1.0) < 1e-9; }
}  // namespace

void validate(const MachineSpec& m) {
  if (!std::isfinite(m.tractor.speed_m_s)) refuse(m, "tractor speed must be finite");
  if (!(m.tractor.start_s >= 0) || !std::isfinite(m.tractor.start_s)) refuse(m, "tractor start must be >= 0");
  if (!(m.tractor.ramp_s >= 0) || !std::isfinite(m.tractor.ramp_s)) refuse(m, "tractor ramp must be >= 0");
  const HitchSpec& h = m.hitch;
  if (!h.pivot_m.allFinite()) refuse(m, "hitch pivot must be finite");
  if (!(h.slider_mass_kg > 0) || !std::isfinite(h.slider_mass_kg)) refuse(m, "hitch slider mass must be > 0");
  if (!(h.travel_min_m <= 0 && h.travel_max_m >= 0)) refuse(m, "hitch travel must include 0 (the start position)");
  if (!(h.pitch_min_rad <= 0 && h.pitch_max_rad >= 0)) refuse(m, "hitch pitch range must include 0");
  if (h.hold) {
    if (!std::isfinite(h.hold->target_travel_m) || h.hold->target_travel_m < h.travel_min_m ||
        h.hold->target_travel_m > h.travel_max_m)
      refuse(m, "the held hitch's target travel must be finite and within the hitch's travel");
    if (!(h.hold->lowering_s >= 0) || !std::isfinite(h.hold->lowering_s)) refuse(m, "the held hitch's lowering time must be >= 0");
  }
  if (!(h.down_force.stiffness_N_per_m >= 0) || !std::isfinite(h.down_force.preload_N))
    refuse(m, "down-force spring needs stiffness >= 0 and a finite preload");
  validate(m.frame.body);
  if (!unit_quaternion(m.frame.shape_pose.orientation) || !m.frame.shape_pose.position.allFinite())
    refuse(m, "frame pose must be finite with a unit quaternion");
  if (m.rollers.empty()) refuse(m, "no rollers");
  for (const auto& r : m.rollers) {
    validate(r.body);
    if (!unit_quaternion(r.shape_pose.orientation) || !r.shape_pose.position.allFinite())
      refuse(m, "roller '" + r.body.name + "': pose must be finite with a unit quaternion");
    if (!(std::abs(r.axis.norm() - 1.0) <= 1e-9)) refuse(m, "roller '" + r.body.name + "': axis must be a unit vector");
    if (r.drive.kind == RollerDrive::Kind::motor) {
      if (!std::isfinite(r.drive.speed_rad_s)) refuse(m, "roller '" + r.body.name + "': motor speed must be finite");
      if (!(r.drive.torque_limit_N_m > 0) || !std::isfinite(r.drive.torque_limit_N_m))
        refuse(m, "roller '" + r.body.name + "': motor torque limit must be > 0");
    }
  }
}

void validate(const WorldSettings& w) {
  if (!w.gravity_m_s2.allFinite()) throw std::invalid_argument("world: gravity must be finite");
  if (!(w.time_step_s > 0) || !std::isfinite(w.time_step_s)) throw std::invalid_argument("world: time step must be > 0");
  if (!(w.solver_iterations > 0)) throw std::invalid_argument("world: solver iterations must be > 0");
  if (w.ground && (!std::isfinite(w.ground->height_m) || !(w.ground->friction >= 0)))
    throw std::invalid_argument("world: ground needs a finite height and friction >= 0");
}

double carried_mass_kg(const MachineSpec& m) {
  double carried = m.hitch.slider_mass_kg + m.frame.body.mass_kg;
  for (const auto& r : m.rollers) carried += r.body.mass_kg;
  return carried;
}

}  // namespace rollsim::mbd
