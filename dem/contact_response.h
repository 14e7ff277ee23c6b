#pragma once
// The contact law evaluated for one contact: the parts of ContactLaw in their slots, applied in order
// normal -> damping -> tangential -> rolling. Used unchanged for particle-particle and particle-wall
// contacts (a wall is R_j = m_j = infinity). Inline because it runs once per contact per step.
#include <cmath>

#include "dem/contact_history.h"
#include "dem/contact_kernels.h"
#include "dem/contact_law.h"
#include "dem/interaction_table.h"
#include "dem/types.h"

namespace rollsim::dem {

struct ContactGeometry {
  Vec3 normal;               // unit, from j (or the wall) towards i
  double overlap;            // m, > 0 in contact
  double R_star;             // m, effective radius
  double m_star;             // kg, effective mass
  double arm_i;              // m, distance from i's centre to the contact point
  double arm_j;              // m, from j's centre (0 for a wall)
  double radius_i, radius_j; // m, for rolling resistance (radius_j unused for walls)
  double inv_inertia_i;      // 1/(kg m^2), about i's centre
  double inv_inertia_j;      // 1/(kg m^2), 0 for a wall
  double inertia_i_eff;      // kg m^2, I_i + m_i r_i^2 (EPSD rolling inertia)
  double inertia_j_eff;      // kg m^2, infinity for a wall
  bool wall;                 // j is a wall
};

struct ContactKinematics {
  Vec3 relative_velocity;          // m/s, of i's contact point relative to j's
  Vec3 relative_angular_velocity;  // rad/s, w_i - w_j
};

struct ContactResult {
  Vec3 force_on_i;   // N
  Vec3 torque_on_i;  // N m about i's centre
  Vec3 torque_on_j;  // N m about j's centre (walls: unused)
  double normal_force_elastic;  // N
};

inline ContactResult evaluate_contact(const ContactLaw& law, const PairConstants& c, const ContactGeometry& g,
                                      const ContactKinematics& k, ContactHistory& h, double dt) {
  const Vec3& n = g.normal;
  const bool was_touching = h.touching();
  h.flags |= ContactHistory::kTouching;

  // normal: Hertz
  const double sqrt_Rd = std::sqrt(g.R_star * g.overlap);
  const double fn_elastic = 4.0 / 3.0 * c.E_star * sqrt_Rd * g.overlap;  // N
  const double vn = k.relative_velocity.dot(n);                            // m/s, < 0 approaching
  double fn = fn_elastic;
  const bool damped = law.damping == DampingPart::HertzRestitution && c.beta != 0.0;
  if (damped) {
    const double Sn = 2.0 * c.E_star * sqrt_Rd;
    fn -= kernels::viscous_damping_coefficient(c.beta, Sn, g.m_star) * vn;
  }
  Vec3 force = fn * n;

  // tangential: Mindlin no-slip spring with history, Coulomb limit on the total normal force
  Vec3 torque_i = Vec3::Zero(), torque_j = Vec3::Zero();
  if (law.tangential == TangentialPart::MindlinNoSlip) {
    const Vec3 vt = k.relative_velocity - vn * n;
    Vec3 s = h.tangential_displacement;
    if (was_touching) {
      // keep the spring in the current tangent plane (the contact frame rotates), length preserved
      const double len2 = s.squaredNorm();
      s -= n * n.dot(s);
      const double new2 = s.squaredNorm();
      if (new2 > 0.0) s *= std::sqrt(len2 / new2);
    } else {
      s.setZero();
    }
    s += vt * dt;
    const double St = 8.0 * c.G_star * sqrt_Rd;
    Vec3 ft = -St * s;
    const double limit = c.friction_static * std::abs(fn);
    const double ft2 = ft.squaredNorm();
    if (ft2 > limit * limit) {
      // sliding: the spring sits at the Coulomb limit (damping off while sliding, as LIGGGHTS does)
      ft *= limit / std::sqrt(ft2);
      s = -ft / St;
    } else if (damped) {
      ft -= kernels::viscous_damping_coefficient(c.beta, St, g.m_star) * vt;
    }
    h.tangential_displacement = s;
    force += ft;
    // contact point at -arm_i n from i, +arm_j n from j
    const Vec3 nxft = n.cross(ft);
    torque_i = -g.arm_i * nxft;
    torque_j = -g.arm_j * nxft;
  }

  // rolling resistance
  const Vec3& wr = k.relative_angular_velocity;
  if (law.rolling == RollingPart::ConstantDirectionalTorque && c.friction_rolling > 0.0) {
    const double wmag = wr.norm();
    if (wmag > 0.0) {
      double Ti = c.friction_rolling * fn_elastic * g.radius_i;  // N m on i
      // a wall takes the reaction couple of i's resistance
      double Tj = c.friction_rolling * fn_elastic * (g.wall ? g.radius_i : g.radius_j);
      // A constant torque would reverse a nearly stopped rotation within one step and then chatter;
      // cap it at what stops the relative rotation in this step (no effect while rolling).
      const double stop_rate = (Ti * g.inv_inertia_i + Tj * g.inv_inertia_j) * dt;  // rad/s
      if (stop_rate > wmag) {
        Ti *= wmag / stop_rate;
        Tj *= wmag / stop_rate;
      }
      const Vec3 dir = wr / wmag;
      torque_i -= Ti * dir;
      torque_j += Tj * dir;
    }
  } else if (law.rolling == RollingPart::ElasticPlasticSpringDashpot && c.friction_rolling > 0.0) {
    const Vec3 w_roll = wr - n * n.dot(wr);  // twisting excluded
    Vec3 m = was_touching ? Vec3(h.rolling_torque - n * n.dot(h.rolling_torque)) : Vec3::Zero();
    const double Sn = 2.0 * c.E_star * sqrt_Rd;
    const double kr = 2.25 * Sn * c.friction_rolling * c.friction_rolling * g.R_star * g.R_star;  // N m/rad
    m -= kr * w_roll * dt;
    const double m_max = c.friction_rolling * g.R_star * fn_elastic;
    const double m2 = m.squaredNorm();
    Vec3 m_total = m;
    if (m2 > m_max * m_max) {
      m *= m_max / std::sqrt(m2);  // fully mobilised: plastic, no damping
      m_total = m;
    } else {
      const double I_r = g.wall ? g.inertia_i_eff : 1.0 / (1.0 / g.inertia_i_eff + 1.0 / g.inertia_j_eff);
      const double Cr = law.rolling_damping_ratio * 2.0 * std::sqrt(I_r * kr);
      m_total = m - Cr * w_roll;
    }
    h.rolling_torque = m;
    torque_i += m_total;
    torque_j -= m_total;
  }
  return {force, torque_i, torque_j, fn_elastic};
}

}  // namespace rollsim::dem
