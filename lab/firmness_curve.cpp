#include "lab/firmness_curve.h"

#include <algorithm>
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
  std::size_t first = tip_z_m.size();
  for (std::size_t k = 0; k < tip_z_m.size(); ++k)
    if (upward_force_N[k] > threshold_N) {
      first = k;
      break;
    }
  if (first == tip_z_m.size()) {
    if (!(needle_radius_m > 0)) throw std::invalid_argument("firmness: the needle radius must be > 0");
    return {};
  }
  // the contact point: between the last free sample and the first loaded one (the tip moves a step between
  // them); the samples from there down, each deeper than the one before (the needle only goes down)
  return firmness_curve_from_datum(tip_z_m, upward_force_N, first > 0 ? tip_z_m[first - 1] : tip_z_m[first],
                                   needle_radius_m);
}

FirmnessCurve firmness_curve_from_datum(std::span<const double> tip_z_m, std::span<const double> upward_force_N,
                                        double datum_z_m, double needle_radius_m) {
  if (tip_z_m.size() != upward_force_N.size()) throw std::invalid_argument("firmness: one force per tip height");
  if (!(needle_radius_m > 0)) throw std::invalid_argument("firmness: the needle radius must be > 0");
  const double area = std::numbers::pi * needle_radius_m * needle_radius_m;
  FirmnessCurve c;
  c.contact_z_m = datum_z_m;
  double deepest = -1.0;
  for (std::size_t k = 0; k < tip_z_m.size(); ++k) {
    const double depth = datum_z_m - tip_z_m[k];
    if (depth < 0.0 || depth <= deepest) continue;
    deepest = depth;
    c.depth_m.push_back(depth);
    c.firmness_Pa.push_back(std::max(0.0, upward_force_N[k]) / area);
  }
  return c;
}

double wetted_section_m2(double depth_m, double needle_radius_m, double cone_half_angle_deg) {
  const double r = std::min(needle_radius_m, std::max(0.0, depth_m) * std::tan(cone_half_angle_deg * std::numbers::pi / 180.0));
  return std::numbers::pi * r * r;
}

FirmnessCurve wetted_section_curve(const FirmnessCurve& full, double needle_radius_m, double cone_half_angle_deg) {
  if (!(needle_radius_m > 0 && cone_half_angle_deg > 0 && cone_half_angle_deg < 90))
    throw std::invalid_argument("firmness: the needle radius must be > 0 and the cone's half angle in (0, 90) deg");
  const double full_section = std::numbers::pi * needle_radius_m * needle_radius_m;
  FirmnessCurve c;
  c.contact_z_m = full.contact_z_m;
  for (std::size_t k = 0; k < full.depth_m.size(); ++k) {
    const double wetted = wetted_section_m2(full.depth_m[k], needle_radius_m, cone_half_angle_deg);
    if (!(wetted > 0)) continue;
    c.depth_m.push_back(full.depth_m[k]);
    c.firmness_Pa.push_back(full.firmness_Pa[k] * full_section / wetted);
  }
  return c;
}

}  // namespace rollsim::lab
