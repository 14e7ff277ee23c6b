#pragma once
// The soil as Table 1 counts it after a tool has worked on it: every piece of a bonded clod (the connected parts
// through intact bonds, bonded_fragments) and every loose sphere sorted into the paper's five size classes by its
// equivalent diameter, with the count and the share of the soil's mass in each (the clods the pass broke: before and
// after it). A piece of spheres of volume V is a clod of diameter cbrt(6 V / (pi phi)), phi the solid fraction of a
// packed clod (a single sphere is its own diameter).
#include <array>
#include <cstdint>
#include <string_view>

#include "dem/contact/bonds.h"
#include "dem/particles.h"

namespace rollsim::dem {

// The solid fraction of the packed clod templates (0.55 to 0.57 for 50 to 130 mm clods of 10 mm spheres,
// docs/clods.md): a piece of n spheres is a clod of cbrt(n / 0.56) sphere diameters.
inline constexpr double kPackedClodSolidFraction = 0.56;

struct FragmentSizeClasses {
  // Table 1's classes by their upper bound: <= 10, 10-29, 30-69, 70-109, 110-150 (and larger) mm
  static constexpr std::array<std::string_view, 5> kLabels{"le10", "10_29", "30_69", "70_109", "ge110"};
  static constexpr std::array<double, 4> kUpperMm{10.0, 29.5, 69.5, 109.5};
  std::array<std::int64_t, 5> count{};  // pieces (a loose sphere is one)
  std::array<double, 5> mass_fraction{};  // of every particle's mass
  std::int64_t bonds = 0;                 // intact
};

// Every particle: those of a body (body >= 0) by their piece, the others one by one.
FragmentSizeClasses fragment_size_classes(const Particles& particles, const BondList& bonds,
                                          double clod_solid_fraction = kPackedClodSolidFraction);

}  // namespace rollsim::dem
