#pragma once
// Spheres in structure-of-arrays storage. The hot arrays (position, velocity, angular velocity,
// force, torque, radius, inverse mass/inertia, material) are read by the force loop; the cold ones
// (id, body) only by output and bookkeeping. Every array has size() entries; index i is the same
// particle in all of them. Indices change when the neighbour search sorts particles in space; the
// stable identity is id[i].
#include <numbers>
#include <optional>
#include <vector>

#include "dem/array_set.h"
#include "dem/types.h"

namespace rollsim::dem {

// The reduced mass m* = 1 / (1/m_i + 1/m_j) of a pair from the inverse masses (a clod member's is its clod's); 0 for
// two fixed particles (inverse mass 0), whose contact neither moves and is not damped (a penetrometer's frozen shell).
inline double pair_reduced_mass(double inv_mass_i, double inv_mass_j) {
  const double inv = inv_mass_i + inv_mass_j;
  return inv > 0.0 ? 1.0 / inv : 0.0;
}

struct Particles : ArraySet<Particles> {
  // hot
  std::vector<Vec3> position;          // m, world frame
  std::vector<Vec3> velocity;          // m/s
  std::vector<Vec3> angular_velocity;  // rad/s
  std::vector<Vec3> force;             // N, total of the current step
  std::vector<Vec3> torque;            // N m, about the particle centre
  // N m: the bound of EDEM's rolling resistance on this particle in the current step, sum over its contacts of
  // mu_r F_n R (dem/contact/contact_response.h). Not in `torque`: the kick applies it against the particle's own
  // rotation, stopping that rotation within the step but never reversing it, and holding a particle at rest against
  // any smaller torque (Coulomb's law for rolling, its sign at zero speed the whole interval; dem/integrator.h)
  std::vector<double> rolling_bound;
  std::vector<double> radius;          // m
  std::vector<double> mass;            // kg
  std::vector<double> inv_mass;        // 1/kg (0: fixed particle)
  std::vector<double> inv_inertia;     // 1/(kg m^2), solid sphere I = 2/5 m r^2 (0: fixed)
  std::vector<std::int32_t> material;  // index into Model::materials
  // cold
  std::vector<ParticleId> id;          // stable identity
  std::vector<std::int32_t> body;      // clod / body id, -1 for a free sphere
  // rigid clump (dem/beds/clumps.h) the particle is a member of, -1 for none. A member moves with its clump; its
  // inv_mass is the clump's (the effective mass of its contacts, as EDEM takes for multi-sphere particles)
  // while mass stays its own share (gravity, output).
  std::vector<std::int32_t> clump;

  size_t size() const { return position.size(); }

  // Appends a solid sphere of uniform density at rest.
  ParticleIndex add(ParticleId pid, const Vec3& x, double r, double density_kg_m3, std::int32_t mat,
                    std::int32_t body_id = -1) {
    const double m = 4.0 / 3.0 * std::numbers::pi * r * r * r * density_kg_m3;
    position.push_back(x);
    velocity.push_back(Vec3::Zero());
    angular_velocity.push_back(Vec3::Zero());
    force.push_back(Vec3::Zero());
    torque.push_back(Vec3::Zero());
    rolling_bound.push_back(0.0);
    radius.push_back(r);
    mass.push_back(m);
    inv_mass.push_back(1.0 / m);
    inv_inertia.push_back(1.0 / (0.4 * m * r * r));
    material.push_back(mat);
    id.push_back(pid);
    body.push_back(body_id);
    clump.push_back(-1);
    return static_cast<ParticleIndex>(size() - 1);
  }

  // Reorders every array so that new index k holds old particle order[k]; an order shorter than the particles
  // drops those it does not name (particles removed for leaving the domain).
  void permute(const std::vector<ParticleIndex>& order);

  void reserve(size_t n);

  // every per-particle array, the one list of them (for_each_array: permute, reserve, dem/memory_footprint.cpp)
  template <class Self, class F>
  static void each_array(Self& s, F& f) {
    f(s.position), f(s.velocity), f(s.angular_velocity), f(s.force), f(s.torque), f(s.rolling_bound), f(s.radius);
    f(s.mass);
    f(s.inv_mass), f(s.inv_inertia), f(s.material), f(s.id), f(s.body), f(s.clump);
  }
};

// The mass-weighted mean of a per-particle vector over the particles free to move (a held one, inv_mass 0, is not
// part of the sample): their centre of mass from the positions, their bulk velocity from the velocities. nullopt:
// none is free.
std::optional<Vec3> free_mass_mean(const Particles& p, const std::vector<Vec3>& field);

}  // namespace rollsim::dem
