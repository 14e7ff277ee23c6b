#include "dem/beds/fragment_size_classes.h"

#include <cmath>
#include <numbers>
#include <vector>

namespace rollsim::dem {

namespace {

int size_class(double d_mm) {
  int c = 0;
  while (c < 4 && d_mm > FragmentSizeClasses::kUpperMm[static_cast<std::size_t>(c)]) ++c;
  return c;
}

}  // namespace

FragmentSizeClasses fragment_size_classes(const Particles& p, const BondList& bonds, double phi) {
  FragmentSizeClasses out;
  out.bonds = static_cast<std::int64_t>(bonds.size());
  std::vector<std::int64_t> sizes;
  const std::vector<std::int32_t> label = bonded_fragments(p, bonds, sizes);
  std::vector<double> volume(sizes.size(), 0.0), mass(sizes.size(), 0.0);
  double total_mass = 0.0;
  std::array<double, 5> class_mass{};
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double m = p.mass[i];
    total_mass += m;
    const double v = 4.0 / 3.0 * std::numbers::pi * p.radius[i] * p.radius[i] * p.radius[i];
    if (label[i] >= 0) {
      volume[static_cast<std::size_t>(label[i])] += v;
      mass[static_cast<std::size_t>(label[i])] += m;
    } else {  // a loose sphere
      const auto c = static_cast<std::size_t>(size_class(2e3 * p.radius[i]));
      ++out.count[c];
      class_mass[c] += m;
    }
  }
  for (std::size_t f = 0; f < sizes.size(); ++f) {
    const double d_m = sizes[f] == 1 ? std::cbrt(6.0 * volume[f] / std::numbers::pi)
                                     : std::cbrt(6.0 * volume[f] / (std::numbers::pi * phi));
    const auto c = static_cast<std::size_t>(size_class(1e3 * d_m));
    ++out.count[c];
    class_mass[c] += mass[f];
  }
  for (std::size_t c = 0; c < 5; ++c) out.mass_fraction[c] = total_mass > 0.0 ? class_mass[c] / total_mass : 0.0;
  return out;
}

}  // namespace rollsim::dem
