#include "dem/contact_forces.h"

#include <limits>

#include "dem/contact_response.h"

namespace rollsim::dem {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Stage 1: every pair of the half list, in parallel over rows; results go to the pair's own slots.
void pair_contacts(const Model& model, State& s) {
  Particles& p = s.particles;
  PairList& pl = s.pairs;
  const double dt = model.time_step_s;
  const std::int64_t n = static_cast<std::int64_t>(p.size());
  const size_t nm = model.materials.size();
#pragma omp parallel for schedule(dynamic, 256)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const size_t i = static_cast<size_t>(ii);
    const Vec3 xi = p.position[i];
    const double ri = p.radius[i];
    const size_t mat_i = static_cast<size_t>(p.material[i]) * nm;
    for (std::int32_t k = pl.row_start[i]; k < pl.row_start[i + 1]; ++k) {
      const size_t kk = static_cast<size_t>(k);
      const size_t j = static_cast<size_t>(pl.partner[kk]);
      ContactHistory& h = pl.history[kk];
      const Vec3 d = xi - p.position[j];
      const double dist2 = d.squaredNorm();
      const double rsum = ri + p.radius[j];
      if (dist2 >= rsum * rsum) {
        if (h.flags != 0) h.reset();  // contact broken: its history goes with it
        continue;
      }
      const double dist = std::sqrt(dist2);
      const Vec3 nrm = d / dist;
      const double overlap = rsum - dist;
      const double rj = p.radius[j];
      ContactGeometry g;
      g.normal = nrm;
      g.overlap = overlap;
      g.R_star = ri * rj / rsum;
      g.m_star = 1.0 / (p.inv_mass[i] + p.inv_mass[j]);
      g.arm_i = ri - 0.5 * overlap;
      g.arm_j = rj - 0.5 * overlap;
      g.radius_i = ri;
      g.radius_j = rj;
      g.inv_inertia_i = p.inv_inertia[i];
      g.inv_inertia_j = p.inv_inertia[j];
      g.inertia_i_eff = 1.0 / p.inv_inertia[i] + p.mass[i] * ri * ri;
      g.inertia_j_eff = 1.0 / p.inv_inertia[j] + p.mass[j] * rj * rj;
      g.wall = false;
      ContactKinematics kin;
      kin.relative_velocity = p.velocity[i] - p.velocity[j] -
                              (g.arm_i * p.angular_velocity[i] + g.arm_j * p.angular_velocity[j]).cross(nrm);
      kin.relative_angular_velocity = p.angular_velocity[i] - p.angular_velocity[j];
      const PairConstants& c = model.pair_constants[mat_i + static_cast<size_t>(p.material[j])];
      const ContactResult r = evaluate_contact(model.law, c, g, kin, h, dt);
      pl.force_on_i[kk] = r.force_on_i;
      pl.torque_on_i[kk] = r.torque_on_i;
      pl.torque_on_j[kk] = r.torque_on_j;
    }
  }
}

