#pragma once
// EDEM's standard rolling friction, tau = -mu_r F_n R w/|w| on each particle against its own rotation
// (dem/contact/contact_response.h), applied where the rotation is integrated: the contacts sum the bound
// B = sum mu_r F_n R on each particle (Particles::rolling_bound, a rigid clump's the sum of its members'), and a kick
// of h turns the spin by the other torques first, then takes up to B h against the rotation that leaves: a rotation
// is slowed by B h / I, stopped when that is more, never reversed; a particle at rest stays at rest under any torque
// below B. That is Coulomb's law for rolling with its sign at zero speed the whole interval [-1, 1] (a set-valued
// law, as a static friction), the form of the law the documented formula leaves open at w = 0.
// Why not per contact: each contact's torque capped at what stops the rotation by itself (I |w| / dt, blind to the
// other torques) lets a torque tau below the bound turn the particle on at tau dt / I forever: a round clod on a
// plate tilted below its rolling threshold crept on at 0.16 mm/s at dt = 1e-4 s, where EPSD's spring held it to
// 1e-14 m (tests/dem/rigid_clod_test.cpp), and a stacking fill crept on for seconds after its kinetic energy had
// fallen below the stop's threshold, then slumped (docs/calibration-results.md).
#include "dem/types.h"

namespace rollsim::dem {

// A spin after its kick, braked by an angular speed `brake_rad_s` = B h / I (>= 0): stopped if it is no faster,
// slowed by it otherwise.
inline Vec3 braked_spin(const Vec3& w, double brake_rad_s) {
  const double w2 = w.squaredNorm();
  if (!(w2 > brake_rad_s * brake_rad_s)) return Vec3::Zero();
  return w * (1.0 - brake_rad_s / std::sqrt(w2));
}

}  // namespace rollsim::dem
