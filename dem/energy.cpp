#include "dem/energy.h"

#include <cmath>

#include "dem/contact/contact_kernels.h"
#include "dem/contact/parts/part_list.h"

namespace rollsim::dem {

namespace {

// The normal potential of one contact at this overlap (dem/energy.h), J: the normal part's (parts/part_list.h), or
// JKR's for gamma > 0 (the contact's surface energy; a: its contact radius); h: the contact's history, valid while
// it is touching.
double normal_potential(const Model& model, const PairConstants& c, double R_star, double overlap, double gamma,
                        double a, const ContactHistory& h) {
  if (gamma > 0.0) return JkrCohesion::elastic_energy(c, R_star, gamma, a);
  return with_normal_part(model.law.normal, [&](auto n) {
    return NormalPartType<decltype(n)::value>::elastic_energy(c, R_star, overlap, h);
  });
}

// The Mindlin spring's and the EPSD rolling spring's energy of one contact of contact radius a (the one the force
// law's spring stiffnesses use: JKR's, else Hertz's sqrt(R* delta)), J.
// S_n: the normal stiffness the force law handed to the rolling spring.
double spring_potential(const Model& model, const PairConstants& c, double R_star, double a, double Sn,
                        const ContactHistory& h) {
  double u = 0.0;
  if (model.law.tangential == TangentialPart::MindlinNoSlip && a > 0.0)
    u += 0.5 * 8.0 * c.G_star * a * h.tangential_displacement.squaredNorm();
  if (model.law.rolling == RollingPart::ElasticPlasticSpringDashpot && c.friction_rolling > 0.0 && a > 0.0) {
    const double kr = 2.25 * Sn * c.friction_rolling * c.friction_rolling * R_star * R_star;
    u += 0.5 * h.rolling_torque.squaredNorm() / kr;
  }
  return u;
}

// Translation and rotation of the free spheres and of each clump once (members move with their clump).
void add_kinetic(const State& s, EnergyBreakdown& e) {
  const Particles& p = s.particles;
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.inv_mass[i] == 0.0 || p.clump[i] >= 0) continue;  // fixed, or counted with its clump
    e.translational_J += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
    e.rotational_J += 0.5 * p.angular_velocity[i].squaredNorm() / p.inv_inertia[i];
  }
  const ClumpList& cl = s.clumps;
  for (size_t c = 0; c < cl.size(); ++c) {
    e.translational_J += 0.5 * cl.mass[c] * cl.velocity[c].squaredNorm();
    e.rotational_J += 0.5 * cl.angular_momentum[c].dot(cl.angular_velocity(c));
  }
}

}  // namespace

double kinetic_energy(const State& s) {
  EnergyBreakdown e;
  add_kinetic(s, e);
  return e.kinetic_J();
}

EnergyBreakdown compute_energy(const Model& model, const State& s) {
  EnergyBreakdown e;
  const Particles& p = s.particles;
  add_kinetic(s, e);
  for (size_t i = 0; i < p.size(); ++i)
    if (p.inv_mass[i] != 0.0) e.gravitational_J -= p.mass[i] * model.gravity.dot(p.position[i]);
  const bool jkr = model.law.cohesion == CohesionPart::Jkr;
  auto contact = [&](const PairConstants& c, double R_star, double overlap, double gamma, const ContactHistory& h) {
    const double a = gamma > 0.0 ? JkrCohesion::contact_radius(c, R_star, gamma, overlap)
                                 : std::sqrt(R_star * std::max(overlap, 0.0));
    e.normal_elastic_J += normal_potential(model, c, R_star, overlap, gamma, a, h);
    const double Sn = gamma > 0.0 ? 2.0 * c.E_star * a : with_normal_part(model.law.normal, [&](auto n) {
      return NormalPartType<decltype(n)::value>::stiffness_at(c, R_star, std::max(overlap, 0.0));
    });
    e.tangential_elastic_J += spring_potential(model, c, R_star, a, Sn, h);
  };
  const PairList& pl = s.pairs;
  for (size_t i = 0; i + 1 < pl.row_start.size(); ++i) {
    for (std::int32_t k = pl.row_start[i]; k < pl.row_start[i + 1]; ++k) {
      const auto kk = static_cast<size_t>(k);
      const size_t j = static_cast<size_t>(pl.partner[kk]);
      const double R_star = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
      const double overlap = p.radius[i] + p.radius[j] - (p.position[i] - p.position[j]).norm();
      const PairConstants& c = model.pair(p.material[i], p.material[j]);
      // JKR acts between different bodies only (contact_forces.cpp), and holds a made contact to delta_c
      const bool one_body = p.body[i] >= 0 && p.body[i] == p.body[j];
      const double gamma = jkr && !one_body ? c.surface_energy_J_m2 : 0.0;
      if (gamma > 0.0 ? !pl.touching[kk] : overlap <= 0.0) continue;
      contact(c, R_star, overlap, gamma, pl.history.get(kk));
    }
  }
  std::vector<geometry::SurfacePoint> points;
  const auto& wc = s.wall_contacts;
  for (size_t i = 0; i < p.size() && wc.row_start.size() == p.size() + 1; ++i) {
    for (std::int32_t k = wc.row_start[i]; k < wc.row_start[i + 1]; ++k) {
      const auto kk = static_cast<size_t>(k);
      if (!wc.touching[kk]) continue;
      const size_t w = static_cast<size_t>(wc.wall[kk]);
      const PairConstants& c = model.pair(p.material[i], model.walls[w].material);
      const double gamma = jkr ? c.surface_energy_J_m2 : 0.0;
      const double reach = p.radius[i] - JkrCohesion::wall_break_overlap(c, p.radius[i], gamma);
      points.clear();
      geometry::collect_surface_points(model.walls[w].shape, s.walls[w].to_local(p.position[i]), reach, points, true);
      for (const auto& sp : points)
        if (sp.feature == wc.feature[kk]) contact(c, p.radius[i], p.radius[i] - sp.distance, gamma, wc.history[kk]);
    }
  }
  const BondList& b = s.bonds;
  for (size_t k = 0; k < b.size(); ++k) {
    const BondProperties& prop =
        model.pair(p.material[static_cast<size_t>(b.i[k])], p.material[static_cast<size_t>(b.j[k])]).bond;
    if (!prop.enabled()) continue;
    const double R = prop.radius_m;
    const double A = std::numbers::pi * R * R, J = 0.5 * std::numbers::pi * R * R * R * R;
    const double Sn = prop.normal_stiffness_N_m3, St = prop.shear_stiffness_N_m3;
    e.bond_elastic_J += b.normal_force[k] * b.normal_force[k] / (2.0 * Sn * A);
    if (St > 0.0) {
      e.bond_elastic_J += b.shear_force[k].squaredNorm() / (2.0 * St * A);
      e.bond_elastic_J += b.twist_moment[k] * b.twist_moment[k] / (2.0 * St * J);
    }
    e.bond_elastic_J += b.bending_moment[k].squaredNorm() / (2.0 * Sn * 0.5 * J);
  }
  return e;
}

}  // namespace rollsim::dem
