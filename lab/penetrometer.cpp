#include "lab/penetrometer.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <set>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "dem/simulation.h"
#include "dem/state_subset.h"

namespace rollsim::lab {

double PenetrometerSettings::cone_length_m() const {
  return needle_radius_m / std::tan(cone_half_angle_deg * std::numbers::pi / 180.0);
}

namespace {

using dem::Vec3;

constexpr double kContactThreshold_N = 1e-3;  // first contact: the force on the needle passes 1 mN
// faster than this a sphere is in flight, not resting soil (10 times the paper's needle speed; a settled bed's
// spheres move at mm/s)
constexpr double kInFlightSpeed_m_s = 0.1;

dem::Wall plane_wall(const std::string& name, std::int32_t material, const Vec3& point, const Vec3& normal) {
  dem::Wall w;
  w.name = name;
  w.material = material;
  w.shape = dem::geometry::InfinitePlane(point, normal);
  return w;
}

}  // namespace

PenetrometerResult run_penetrometer(const dem::Model& bed_model, const dem::State& bed, const PenetrometerSettings& asked,
                                    const std::function<void(double)>& progress) {
  PenetrometerSettings s = asked;
  if (s.placement == PenetrometerSettings::Placement::highest_sphere) {
    const dem::Particles& p = bed.particles;
    double top = -INFINITY;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.position[i].z() + p.radius[i] > top) {
        top = p.position[i].z() + p.radius[i];
        s.x_m = p.position[i].x();
        s.y_m = p.position[i].y();
      }
  } else if (s.placement == PenetrometerSettings::Placement::centre_of_mass) {
    const auto centre = dem::free_mass_mean(bed.particles, bed.particles.position);
    if (!centre) throw std::invalid_argument("penetrometer: at_m centre_of_mass, but the bed has no free sphere");
    s.x_m = centre->x();
    s.y_m = centre->y();
  }
  const auto wall0 = std::chrono::steady_clock::now();
  if (!(s.needle_radius_m > 0 && s.speed_m_s > 0 && s.depth_m > 0 && s.sample_interval_s > 0 &&
        s.cone_half_angle_deg > 0 && s.cone_half_angle_deg < 90))
    throw std::invalid_argument("penetrometer: radius, speed, depth, sample interval and cone angle must be > 0");
  const int needle_material = bed_model.material_index(s.needle_material);
  if (needle_material < 0) throw std::invalid_argument("penetrometer: no material '" + s.needle_material + "' in the model");

