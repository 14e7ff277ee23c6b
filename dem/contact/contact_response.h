#pragma once
// The contact law evaluated for one contact: the parts of ContactLaw in their slots, applied in order
// normal (+ cohesion) -> damping -> tangential -> rolling. Used unchanged for particle-particle and
// particle-wall contacts (a wall is R_j = m_j = infinity). The parts are template parameters, so each
// combination in use is compiled into its own loop without branches or dead work (see dispatch_contact_law).
#include <cmath>
#include <type_traits>

#include "dem/contact/contact_geometry.h"
#include "dem/contact/contact_history.h"
#include "dem/contact/contact_law.h"
#include "dem/contact/parts/part_list.h"
#include "dem/interaction_table.h"
#include "dem/types.h"

namespace rollsim::dem {

// The law's parts as compile-time values.
template <DampingPart D, TangentialPart T, RollingPart R, CohesionPart C = CohesionPart::None,
          NormalPart N = NormalPart::Hertz>
struct StaticLaw {
  static constexpr NormalPart normal = N;
  static constexpr DampingPart damping = D;
  static constexpr TangentialPart tangential = T;
  static constexpr RollingPart rolling = R;
  static constexpr CohesionPart cohesion = C;
};

// Calls f(StaticLaw<...>{}) for the law's parts (one instantiation per combination that validate() lets through:
// JKR only beside Hertz, whose force it replaces; every normal part of parts/part_list.h with cohesion 'none').
template <class F>
decltype(auto) dispatch_contact_law(const ContactLaw& law, F&& f) {
  auto with_rolling = [&](auto d, auto t, auto c, auto nrm) -> decltype(auto) {
    constexpr DampingPart D = decltype(d)::value;
    constexpr TangentialPart T = decltype(t)::value;
    constexpr CohesionPart C = decltype(c)::value;
    constexpr NormalPart N = decltype(nrm)::value;
    switch (law.rolling) {
      case RollingPart::ConstantDirectionalTorque:
        return f(StaticLaw<D, T, RollingPart::ConstantDirectionalTorque, C, N>{});
      case RollingPart::ElasticPlasticSpringDashpot:
        return f(StaticLaw<D, T, RollingPart::ElasticPlasticSpringDashpot, C, N>{});
      case RollingPart::None:
      default:
        return f(StaticLaw<D, T, RollingPart::None, C, N>{});
    }
  };
  auto with_tangential = [&](auto d, auto c, auto nrm) -> decltype(auto) {
    if (law.tangential == TangentialPart::MindlinNoSlip)
      return with_rolling(d, std::integral_constant<TangentialPart, TangentialPart::MindlinNoSlip>{}, c, nrm);
    return with_rolling(d, std::integral_constant<TangentialPart, TangentialPart::None>{}, c, nrm);
  };
  auto with_damping = [&](auto c, auto nrm) -> decltype(auto) {
    if (law.damping == DampingPart::HertzRestitution)
      return with_tangential(std::integral_constant<DampingPart, DampingPart::HertzRestitution>{}, c, nrm);
    return with_tangential(std::integral_constant<DampingPart, DampingPart::None>{}, c, nrm);
  };
  using Hertz = std::integral_constant<NormalPart, NormalPart::Hertz>;
  if (law.cohesion == CohesionPart::Jkr) return with_damping(std::integral_constant<CohesionPart, CohesionPart::Jkr>{}, Hertz{});
  return with_normal_part(law.normal, [&](auto nrm) -> decltype(auto) {
    return with_damping(std::integral_constant<CohesionPart, CohesionPart::None>{}, nrm);
  });
}

// was_touching: the contact existed at the previous step (its history is valid).
template <class Law>
[[gnu::always_inline]] inline ContactResult evaluate_contact(const ContactLaw& law, const PairConstants& c,
                                                             const ContactGeometry& g, const ContactKinematics& k,
                                                             ContactHistory& h, bool was_touching, double dt) {
  const Vec3& n = g.normal;

  // normal: the normal part's force (parts/: Hertz, EEPA, Hooke), or JKR's where the cohesion part replaces Hertz's;
  // damping and the tangential spring take its stiffness and contact radius (for Hertz S_n = 2 E* a, S_t = 8 G* a)
  using Normal = NormalPartType<Law::normal>;
  NormalResponse nr;
  if constexpr (Law::cohesion == CohesionPart::Jkr)
    nr = JkrCohesion::respond(law.jkr_convention, c, g);
  else
    nr = Normal::respond(c, g, h, was_touching);
  const double contact_radius = nr.contact_radius;  // a, m
  const double fn_elastic = nr.fn_elastic;          // N
  // the normal forces the Coulomb and rolling limits use: the total and the elastic one (+ 2 F_pull-off for JKR,
  // + |f0 - k_adh delta^x| for EEPA)
  auto with_offset = [&](double f) {
    if constexpr (Law::cohesion == CohesionPart::Jkr || Normal::kFrictionOffset) return f + nr.fn_friction_offset;
    return f;
  };
  const double vn = k.relative_velocity.dot(n);  // m/s, < 0 approaching
  double fn = fn_elastic;
  double damping_n = 0.0;  // N s/m
  if constexpr (Law::damping == DampingPart::HertzRestitution) {
    // c_n = -2 sqrt(5/6) beta sqrt(S_n m*)
    damping_n = c.damping_factor * std::sqrt(nr.damping_stiffness * g.m_star);
    fn -= damping_n * vn;
  }
  Vec3 force = fn * n;

  // tangential: Mindlin no-slip spring with history, Coulomb limit on the total normal force (+ 2 F_pull-off
  // with JKR)
  Vec3 torque_i = Vec3::Zero(), torque_j = Vec3::Zero();
  [[maybe_unused]] double rolling_bound_i = 0.0, rolling_bound_j = 0.0;  // N m, EDEM's rolling resistance
  if constexpr (Law::tangential == TangentialPart::MindlinNoSlip) {
    const Vec3 vt = k.relative_velocity - vn * n;
    Vec3 s = h.tangential_displacement;
    if (was_touching) {
      // keep the spring in the current tangent plane (the contact frame rotates), length preserved
      const double len2 = s.squaredNorm();
      s -= n * n.dot(s);
      const double new2 = s.squaredNorm();
      if (new2 > 0.0 && new2 != len2) s *= std::sqrt(len2 / new2);
    } else {
      s.setZero();
    }
    s += vt * dt;
    const double St = 8.0 * c.G_star * contact_radius;  // N/m
    Vec3 ft = -St * s;
    const double limit = c.friction_static * std::abs(with_offset(fn));
    const double ft2 = ft.squaredNorm();
    if (ft2 > limit * limit) {
      // sliding: the spring sits at the Coulomb limit (damping off while sliding, as LIGGGHTS does)
      ft *= limit / std::sqrt(ft2);
      s = -ft / St;
    } else if constexpr (Law::damping == DampingPart::HertzRestitution) {
      ft -= (damping_n * nr.tangential_damping_ratio) * vt;  // c_t = c_n sqrt(S_t / S_n)
    }
    h.tangential_displacement = s;
    force += ft;
    // contact point at -arm_i n from i, +arm_j n from j
    const Vec3 nxft = n.cross(ft);
    torque_i = -g.arm_i * nxft;
    torque_j = -g.arm_j * nxft;
  }

  // rolling resistance
  if constexpr (Law::rolling == RollingPart::ConstantDirectionalTorque) {
    if (law.rolling_convention == RollingConvention::Edem) {
      // EDEM's standard rolling friction: tau = -mu_r F_n R w/|w| on each particle against its own rotation. Its
      // bound mu_r F_n R goes to the kick (dem/rolling_brake.h), which stops a rotation without reversing it and
      // holds a particle at rest below it; a wall takes no reaction couple (EDEM's default: the rolling friction's
      // torque is left out of the geometry's)
      const double fn_rolling = with_offset(fn_elastic);
      if (c.friction_rolling > 0.0 && fn_rolling > 0.0) {
        rolling_bound_i = c.friction_rolling * fn_rolling * g.radius_i;
        if (!g.j_is_wall) rolling_bound_j = c.friction_rolling * fn_rolling * g.radius_j;
      }
    } else if (const Vec3 wr = law.rolling_convention == RollingConvention::Liggghts
                                   ? Vec3(k.relative_angular_velocity - n * n.dot(k.relative_angular_velocity))
                                   : k.relative_angular_velocity;
               c.friction_rolling > 0.0 && wr.squaredNorm() > 0.0) {
      // against the relative rotation (LIGGGHTS: its twisting part removed), capped at what stops it in this step
      const double w2 = wr.squaredNorm();
      const double wmag = std::sqrt(w2);
      const double fn_rolling = with_offset(fn_elastic);
      double Ti = c.friction_rolling * fn_rolling * g.radius_i;  // N m on i
      double Tj = c.friction_rolling * fn_rolling * g.radius_j;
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
  } else if constexpr (Law::rolling == RollingPart::ElasticPlasticSpringDashpot) {
    if (c.friction_rolling > 0.0) {
      const Vec3& wr = k.relative_angular_velocity;
      const Vec3 w_roll = wr - n * n.dot(wr);  // twisting excluded
      Vec3 m = was_touching ? Vec3(h.rolling_torque - n * n.dot(h.rolling_torque)) : Vec3::Zero();
      // rolling radius R_r = R_i R_j / (R_i + R_j) of the arms the caller set (spheres: R*; a clod member: its
      // clod's centre of mass distance from the contact; a wall: R_i)
      const double Rr = g.j_is_wall ? g.radius_i : g.radius_i * g.radius_j / (g.radius_i + g.radius_j);
      const double Sn = nr.stiffness;
      const double kr = 2.25 * Sn * c.friction_rolling * c.friction_rolling * Rr * Rr;  // N m/rad
      m -= kr * w_roll * dt;
      const double m_max = c.friction_rolling * Rr * with_offset(fn_elastic);
      const double m2 = m.squaredNorm();
      Vec3 m_total = m;
      if (m2 > m_max * m_max) {
        m *= m_max / std::sqrt(m2);  // fully mobilised: plastic, no damping
        m_total = m;
      } else {
        const double Cr = law.rolling_damping_ratio * 2.0 * std::sqrt(g.rolling_inertia * kr);
        m_total = m - Cr * w_roll;
      }
      h.rolling_torque = m;
      torque_i += m_total;
      torque_j -= m_total;
    }
  }
  return {force, torque_i, torque_j, fn_elastic, rolling_bound_i, rolling_bound_j};
}

}  // namespace rollsim::dem
