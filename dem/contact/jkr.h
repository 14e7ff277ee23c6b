#pragma once
// JKR adhesion (Johnson, Kendall & Roberts 1971) in the form EDEM's "Hertz-Mindlin with JKR" writes it,
// as small stateless functions (docs/contact-models.md):
//   F     = -4 sqrt(pi gamma E*) a^(3/2) + 4 E* a^3 / (3 R*)        (positive: repulsive)
//   delta = a^2 / R* - sqrt(4 pi gamma a / E*)
// gamma is the surface energy input (J/m^2); with these two formulas the work of adhesion is w = 2 gamma.
// Derived closed forms (each tested): zero-load overlap delta_0 = a_0^2 / (3 R*) with a_0^3 = 9 pi gamma R*^2 / E*;
// load-controlled pull-off force -3 pi gamma R* (at a^3 = a_0^3 / 4); displacement-controlled break at
// delta_c = -3 a_c^2 / R*, a_c^3 = pi gamma R*^2 / (4 E*), where the force is -(5/3) pi gamma R*.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace rollsim::dem::kernels {

// Cube root of a positive, finite x to within 3 epsilon of std::cbrt (relative), without its frexp / ldexp: the
// exponent divided by 3 in the bits (5 % off at most), then three Halley steps y <- y (y^3 + 2x) / (2y^3 + x),
// each cubing the relative error (5e-2, 1e-4, 1e-12, rounding). The JKR contact radius takes one per contact
// and step; std::cbrt was 6 % of the stacking box's step, this is about a third of it.
// The guess divides only the high word (sign, exponent, 20 bits of mantissa) by 3, as a multiply and a shift
// (exact for any 32-bit value): a 64-bit integer division has no SIMD instruction and kept the batched JKR lanes
// (dem/contact/hertz_mindlin_batch.h) from vectorising; the low word's share of the guess is 2^-20 of it.
[[gnu::always_inline]] inline double positive_cbrt(double x) {
  const std::uint64_t hi = std::bit_cast<std::uint64_t>(x) >> 32;
  const std::uint64_t guess_hi = ((hi * 0xAAAAAAABull) >> 33) + 0x2A9F7893ull;  // hi / 3 + the magic's high word
  double y = std::bit_cast<double>((guess_hi << 32) | 0x782DA1CEull);  // the magic's low word below it
  // written out, not a loop: a loop inside the batch's lane loop keeps it from vectorising
  auto halley = [x](double z) {
    const double z3 = z * z * z;
    return z * ((z3 + 2.0 * x) / (2.0 * z3 + x));
  };
  return halley(halley(halley(y)));
}

// The repulsive (Hertzian) part of the JKR force at contact radius a, 4 E* a^3 / (3 R*): EDEM's normal force for the
// Coulomb and rolling limits of a JKR contact   [N]
inline double jkr_repulsive_force(double E_star, double R_star, double a) {
  return 4.0 * E_star * a * a * a / (3.0 * R_star);
}

// JKR normal force at contact radius a   [N]
inline double jkr_force(double E_star, double R_star, double gamma, double a) {
  return -4.0 * std::sqrt(std::numbers::pi * gamma * E_star) * a * std::sqrt(a) + jkr_repulsive_force(E_star, R_star, a);
}

// Overlap at contact radius a   [m]
inline double jkr_overlap(double E_star, double R_star, double gamma, double a) {
  return a * a / R_star - std::sqrt(4.0 * std::numbers::pi * gamma * a / E_star);
}

// Contact radius where d delta / d a = 0: the end of the stable branch, a_c^3 = pi gamma R*^2 / (4 E*)   [m]
// (positive_cbrt: the force loop asks for it at every listed pair within reach and every step, EDEM's form
// attracting from delta_c on approach; std::cbrt there was 7.5 % of the stacking box's step, with its scalbn)
inline double jkr_critical_contact_radius(double E_star, double R_star, double gamma) {
  return positive_cbrt(std::numbers::pi * gamma * R_star * R_star / (4.0 * E_star));
}

