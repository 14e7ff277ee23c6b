#pragma once
// Parallel bonds between the particles of a clod (Potyondy & Cundall 2004, as EDEM's "Hertz-Mindlin with
// Bonding" writes it; docs/contact-models.md). A bond is a cylinder of radius R_B joining two particles,
// A = pi R_B^2, J = pi R_B^4 / 2. It is created unstressed at the bond formation time and then integrates
//   dF_n = -v_n S_n A dt,  dF_t = -v_t S_t A dt,  dM_n = -w_n S_t J dt,  dM_t = -w_t S_n (J/2) dt
// with v, w the relative velocity (at the bond centre) and angular velocity of i with respect to j, split along
// and across the bond axis n (from j to i). It breaks, for good, when
//   sigma = -F_n / A + 2 |M_t| R_B / J > sigma_c   (F_n > 0 compressive: compression delays a bending break)
//   tau   = |F_t| / A + |M_n| R_B / J  > tau_c
// The ordinary contact law acts as well wherever the two spheres overlap, bonded or not.
//
// A ductile bond (BondProperties::break_plastic_displacement_m = d_p > 0) yields instead: over its strength, its
// stresses are brought back onto the strength (an elastic-perfectly-plastic spring, as Yade's cohesive-frictional
// contact with fragile = false caps its tension and shear, and a cohesive zone's plateau) and it breaks, for good,
// once the plastic displacement it has accumulated exceeds d_p. The tensile and bending parts of sigma are scaled
// by one factor onto sigma_c (compression is never capped), the shear and twisting parts of tau onto tau_c; what is
// taken off each is counted as the plastic displacement at the disc, |dF_n| / (S_n A) + R_B |dM_t| / (S_n J/2) +
// |dF_t| / (S_t A) + R_B |dM_n| / (S_t J) (rotations at the disc's rim). Unloaded, it springs back elastically from
// the capped state: the plastic stretch stays. Its plastic work until it breaks is about sigma_c A d_p in tension.
// d_p = 0 is EDEM's brittle bond, unchanged.
//
// Bonds hold particle indices; Simulation remaps them after every neighbour rebuild (remap()). Each bond writes
// its force into its own slot and each particle sums its bonds in a fixed order, so results do not depend on
// the number of threads.
#include <cstdint>
#include <vector>

#include "dem/array_set.h"
#include "dem/particles.h"
#include "dem/types.h"

namespace rollsim::dem {

struct Model;

struct BondList : ArraySet<BondList> {
  // structure: particle indices (current order) of each bond, i < j
  std::vector<ParticleIndex> i, j;
  // state carried across steps (quantities on i; j receives the opposite)
  std::vector<double> normal_force;  // N, along the axis, > 0 compressive
  std::vector<Vec3> shear_force;     // N, in the bond plane
  std::vector<double> twist_moment;  // N m, about the axis
  std::vector<Vec3> bending_moment;  // N m, in the bond plane
  // the plastic displacement a ductile bond has accumulated (m; 0 for a brittle one), see above
  std::vector<double> plastic_displacement_m;
  // fixed at formation: the overburden stress rho_bulk |g| depth at the bond's depth (confinement, dem/contact/bond_strength.h)
  std::vector<double> overburden_stress_Pa;
  // per-step results
  std::vector<Vec3> force_on_i;   // N
  std::vector<Vec3> torque_on_i;  // N m
  std::vector<Vec3> torque_on_j;  // N m
  std::vector<std::uint8_t> broken_now;  // 1: broke in the last evaluation (removed at the end of it)
  // per-particle index: the bonds of particle p are entries [row_start[p], row_start[p+1]) of entry_bond,
  // entry_sign +1 where p is i, -1 where p is j; in increasing bond order (fixed summation order)
  std::vector<std::int32_t> row_start;
  std::vector<std::int32_t> entry_bond;
  std::vector<std::int8_t> entry_sign;

  bool formed = false;             // bonds have been created (at the formation time, or read back)
  std::int64_t broken_last = 0;    // bonds broken in the last step
  std::int64_t broken_total = 0;   // since formation

  size_t size() const { return i.size(); }
  bool empty() const { return i.empty(); }

