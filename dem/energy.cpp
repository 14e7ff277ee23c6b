#include "dem/energy.h"

#include "dem/contact_kernels.h"

namespace rollsim::dem {

EnergyBreakdown compute_energy(const Model& model, const State& s) {
  EnergyBreakdown e;
  const Particles& p = s.particles;
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.inv_mass[i] == 0.0) continue;
    e.translational_J += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
    e.rotational_J += 0.5 * p.angular_velocity[i].squaredNorm() / p.inv_inertia[i];
    e.gravitational_J -= p.mass[i] * model.gravity.dot(p.position[i]);
  }
  auto spring_energy = [&](const PairConstants& c, double R_star, double overlap, const ContactHistory& h) {
    e.normal_elastic_J += kernels::hertz_elastic_energy(c.E_star, R_star, overlap);
    const double St = kernels::mindlin_tangential_stiffness(c.G_star, R_star, overlap);
    e.tangential_elastic_J += 0.5 * St * h.tangential_displacement.squaredNorm();
  };
  const PairList& pl = s.pairs;
  for (size_t i = 0; i + 1 < pl.row_start.size(); ++i) {
    for (std::int32_t k = pl.row_start[i]; k < pl.row_start[i + 1]; ++k) {
      const size_t j = static_cast<size_t>(pl.partner[static_cast<size_t>(k)]);
      const double overlap = p.radius[i] + p.radius[j] - (p.position[i] - p.position[j]).norm();
      if (overlap <= 0) continue;
      spring_energy(model.pair(p.material[i], p.material[j]), p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]),
                    overlap, pl.history[static_cast<size_t>(k)]);
    }
  }
  std::vector<geometry::SurfacePoint> points;
  for (size_t i = 0; i < p.size(); ++i) {
    const auto& wc = s.wall_contacts;
    if (wc.row_start.size() != p.size() + 1) break;
    for (std::int32_t k = wc.row_start[i]; k < wc.row_start[i + 1]; ++k) {
      const auto& h = wc.history[static_cast<size_t>(k)];
      if (!wc.touching[static_cast<size_t>(k)]) continue;
      const size_t w = static_cast<size_t>(wc.wall[static_cast<size_t>(k)]);
      points.clear();
      geometry::collect_surface_points(model.walls[w].shape, s.walls[w].to_local(p.position[i]), p.radius[i], points,
                                       true);
      for (const auto& sp : points)
        if (sp.feature == wc.feature[static_cast<size_t>(k)] && sp.distance < p.radius[i])
          spring_energy(model.pair(p.material[i], model.walls[w].material), p.radius[i], p.radius[i] - sp.distance, h);
    }
  }
  return e;
}

}  // namespace rollsim::dem