  // the column: the particles within the crop square, every clod touching it kept whole with its bonds (or as
  // its rigid clump), at the velocities the bed had; contact histories start afresh
  const dem::Particles& p = bed.particles;
  PenetrometerResult out;
  out.x_m = s.x_m;
  out.y_m = s.y_m;
  out.surface_z_m = -INFINITY;
  double moving_top = -INFINITY;  // the same over the spheres in flight
  std::vector<dem::ParticleIndex> inside;
  const bool frozen_shell = s.frozen_shell_m && s.crop_half_width_m;
  const double reach = s.crop_half_width_m ? *s.crop_half_width_m + (frozen_shell ? *s.frozen_shell_m : 0.0) : 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& x = p.position[i];
    const double dx = x.x() - s.x_m, dy = x.y() - s.y_m;
    if (s.crop_half_width_m && (std::abs(dx) > reach || std::abs(dy) > reach)) continue;
    inside.push_back(static_cast<dem::ParticleIndex>(i));
    // the soil's surface: a loose sphere in flight above it (thrown by a roller, still falling) is not soil; the
    // needle started over one such sphere on a field bed (0.2 m above the surface at 1.05 m/s) went its whole 110 mm
    // of travel through air. A clod's spheres are soil moving or not (a moving sample is reported as such), and
    // where every sphere under the needle is loose and moving, the highest of them is taken (the test then says
    // the sample moved from under the needle).
    if (std::hypot(dx, dy) < s.needle_radius_m + p.radius[i]) {
      const bool in_flight = p.body[i] < 0 && p.velocity[i].norm() > kInFlightSpeed_m_s;
      double& top = in_flight ? moving_top : out.surface_z_m;
      top = std::max(top, x.z() + p.radius[i]);
    }
  }
  if (!std::isfinite(out.surface_z_m)) out.surface_z_m = moving_top;
  if (!std::isfinite(out.surface_z_m))
    throw std::invalid_argument("penetrometer: no soil under the probe point");
  // The column with its contact histories (tangential springs, JKR contacts held) and wall contacts, when the bed
  // brings them: the sample goes on from its contacts rather than from fresh ones. Cut loose from them, a clod at
  // rest on its plate slipped and rang (its centre of mass at 2 to 10 mm/s when the push started, after a settle
  // that ended below 1 mm/s).
  dem::State column = dem::state_subset(bed, frozen_shell ? inside : dem::with_whole_bodies(p, inside));
  column.time_s = 0.0;
  column.step = 0;
  out.particles = column.particles.size();
  if (frozen_shell) {  // the shell's spheres held where they are
    dem::Particles& c = column.particles;
    for (std::size_t i = 0; i < c.size(); ++i) {
      const double dx = c.position[i].x() - s.x_m, dy = c.position[i].y() - s.y_m;
      if (std::abs(dx) <= *s.crop_half_width_m && std::abs(dy) <= *s.crop_half_width_m) continue;
      c.velocity[i].setZero();
      c.angular_velocity[i].setZero();
      c.inv_mass[i] = 0.0;
      c.inv_inertia[i] = 0.0;
      ++out.fixed_particles;
    }
  }

  dem::Model model = bed_model;
  const dem::Particles& kept = column.particles;
  const bool one_clod = kept.size() > 0 && kept.body[0] >= 0 &&
                        std::all_of(kept.body.begin(), kept.body.end(), [&](auto b) { return b == kept.body[0]; });
  out.side_walls = s.crop_half_width_m && !frozen_shell &&
                   (s.side_walls == PenetrometerSettings::SideWalls::on ||
                    (s.side_walls == PenetrometerSettings::SideWalls::automatic && !one_clod));
  if (out.side_walls) {
    // the side walls just outside every kept sphere (whole clods may reach past the crop square), 1 mm clear
    Vec3 lo = Vec3::Constant(INFINITY), hi = -lo;
    const dem::Particles& c = column.particles;
    for (std::size_t i = 0; i < c.size(); ++i) {
      lo = lo.cwiseMin(c.position[i] - Vec3::Constant(c.radius[i]));
      hi = hi.cwiseMax(c.position[i] + Vec3::Constant(c.radius[i]));
    }
    const std::int32_t m = needle_material;
    model.walls.push_back(plane_wall("column_x_lo", m, Vec3(lo.x() - 1e-3, 0, 0), Vec3::UnitX()));
    model.walls.push_back(plane_wall("column_x_hi", m, Vec3(hi.x() + 1e-3, 0, 0), -Vec3::UnitX()));
    model.walls.push_back(plane_wall("column_y_lo", m, Vec3(0, lo.y() - 1e-3, 0), Vec3::UnitY()));
    model.walls.push_back(plane_wall("column_y_hi", m, Vec3(0, hi.y() + 1e-3, 0), -Vec3::UnitY()));
  }
  // the needle: a solid cone with its apex at the local origin (tip), then the shaft, both moving down
  const double cone_height = s.cone_length_m();
  const double start_z = out.surface_z_m + s.start_above_m;
  out.start_z_m = start_z;
  // the push ends depth_m below where the tip first met soil, which may be below the highest sphere (the tip
  // slips past it), or depth_m below that surface; the needle's path is bounded by start_above_m + depth_m +
  // max_extra_travel_m
  const double travel = s.start_above_m + s.depth_m + s.max_extra_travel_m;
  const double push_s = travel / s.speed_m_s;
  dem::WallMotion down;
  down.kind = dem::WallMotion::Kind::Kinematic;
  down.velocity = Vec3(0, 0, -s.speed_m_s);
  down.start_time_s = s.rest_s;
  down.stop_time_s = s.rest_s + push_s;
  dem::Wall cone;
  cone.name = "needle_cone";
  cone.material = needle_material;
  cone.shape = dem::geometry::Frustum::solid(0.0, 0.0, s.needle_radius_m, cone_height);
  cone.position = Vec3(s.x_m, s.y_m, start_z);
  cone.motion = down;
  cone.motion.rotation_centre = cone.position;
  dem::Wall shaft = cone;
  shaft.name = "needle_shaft";
  const double shaft_length = travel + 0.05;
  shaft.shape = dem::geometry::Cylinder::solid(s.needle_radius_m, shaft_length);
  shaft.position = Vec3(s.x_m, s.y_m, start_z + cone_height + 0.5 * shaft_length);
  shaft.motion.rotation_centre = shaft.position;
  const std::size_t cone_wall = model.walls.size();
  model.walls.push_back(cone);
  model.walls.push_back(shaft);
  model.domain_hi.z() = std::max(model.domain_hi.z(), shaft.position.z() + shaft_length);
  model.finalize();

  dem::Simulation sim(std::move(model), std::move(column));
  const double dt = sim.model().time_step_s;
  const auto steps_per_sample = std::max<std::int64_t>(1, std::llround(s.sample_interval_s / dt));
  const auto rest_steps = static_cast<std::int64_t>(std::ceil(s.rest_s / dt));
  const auto push_steps = static_cast<std::int64_t>(std::ceil(push_s / dt));
  sim.advance(rest_steps);
  // the bonds as the push starts (formed by now if the law has them), by their spheres' ids
  auto bond_ids = [&] {
    const dem::State& st = sim.state();
    std::set<std::pair<dem::ParticleId, dem::ParticleId>> ids;
    for (std::size_t b = 0; b < st.bonds.size(); ++b) {
      const auto a = st.particles.id[static_cast<std::size_t>(st.bonds.i[b])];
      const auto c = st.particles.id[static_cast<std::size_t>(st.bonds.j[b])];
      ids.emplace(std::min(a, c), std::max(a, c));
    }
    return ids;
  };
  const auto bonds_before = bond_ids();
  out.bonds_at_push = bonds_before.size();
  // where each sphere was when the push started: a broken bond is placed in the clod as the needle found it
  // (its pieces may roll away afterwards)
  std::map<dem::ParticleId, Vec3> start_position;
  for (std::size_t i = 0; i < sim.state().particles.size(); ++i)
    start_position[sim.state().particles.id[i]] = sim.state().particles.position[i];
  // over the column's spheres free to move (not a frozen shell's); zero where none is
  const auto free_mean = [&](const std::vector<Vec3>& field) {
    return dem::free_mass_mean(sim.state().particles, field).value_or(Vec3::Zero());
  };
  out.bulk_speed_at_push_m_s = free_mean(sim.state().particles.velocity).norm();
  for (std::size_t i = 0; i < sim.state().particles.size(); ++i)
    if (sim.state().particles.inv_mass[i] != 0.0)
      out.max_speed_at_push_m_s = std::max(out.max_speed_at_push_m_s, sim.state().particles.velocity[i].norm());
  // the column's centre of mass across (x, y)
  const auto centre_across = [&] {
    const Vec3 c = free_mean(sim.state().particles.position);
    return Vec3(c.x(), c.y(), 0.0);
  };
  const Vec3 centre_at_push = centre_across();
  out.axis_offset_from_centre_of_mass_m = std::hypot(centre_at_push.x() - s.x_m, centre_at_push.y() - s.y_m);
  std::optional<double> contact_z;
  // the bonds still whole when the tip passes 30 mm below first contact: the break map at the calibration's depth
  std::optional<std::set<std::pair<dem::ParticleId, dem::ParticleId>>> bonds_at_30mm;
  for (std::int64_t k = 0; k < push_steps; k += steps_per_sample) {
    sim.advance(std::min(steps_per_sample, push_steps - k));
    const auto& ws = sim.state().walls;
    const double tip = ws[cone_wall].position.z(), force = ws[cone_wall].force.z() + ws[cone_wall + 1].force.z();
    if (!contact_z && force > kContactThreshold_N) contact_z = out.tip_z_m.empty() ? tip : out.tip_z_m.back();
    if (contact_z && !bonds_at_30mm && tip <= *contact_z - 0.030) bonds_at_30mm = bond_ids();
    out.tip_z_m.push_back(tip);
    out.force_N.push_back(force);
    out.sample_shift_m.push_back((centre_across() - centre_at_push).norm());
    if (progress) progress(std::min(1.0, static_cast<double>(k + steps_per_sample) / static_cast<double>(push_steps)));
    if (contact_z && tip <= (s.depth_from == PenetrometerSettings::DepthFrom::surface ? out.surface_z_m : *contact_z) -
                                 s.depth_m)
      break;
  }
  out.steps = sim.state().step;
  if (!contact_z)
    throw std::runtime_error(fmt::format(
        "penetrometer: the needle at ({:.4f}, {:.4f}) m went {:.1f} mm down and met no soil: the sample moved from "
        "under it (its centre of mass moved at {:.3g} m/s when the push started, its fastest sphere at {:.3g} m/s); "
        "let it come to rest before the test (a longer time.duration_s, or time.stop_when with bulk_speed_below_m_s)",
        s.x_m, s.y_m, 1e3 * travel, out.bulk_speed_at_push_m_s, out.max_speed_at_push_m_s));
  {
    const auto bonds_after = bond_ids();
    std::set<dem::ParticleId> present;
    for (const auto id : sim.state().particles.id) present.insert(id);
    for (const auto& [a, c] : bonds_before) {
      // intact, or gone with a sphere removed for leaving the domain (not a break)
      if (bonds_after.count({a, c}) || !present.count(a) || !present.count(c)) continue;
      PenetrometerResult::BrokenBond b;
      b.centre_m = 0.5 * (start_position.at(a) + start_position.at(c));
      b.from_axis_m = std::hypot(b.centre_m.x() - s.x_m, b.centre_m.y() - s.y_m);
      b.below_surface_m = out.surface_z_m - b.centre_m.z();
      b.by_30mm = bonds_at_30mm && bonds_at_30mm->count({a, c}) == 0;
      out.broken_bonds.push_back(b);
    }
  }
  for (const double d : sim.state().bonds.plastic_displacement_m) out.bonds_yielded_intact += d > 0.0 ? 1 : 0;
  out.curve = firmness_curve(out.tip_z_m, out.force_N, s.needle_radius_m, kContactThreshold_N);
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return out;
}

}  // namespace rollsim::lab
