#pragma once
// Rigid multi-sphere clumps ("rigid clods"): spheres that move as one rigid body with its own mass, inertia
// tensor and orientation. The member spheres take part in contacts as ordinary particles (two members of one
// clump never form a pair); the clump sums their forces and torques about its centre of mass and integrates
//   translation: velocity Verlet (kick-drift-kick), as the spheres;
//   rotation:    the angular momentum L (world frame) is kicked by the torque, and the free rotation in between is
//                the NO_SQUISH splitting of Miller et al. (J. Chem. Phys. 116, 8649, 2002): exact rotations about
//                the principal axes, 1(dt/2) 2(dt/2) 3(dt) 2(dt/2) 1(dt/2). It is symplectic and time-reversible,
//                keeps |L| exact without torque and the kinetic energy without drift, and the orientation stays a
//                unit quaternion.
// Members are then placed at x = X + R d and given v = V + w x (R d) and the clump's angular velocity w.
//
// Mass properties are the sum over the member spheres (each a solid sphere of its own mass, parallel-axis
// shifted): exact for spheres that do not overlap, and settled packings overlap by a few parts in a thousand of
// a radius. Clumps hold particle indices; Simulation remaps them after every neighbour rebuild (remap()).
#include <cstdint>
#include <vector>

#include "dem/particles.h"
#include "dem/types.h"

namespace rollsim::dem {

// Mass, centre of mass and inertia of a set of solid spheres of one density.
struct SphereSetMassProperties {
  double mass_kg = 0.0;
  Vec3 centre_of_mass_m = Vec3::Zero();
  Mat3 inertia_kg_m2 = Mat3::Zero();  // about the centre of mass, in the input frame
  Vec3 principal_moments = Vec3::Zero();  // ascending, kg m^2
  Mat3 principal_axes = Mat3::Identity();  // columns: the principal axes (a proper rotation, det +1)
};
SphereSetMassProperties sphere_set_mass_properties(const std::vector<Vec3>& centres, const std::vector<double>& radii,
                                                   const std::vector<double>& masses);

struct ClumpList {
  // per clump
  std::vector<double> mass;                // kg
  std::vector<Vec3> principal_inertia;     // kg m^2, body frame (the principal axes)
  std::vector<Vec3> position;              // m, centre of mass, world frame
  std::vector<Quat> orientation;           // body to world
  std::vector<Vec3> velocity;              // m/s, of the centre of mass
  std::vector<Vec3> angular_momentum;      // N m s, about the centre of mass, world frame
  std::vector<Vec3> force;                 // N, total on the clump at the last force evaluation
  std::vector<Vec3> torque;                // N m, about the centre of mass, world frame
  // N m: EDEM's rolling resistance on the clump, its members' Particles::rolling_bound summed (dem/rolling_brake.h)
  std::vector<double> rolling_bound;
  std::vector<std::int32_t> body;          // the members' Particles::body
  // members, clump c has [member_start[c], member_start[c+1])
  std::vector<std::int32_t> member_start{0};
  std::vector<ParticleIndex> member;       // particle index (current order)
  std::vector<Vec3> member_offset;         // m, body frame, from the centre of mass

  size_t size() const { return mass.size(); }
  bool empty() const { return mass.empty(); }

  // Makes the given particles one rigid clump at rest (their velocities are replaced by the clump's: zero).
  // The body frame is the principal frame; members get Particles::clump, the clump's inverse mass and the
  // inverse of its smallest principal moment (what the contact law reads for them). Returns the clump index.
  std::int32_t make(Particles& particles, const std::vector<ParticleIndex>& members);

  // Angular velocity w = R I^-1 R^T L of clump c, world frame.
  Vec3 angular_velocity(size_t c) const;
  // Kinetic energy of clump c, 1/2 M V^2 + 1/2 L . w.
  double kinetic_energy(size_t c) const;

  // Follows a particle permutation (new k <- old order[k]) of particles that numbered old_count before it. An order
  // shorter than old_count removed particles: a clump whose members are gone (a rebuild removes whole clumps) is
  // dropped, and the members left (already permuted in `particles`) get their clump's new index.
  void remap(const std::vector<ParticleIndex>& order, size_t old_count, Particles& particles);
};

// Opening half kick and drift of every clump, then its members' positions, velocities and angular velocities.
// Returns the largest squared distance of a member from its reference position (the neighbour list's build
// position; +infinity if reference is not one per particle), m^2.
double clump_kick_drift(ClumpList& clumps, Particles& particles, double dt, const std::vector<Vec3>& reference);

// Sums the members' forces and torques (Particles::force/torque, after the force stage) into each clump's force
// and torque about its centre of mass, in member order.
void gather_clump_forces(ClumpList& clumps, const Particles& particles);

// Closing half kick of every clump (after gather_clump_forces), and its members' velocities.
void clump_kick(ClumpList& clumps, Particles& particles, double dt);

}  // namespace rollsim::dem
