#pragma once
// Firmness as the source paper measures it with its cone penetrometer: P = F / S, F the soil's force on
// the conical needle (radius 6 mm) pushed down at a constant speed, S the needle's cross-section pi r^2,
// against the depth the tip has gone into the soil. Depth counts from where the tip first met soil: the
// first sample whose resisting force exceeds a small threshold.
#include <span>
#include <vector>

namespace rollsim::lab {

struct FirmnessCurve {
  std::vector<double> depth_m;     // from first contact, increasing
  std::vector<double> firmness_Pa;
  double contact_z_m = 0.0;        // the tip's height at first contact

  // Linear interpolation at a depth; NaN past the deepest sample (or before contact).
  double firmness_at_Pa(double depth_m) const;
};

// tip_z_m: the needle tip's height per sample (decreasing as it is pushed in); upward_force_N: the
// soil's force on the needle along +z per sample. threshold_N: contact starts at the first sample above
// it. Throws std::invalid_argument for mismatched lengths or a radius <= 0.
FirmnessCurve firmness_curve(std::span<const double> tip_z_m, std::span<const double> upward_force_N,
                             double needle_radius_m = 0.006, double threshold_N = 1e-3);

}  // namespace rollsim::lab
