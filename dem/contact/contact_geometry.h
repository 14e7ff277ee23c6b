#pragma once
// What one contact looks like to the law's parts: its geometry, the motion at the contact point, what the law
// gives back, and what a normal part (or the cohesion part that replaces its force, JKR) hands to the rest of the
// law (dem/contact/contact_response.h).
#include "dem/types.h"

namespace rollsim::dem {

struct ContactGeometry {
  Vec3 normal;           // unit, from j (or the wall) towards i
  double overlap;        // m, > 0 in contact
  double R_star;         // m, effective radius
  double m_star;         // kg, effective mass
  double arm_i;          // m, distance from i's centre to the contact point
  double arm_j;          // m, from j's centre (0 for a wall)
  // m, rolling resistance arms as the law's rolling convention reads them (dem/contact/contact_law.h), set by the caller:
  // edem: the contact point's distance from i's (j's) centre of mass, a clod's for a clod member; relative: the
  // sphere radii; liggghts: R* on both. A wall: radius_j = radius_i (it takes the reaction).
  double radius_i;
  double radius_j;
  bool j_is_wall = false;  // j is a wall: it takes the reaction of i's rolling torque, its own rotation is not opposed
  double inv_inertia_i;  // 1/(kg m^2) about i's centre
  double inv_inertia_j;  // 1/(kg m^2), 0 for a wall
  // EPSD rolling only: rolling inertia I_r = 1/(1/(I_i + m_i r_i^2) + 1/(I_j + m_j r_j^2)), kg m^2
  double rolling_inertia;
  // JKR cohesion only: surface energy gamma of this contact, J/m^2 (0: no adhesion, the Hertz law)
  double surface_energy_J_m2;
};

struct ContactKinematics {
  Vec3 relative_velocity;          // m/s, of i's contact point relative to j's
  Vec3 relative_angular_velocity;  // rad/s, w_i - w_j
  Vec3 angular_velocity_i;         // rad/s, w_i (EDEM's rolling friction opposes each particle's own rotation)
  Vec3 angular_velocity_j;         // rad/s, w_j (a wall's: not used by EDEM's form)
};

struct ContactResult {
  Vec3 force_on_i;              // N
  Vec3 torque_on_i;             // N m about i's centre
  Vec3 torque_on_j;             // N m about j's centre (a wall: the pure couple on it)
  double normal_force_elastic;  // N, Hertz, JKR or EEPA (negative: adhesive)
  // N m: EDEM's rolling resistance mu_r F_n R on i and on j (0 on a wall), the bound the kick applies against each
  // one's own rotation (Particles::rolling_bound, dem/rolling_brake.h); 0 under the other rolling laws
  double rolling_bound_i = 0.0, rolling_bound_j = 0.0;
};

// The normal part's answer for one contact in touch: the force and what damping, friction and rolling take from it.
struct NormalResponse {
  double contact_radius;            // a, m: the Mindlin spring's S_t = 8 G* a
  double fn_elastic;                // N, positive repulsive (negative: adhesive)
  double fn_friction_offset = 0.0;  // N, added to the normal force in the Coulomb and rolling limits (JKR, EEPA)
  double stiffness;                 // S_n = dF_n / d delta, N/m (the EPSD rolling spring's k_r = 2.25 S_n mu_r^2 R_r^2)
  // N/m, the stiffness the restitution damping takes, c_n = -2 sqrt(5/6) beta sqrt(S m*) (PairConstants::
  // damping_factor); a linear spring, whose damping for restitution e is -2 beta sqrt(k m*), gives S = 6/5 k
  double damping_stiffness;
  double tangential_damping_ratio;  // c_t / c_n = sqrt(S_t / S_n)
};

}  // namespace rollsim::dem