  // Appends an unstressed bond between particle indices a and b (any order), formed under the given overburden.
  void add(ParticleIndex a, ParticleIndex b, double overburden_stress_Pa = 0.0);
  // Rebuilds the per-particle index for n particles (after adding, removing or remapping bonds).
  void index(size_t particle_count);
  // Follows a particle permutation (new k <- old order[k]) of old_count particles; a bond whose end the order
  // drops (a particle removed for leaving the domain) is dropped too. The bonds are then sorted by their ends
  // (sort_by_particles), so their order follows the particles' (cell) order.
  void remap(const std::vector<ParticleIndex>& order, size_t old_count);
  // Sorts the bonds by (i, j), every per-bond array with them, for particle_count particles (not re-indexed).
  void sort_by_particles(size_t particle_count);
  // Every per-bond array gathered by order (bond indices; shorter than size() drops the others; not re-indexed).
  void reorder(const std::vector<std::int32_t>& order);
  // Removes the bonds marked broken_now, keeping the order of the others; re-indexes unless told not to.
  void remove_broken(size_t particle_count, bool reindex = true);
  // every per-bond array (not the per-particle index), the one list of them (for_each_array: reorder, index,
  // dem/memory_footprint.cpp)
  template <class Self, class F>
  static void each_array(Self& s, F& f) {
    f(s.i), f(s.j), f(s.normal_force), f(s.shear_force), f(s.twist_moment), f(s.bending_moment);
    f(s.plastic_displacement_m), f(s.overburden_stress_Pa), f(s.force_on_i), f(s.torque_on_i), f(s.torque_on_j);
    f(s.broken_now);
  }
};

// Creates the bonds: every pair of particles of one body (Particles::body >= 0) with bond properties for their
// materials whose contact spheres overlap, |x_i - x_j| < f (r_i + r_j), f = law.bond_contact_radius_factor.
// Each bond records the overburden stress at its centre's depth below the top of the particles (the highest
// x.up + r, up = -g/|g|), for the confinement effect of its pair (0 where the pair has none).
// Deterministic (sorted by particle index). Returns the number of bonds created.
std::int64_t form_bonds(const Model& model, const Particles& particles, BondList& bonds);

// Adds the bond forces and torques to particles.force / torque. With `advance` the bonds integrate one step
// (dt = model.time_step_s) and those over their strength break (counted in broken_last, removed); without,
// the forces of the current bond state are added and nothing changes (a force refresh without a step).
// The strengths are the pair's (moisture applied), plus confinement, times the rate factor (dem/contact/bond_strength.h).
void add_bond_forces(const Model& model, Particles& particles, BondList& bonds, bool advance);

// Bond b by the scalar law: its forces into force_on_i, torque_on_i and torque_on_j, and with dt > 0 one step of its
// state; a brittle bond over its strength, or a ductile one past its plastic displacement, is marked broken_now
// (forces zero) and true returned; a ductile one over its strength is brought back onto it (its plastic
// displacement grows). add_bond_forces evaluates the bonds in SIMD batches (dem/contact/bond_batch.h) and takes
// this for a bond spinning faster than the batch's series reaches and for a ductile bond over its strength; it is
// also the batch's reference in the tests. dt: s.
bool evaluate_bond(const Model& model, const Particles& particles, BondList& bonds, size_t b, double dt);

// Stress measures of one bond, for tests and output: sigma = -F_n/A + 2|M_t|R_B/J, tau = |F_t|/A + |M_n|R_B/J.
struct BondStress {
  double normal_Pa;
  double shear_Pa;
};
BondStress bond_stress(double radius_m, double normal_force, const Vec3& shear_force, double twist_moment,
                       const Vec3& bending_moment);

// Fragments: connected components of particles of body >= 0 through intact bonds (a particle of a body with no
// intact bond is a fragment of one). Returns the fragment label of each particle (-1 for free particles) and
// sets fragment_sizes (particle counts), largest first.
std::vector<std::int32_t> bonded_fragments(const Particles& particles, const BondList& bonds,
                                           std::vector<std::int64_t>& fragment_sizes);

}  // namespace rollsim::dem