// Stage 2 helper: the contacts of particle i with the walls near it.
void wall_contacts_of(const Model& model, State& s, size_t i, std::vector<geometry::SurfacePoint>& points,
                      Vec3& force, Vec3& torque) {
  Particles& p = s.particles;
  WallContactList& wc = s.wall_contacts;
  const std::int32_t begin = wc.row_start[i], end = wc.row_start[i + 1];
  for (std::int32_t k = begin; k < end; ++k) wc.history[static_cast<size_t>(k)].flags &= ~ContactHistory::kTouching;
  const double ri = p.radius[i];
  for (std::int32_t k = begin; k < end;) {
    const std::int32_t w = wc.wall[static_cast<size_t>(k)];
    std::int32_t k_end = k;
    while (k_end < end && wc.wall[static_cast<size_t>(k_end)] == w) ++k_end;
    const Wall& wall = model.walls[static_cast<size_t>(w)];
    const WallState& ws = s.walls[static_cast<size_t>(w)];
    points.clear();
    geometry::collect_surface_points(wall.shape, ws.to_local(p.position[i]), ri, points, /*deduplicate=*/true);
    for (const auto& sp : points) {
      const double overlap = ri - sp.distance;
      if (!(overlap > 0.0)) continue;
      // find this feature's history slot; a contact the skin guarantee missed gets a fresh one
      ContactHistory scratch;
      ContactHistory* h = &scratch;
      size_t slot = std::numeric_limits<size_t>::max();
      for (std::int32_t q = k; q < k_end; ++q)
        if (wc.feature[static_cast<size_t>(q)] == sp.feature) {
          slot = static_cast<size_t>(q);
          h = &wc.history[slot];
          break;
        }
      const Vec3 nrm = ws.to_world_direction(sp.normal);
      const Vec3 point = ws.to_world_point(sp.point);
      ContactGeometry g;
      g.normal = nrm;
      g.overlap = overlap;
      g.R_star = ri;
      g.m_star = p.mass[i];
      g.arm_i = ri - overlap;  // contact point on the wall surface
      g.arm_j = 0.0;
      g.radius_i = ri;
      g.radius_j = kInfinity;
      g.inv_inertia_i = p.inv_inertia[i];
      g.inv_inertia_j = 0.0;
      g.inertia_i_eff = 1.0 / p.inv_inertia[i] + p.mass[i] * ri * ri;
      g.inertia_j_eff = kInfinity;
      g.wall = true;
      ContactKinematics kin;
      kin.relative_velocity = p.velocity[i] - g.arm_i * p.angular_velocity[i].cross(nrm) - ws.point_velocity(point);
      kin.relative_angular_velocity = p.angular_velocity[i] - ws.angular_velocity;
      const PairConstants& c = model.pair(p.material[i], wall.material);
      const ContactResult r = evaluate_contact(model.law, c, g, kin, *h, model.time_step_s);
      force += r.force_on_i;
      torque += r.torque_on_i;
      if (slot != std::numeric_limits<size_t>::max()) {
        wc.force_on_wall[slot] += -r.force_on_i;
        wc.couple_on_wall[slot] += r.torque_on_j;
        wc.contact_point[slot] = point;
      }
    }
    k = k_end;
  }
  for (std::int32_t k = begin; k < end; ++k)
    if (!wc.history[static_cast<size_t>(k)].touching()) wc.history[static_cast<size_t>(k)].reset();
}

}  // namespace

void compute_forces(const Model& model, State& s) {
  pair_contacts(model, s);

  // Stage 2: per particle, gather its pair forces in a fixed order, add wall contacts and gravity.
  Particles& p = s.particles;
  const PairList& pl = s.pairs;
  WallContactList& wc = s.wall_contacts;
  const std::int64_t n = static_cast<std::int64_t>(p.size());
  std::fill(wc.force_on_wall.begin(), wc.force_on_wall.end(), Vec3::Zero());
  std::fill(wc.couple_on_wall.begin(), wc.couple_on_wall.end(), Vec3::Zero());
#pragma omp parallel
  {
    std::vector<geometry::SurfacePoint> points;
#pragma omp for schedule(static)
    for (std::int64_t ii = 0; ii < n; ++ii) {
      const size_t i = static_cast<size_t>(ii);
      Vec3 f = p.mass[i] * model.gravity;
      Vec3 t = Vec3::Zero();
      for (std::int32_t k = pl.row_start[i]; k < pl.row_start[i + 1]; ++k) {
        const size_t kk = static_cast<size_t>(k);
        if (!pl.history[kk].touching()) continue;
        f += pl.force_on_i[kk];
        t += pl.torque_on_i[kk];
      }
      for (std::int32_t c = pl.col_start[i]; c < pl.col_start[i + 1]; ++c) {
        const size_t kk = static_cast<size_t>(pl.col_pair[static_cast<size_t>(c)]);
        if (!pl.history[kk].touching()) continue;
        f -= pl.force_on_i[kk];
        t += pl.torque_on_j[kk];
      }
      if (wc.row_start[i] != wc.row_start[i + 1]) wall_contacts_of(model, s, i, points, f, t);
      p.force[i] = f;
      p.torque[i] = t;
    }
  }

  // Stage 3: wall wrenches, summed serially in entry order (deterministic).
  for (auto& ws : s.walls) {
    ws.force.setZero();
    ws.torque.setZero();
  }
  for (size_t k = 0; k < wc.size(); ++k) {
    if (!wc.history[k].touching()) continue;
    WallState& ws = s.walls[static_cast<size_t>(wc.wall[k])];
    ws.force += wc.force_on_wall[k];
    ws.torque += (wc.contact_point[k] - ws.torque_reference).cross(wc.force_on_wall[k]) + wc.couple_on_wall[k];
  }
}

}  // namespace rollsim::dem
