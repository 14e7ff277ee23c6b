#pragma once
// Small models shared by the DEM tests: the paper's soil and steel (docs/source-study.md), one interaction row.
#include "dem/model.h"
#include "dem/simulation.h"

namespace rollsim::dem::fixtures {

inline Material soil() { return {"soil", 2680.0, 1.2e6, 0.38}; }
inline Material steel() { return {"steel", 7850.0, 7.0e10, 0.3}; }

// Materials {soil, steel}; every pair gets the same properties.
inline Model two_material_model(const PairProperties& props, const ContactLaw& law = {}) {
  Model m;
  m.materials = {soil(), steel()};
  m.interactions = InteractionTable(2);
  m.interactions.set(0, 0, props);
  m.interactions.set(0, 1, props);
  m.interactions.set(1, 1, props);
  m.law = law;
  m.gravity = Vec3::Zero();
  m.domain_lo = Vec3(-1, -1, -1);
  m.domain_hi = Vec3(1, 1, 1);
  return m;
}

// A parallel bond: stiffnesses S_n, S_t (N/m^3), strengths sigma_c, tau_c (Pa), disc radius R_B (m); no effects.
inline BondProperties bond(double Sn, double St, double sigma_c, double tau_c, double R_B) {
  BondProperties b;
  b.normal_stiffness_N_m3 = Sn;
  b.shear_stiffness_N_m3 = St;
  b.normal_strength_Pa = sigma_c;
  b.shear_strength_Pa = tau_c;
  b.radius_m = R_B;
  return b;
}

inline ContactLaw law(DampingPart d, TangentialPart t, RollingPart r) {
  ContactLaw l;
  l.damping = d;
  l.tangential = t;
  l.rolling = r;
  return l;
}

}  // namespace rollsim::dem::fixtures

#include "dem/beds/region_fill.h"

namespace rollsim::dem::fixtures {

// A steel floor z = 0 (one-sided plane, normal +z) of this material.
inline void add_floor(Model& m, int material) {
  Wall w;
  w.name = "floor";
  w.shape = geometry::InfinitePlane{Vec3::Zero(), Vec3::UnitZ()};
  w.material = material;
  m.walls.push_back(w);
}

// Five one-sided planes: floor z = 0 and side walls of an open box [0, L] x [0, W].
inline void add_open_box(Model& m, double L, double W, int material) {
  auto plane = [&](const char* name, Vec3 point, Vec3 normal) {
    Wall w;
    w.name = name;
    w.shape = geometry::InfinitePlane{point, normal};
    w.material = material;
    m.walls.push_back(w);
  };
  plane("floor", Vec3::Zero(), Vec3::UnitZ());
  plane("x0", Vec3::Zero(), Vec3::UnitX());
  plane("x1", Vec3(L, 0, 0), -Vec3::UnitX());
  plane("y0", Vec3::Zero(), Vec3::UnitY());
  plane("y1", Vec3(0, W, 0), -Vec3::UnitY());
}

// Random loose packing of n soil spheres of radius r in [0,L]x[0,W]x[0,H].
inline State random_packing(std::int64_t n, double r, double L, double W, double H, std::uint64_t seed) {
  FillRequest q;
  q.region.lo = Vec3::Zero();
  q.region.hi = Vec3(L, W, H);
  q.sizes = {{r, 1.0}};
  q.count = n;
  q.min_gap_m = 0.02 * r;
  q.seed = seed;
  State s;
  std::int64_t id = 0;
  for (const auto& sp : fill_region(q)) s.particles.add(id++, sp.centre, sp.radius_m, soil().density_kg_m3, 0);
  return s;
}

}  // namespace rollsim::dem::fixtures
