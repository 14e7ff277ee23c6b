#include "lab/firmness_curve.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace rollsim::lab {

double FirmnessCurve::firmness_at_Pa(double depth) const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (depth_m.empty() || depth < 0 || depth > depth_m.back()) return nan;
  for (std::size_t k = 1; k < depth_m.size(); ++k) {
    if (depth_m[k] < depth) continue;
    const double span = depth_m[k] - depth_m[k - 1];
    const double t = span > 0 ? (depth - depth_m[k - 1]) / span : 1.0;
    return firmness_Pa[k - 1] + t * (firmness_Pa[k] - firmness_Pa[k - 1]);
  }
  return firmness_Pa.front();  // depth 0 with a single sample
}

FirmnessCurve firmness_curve(std::span<const double> tip_z_m, std::span<const double> upward_force_N,
                             double needle_radius_m, double threshold_N) {
  if (tip_z_m.size() != upward_force_N.size()) throw std::invalid_argument("firmness: one force per tip height");
  if (!(needle_radius_m > 0)) throw std::invalid_argument("firmness: the needle radius must be > 0");
  const double area = std::numbers::pi * needle_radius_m * needle_radius_m;
  FirmnessCurve c;
  std::size_t first = tip_z_m.size();
  for (std::size_t k = 0; k < tip_z_m.size(); ++k)
    if (upward_force_N[k] > threshold_N) {
      first = k;
      break;
    }
  if (first == tip_z_m.size()) return c;
  // the contact point: between the last free sample and the first loaded one (the tip moves a step between them)
  c.contact_z_m = first > 0 ? tip_z_m[first - 1] : tip_z_m[first];
  double deepest = -1.0;
  for (std::size_t k = first > 0 ? first - 1 : first; k < tip_z_m.size(); ++k) {
    const double depth = c.contact_z_m - tip_z_m[k];
    if (depth <= deepest) continue;  // the needle only goes down; a sample that does not is skipped
    deepest = depth;
    c.depth_m.push_back(depth);
    c.firmness_Pa.push_back(std::max(0.0, upward_force_N[k]) / area);
  }
  return c;
}

}  // namespace rollsim::lab
