#pragma once
// The plots of the virtual lab that a person would rather look at than read (SVG, next to the run file):
// the pile's side view with its boundary points and fitted flank lines; firmness against depth with the
// paper's measured points; stress against strain of a compression test; a surface profile before and after
// the machine's pass.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "dem/types.h"
#include "lab/compression_test.h"
#include "lab/firmness_curve.h"
#include "lab/pile_angle.h"

namespace rollsim::lab {

// reference_angle_deg > 0: a line at that angle (the measured one) through the middle of each fitted flank.
std::string pile_side_view_svg(const PileAngle& pile, std::span<const Vec3> positions_m, std::span<const double> radii_m,
                               double reference_angle_deg = 0.0);

// measured: (depth mm, kPa) points to draw against the curve (Table 2's column for the clod size), may be empty.
std::string firmness_curve_svg(const FirmnessCurve& curve, const std::vector<std::pair<double, double>>& measured,
                               const std::string& title);

// The bonds the needle broke, where they were in the clod: distance from the needle's axis (mm) against depth
// below the surface (mm), those broken by the time the tip was 30 mm in apart from the later ones.
std::string broken_bonds_svg(const std::vector<double>& from_axis_m, const std::vector<double>& below_surface_m,
                             const std::vector<bool>& by_30mm, const std::string& title);

// Stress (kPa) against strain (%) of a compression test: loading and unloading as two lines.
std::string stress_strain_svg(const CompressionResult& r, const std::string& title);

std::string surface_profile_svg(const std::vector<double>& distance_m, const std::vector<double>& before_m,
                                const std::vector<double>& after_m, const std::string& title);

}  // namespace rollsim::lab