// The negative overlap at which a contact breaks, delta_c = -3 a_c^2 / R* (0 without adhesion)   [m]
inline double jkr_critical_overlap(double E_star, double R_star, double gamma) {
  const double ac = jkr_critical_contact_radius(E_star, R_star, gamma);
  return -3.0 * ac * ac / R_star;
}

// Load-controlled pull-off force magnitude 3 pi gamma R* (the minimum of F on the stable branch)   [N]
inline double jkr_pull_off_force(double R_star, double gamma) { return 3.0 * std::numbers::pi * gamma * R_star; }

// Potential of a JKR contact at contact radius a on the stable branch, measured from the break (a = a_c, delta_c):
// U(a) - U(a_c) with U(a) = int_0^a F(s) d delta/ds ds = 8 E* a^5 / (15 R*^2) - 8 E* c a^(7/2) / (3 R*) + 2 E* c^2 a^2,
// c = sqrt(pi gamma / E*) (F and delta as above). It is the work the contact does while it is pulled apart to
// delta_c, where it breaks with no energy left, and for gamma = 0 the Hertz energy 8/15 E* sqrt(R*) delta^(5/2)   [J]
inline double jkr_elastic_energy(double E_star, double R_star, double gamma, double a) {
  const double c = std::sqrt(std::numbers::pi * gamma / E_star);
  auto U = [&](double r) {
    return 8.0 * E_star * r * r * r * r * r / (15.0 * R_star * R_star) -
           8.0 * E_star * c * r * r * r * std::sqrt(r) / (3.0 * R_star) + 2.0 * E_star * c * c * r * r;
  };
  if (!(gamma > 0.0)) return U(a);
  return U(a) - U(jkr_critical_contact_radius(E_star, R_star, gamma));
}

// Contact radius on the stable branch (the larger root) for an overlap delta >= delta_c   [m]
// With s = sqrt(a) the overlap relation is the depressed quartic s^4 - p s - q = 0, p = R* sqrt(4 pi gamma / E*),
// q = R* delta, solved in closed form (Ferrari): m is the real root of the resolvent cubic
// m^3 + q m - p^2/8 = 0 and s = (sqrt(2m) + sqrt(2p / sqrt(2m) - 2m)) / 2. For delta >= delta_c the cubic has
// exactly one real root (its discriminant is >= 0, zero at delta_c), found by Cardano's formula written
// without cancellation. Below delta_c (no contact exists) it returns a_c. gamma must be > 0.
// Written without branches (both outcomes computed from one cube root, then selected), so that the batched lanes
// vectorise with the same formula, bit for bit, as the scalar contacts.
[[gnu::always_inline]] inline double jkr_contact_radius(double E_star, double R_star, double gamma, double delta) {
  const double p = R_star * std::sqrt(4.0 * std::numbers::pi * gamma / E_star);
  const double q = R_star * delta;
  const double half_Q = p * p / 16.0;                       // -Q/2 of the cubic m^3 + P m + Q, P = q, Q = -p^2/8
  const double disc = half_Q * half_Q + q * q * q / 27.0;   // (Q/2)^2 + (P/3)^3
  const bool apart_beyond_break = disc < 0.0;
  // beyond the break: a_c = cbrt(pi gamma R*^2 / (4 E*)) (jkr_critical_contact_radius)
  const double root_of = apart_beyond_break ? std::numbers::pi * gamma * R_star * R_star / (4.0 * E_star)
                                            : half_Q + std::sqrt(apart_beyond_break ? 0.0 : disc);
  // m = u + v with u = cbrt(-Q/2 + sqrt(D)) > 0 and u v = -P/3; m = (u^3 + v^3) / (u^2 - u v + v^2) and
  // u^3 + v^3 = -Q = p^2/8 avoids the cancellation of u + v when P >> 0 (large overlaps).
  const double u = positive_cbrt(root_of);  // half_Q > 0, disc >= 0
  const double v = -q / (3.0 * u);
  const double m = (p * p / 8.0) / (u * u - u * v + v * v);
  const double w = std::sqrt(2.0 * m);
  const double s = 0.5 * (w + std::sqrt(std::max(0.0, 2.0 * p / w - w * w)));
  return apart_beyond_break ? u : s * s;
}

}  // namespace rollsim::dem::kernels
