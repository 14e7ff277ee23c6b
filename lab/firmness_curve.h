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

// The same record against another datum (the soil's surface under the needle; one cone length below it, where the
// tip is when the cone's base is flush with the surface, as the hand instrument reads depth; or the needle's start,
// as a simulated needle that falls onto the clod counts its travel): depth = datum_z_m - tip_z, S = pi r^2; samples
// above the datum are left out, contact_z_m is the datum.
FirmnessCurve firmness_curve_from_datum(std::span<const double> tip_z_m, std::span<const double> upward_force_N,
                                        double datum_z_m, double needle_radius_m = 0.006);

// Paper Eq. 2 read with S "the cross-section of the needle in contact with the soil": while the cone is going
// in, the section at the soil's level, pi (d tan(half angle))^2 for a tip d below first contact, then pi r^2
// once the cone is in (d >= r / tan(half angle): 22.4 mm for the paper's 6 mm, 30 degree cone). The curve is
// `full_section`'s times pi r^2 / S; its samples at d = 0 (no section yet) are left out.
FirmnessCurve wetted_section_curve(const FirmnessCurve& full_section, double needle_radius_m, double cone_half_angle_deg);

// That section for a tip depth_m below first contact (m^2): pi (min(r, d tan(half angle)))^2, 0 above contact.
double wetted_section_m2(double depth_m, double needle_radius_m, double cone_half_angle_deg);

}  // namespace rollsim::lab
