#pragma once
// Cohesion part 'jkr': JKR adhesion from the pair's surface energy (EDEM's Hertz-Mindlin with JKR; kernels and
// closed forms in dem/contact/jkr.h). It replaces the Hertz normal force of a contact whose pair has a surface
// energy, and it owns the rules that say when such a contact exists: where two surfaces start to attract, how far
// apart a made contact holds, and how far the neighbour search and the wall search must reach for it.
#include <array>
#include <cmath>
#include <numbers>

#include "dem/contact/contact_geometry.h"
#include "dem/contact/jkr.h"
#include "dem/contact/part_descriptor.h"
#include "dem/contact/parts/hertz_normal.h"
#include "dem/interaction_table.h"

namespace rollsim::dem {

// How the JKR part makes contact and limits friction (docs/contact-models.md, "JKR next to EDEM"):
//   Edem        EDEM's Hertz-Mindlin with JKR: one force curve for approach and separation, so two surfaces
//               attract from the gap delta_c on (before they touch), and the Coulomb and rolling limits take the
//               repulsive part of the JKR force, 4 E* a^3 / (3 R*)
//   Hysteretic  contact made at delta = 0 and held down to delta_c (JKR's loading/unloading hysteresis), limits on
//               |F + 2 F_pull-off| (Thornton & Yin 1991, as LAMMPS granular; rollsim before EDEM's form was followed)
enum class JkrConvention { Edem, Hysteretic };

struct JkrCohesion {
  static constexpr std::array<PairKeyInfo, 1> kPairKeys{
      {{"surface_energy_J_m2", "gamma, J/m^2 (0: the Hertz law for this pair); scaled by the pair's moisture",
        /*generic=*/false}}};
  // written once, here: the parts a JKR force cannot stand beside
  static constexpr std::array<PartConflict, 2> kConflicts{
      {{ContactSlot::Normal, "eepa", "has its own adhesive branch (interactions[].eepa)"},
       {ContactSlot::Normal, "hooke", "is a linear spring, and JKR's force, Hertz's with adhesion, would replace it"}}};
  static constexpr PartDescriptor descriptor{
      ContactSlot::Cohesion, "jkr", 1,
      "JKR adhesion from the pair surface energy (EDEM Hertz-Mindlin with JKR); contacts survive to delta_c < 0",
      {}, kPairKeys, kConflicts};

  // The normal response of a contact with surface energy gamma (0: Hertz's).
  [[gnu::always_inline]] static NormalResponse respond(JkrConvention convention, const PairConstants& c,
                                                       const ContactGeometry& g) {
    const double gamma = g.surface_energy_J_m2;
    if (!(gamma > 0.0)) return HertzNormal::respond(c, g);
    const double a = kernels::jkr_contact_radius(c.E_star, g.R_star, gamma, g.overlap);
    NormalResponse r = HertzNormal::with_hertz_springs(c, a, kernels::jkr_force(c.E_star, g.R_star, gamma, a));
    if (convention == JkrConvention::Edem) {
      // EDEM: the Coulomb and rolling limits take the repulsive part of the JKR force, 4 E* a^3 / (3 R*); at zero
      // load it is 4 F_pull-off, twice the 2 F_pull-off of the hysteretic form's |F + 2 F_pull-off|
      r.fn_friction_offset = kernels::jkr_repulsive_force(c.E_star, g.R_star, a) - r.fn_elastic;
    } else {
      // Thornton & Yin (1991), as LAMMPS granular does: |F_n + 2 F_pull-off| >= F_pull-off > 0 on the stable
      // branch, so an adhesive contact resists sliding and rolling even at zero or tensile load
      r.fn_friction_offset = 2.0 * kernels::jkr_pull_off_force(g.R_star, gamma);
    }
    return r;
  }

  // Whether a made contact may exist apart (negative overlap): hysteretic, only once made; EDEM, always.
  static bool may_hold_apart(JkrConvention convention, bool was_touching) {
    return was_touching || convention == JkrConvention::Edem;
  }
  // Two spheres apart, dist^2 = dist2 >= (r_i + r_j)^2 = radius_sum^2, allowed to hold apart: whether their gap
  // dist - (r_i + r_j) is within -delta_c = 3 a_c^2 / R*, i.e. (both sides positive) gap^3 < 27 a_c^6 / R*^3 =
  // 27 (pi gamma / (4 E*))^2 R*: no cube root for the many listed pairs that are only near, and no square root
  // for those without surface energy (the spheres of one clod).
  static bool within_reach(const PairConstants& c, double gamma, double R_star, double dist2, double radius_sum) {
    if (!(gamma > 0.0)) return false;
    const double gap = std::sqrt(dist2) - radius_sum;
    const double k = std::numbers::pi * gamma / (4.0 * c.E_star);
    return gap * gap * gap < 27.0 * k * k * R_star;
  }
  // delta_c (<= 0) of a sphere of radius r against a wall: the wall search reaches r - delta_c from its centre, m
  static double wall_break_overlap(const PairConstants& c, double r, double gamma) {
    return gamma > 0.0 ? kernels::jkr_critical_overlap(c.E_star, r, gamma) : 0.0;
  }
  // A wall point at this overlap is a contact: touching, or within delta_c and allowed to hold apart.
  static bool wall_contact_exists(JkrConvention convention, double gamma, double overlap, double break_overlap,
                                  bool was_touching) {
    return overlap > 0.0 || (may_hold_apart(convention, was_touching) && gamma > 0.0 && overlap > break_overlap);
  }
  // How much farther than touching the neighbour search must reach for the largest sphere, m
  static double range_extra_m(const PairConstants& c, double r_max) {
    return c.surface_energy_J_m2 > 0.0 && c.E_star > 0.0
               ? -kernels::jkr_critical_overlap(c.E_star, r_max, c.surface_energy_J_m2)
               : 0.0;
  }
  // The normal potential at contact radius a (the stable branch, measured from the break), J
  static double elastic_energy(const PairConstants& c, double R_star, double gamma, double a) {
    return kernels::jkr_elastic_energy(c.E_star, R_star, gamma, a);
  }
  static double contact_radius(const PairConstants& c, double R_star, double gamma, double overlap) {
    return kernels::jkr_contact_radius(c.E_star, R_star, gamma, overlap);
  }
};

}  // namespace rollsim::dem
