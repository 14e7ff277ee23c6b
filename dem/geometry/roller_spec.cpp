#include "dem/geometry/roller_spec.h"

#include <cmath>
#include <numbers>

namespace rollsim::dem::geometry {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

void require(bool ok, const char* key, const std::string& message) {
  if (!ok) throw RollerSpecError(key, message);
}
bool positive(double v) { return v > 0.0 && std::isfinite(v); }

// Whether n blocks of width w fit around a circle of radius r with a gap of at least `gap` between them.
bool blocks_fit(std::int32_t n, double w, double r, double gap) {
  const double half = std::asin(0.5 * w / r);
  return r * (2.0 * std::numbers::pi / n - 2.0 * half) >= gap;
}

}  // namespace

std::string_view roller_kind_name(RollerKind kind) {
  switch (kind) {
    case RollerKind::cylinder: return "cylinder";
    case RollerKind::cone: return "cone";
    case RollerKind::frustum: return "frustum";
  }
  return "?";
}

RollerKind roller_kind_from_name(std::string_view name) {
  if (name == "cylinder") return RollerKind::cylinder;
  if (name == "cone") return RollerKind::cone;
  if (name == "frustum") return RollerKind::frustum;
  throw RollerSpecError("kind", "'" + std::string(name) + "' is not one of cylinder, cone, frustum");
}

double roller_small_end_radius_m(const RollerSpec& s) {
  switch (s.kind) {
    case RollerKind::cylinder: return s.radius_m;
    case RollerKind::cone: return 0.0;
    case RollerKind::frustum: return s.small_end_radius_m;
  }
  return 0.0;
}

double roller_length_m(const RollerSpec& s) {
  if (s.kind == RollerKind::cylinder || s.length_m > 0.0) return s.length_m;
  return (s.radius_m - roller_small_end_radius_m(s)) / std::tan(s.half_angle_deg * kDeg);
}

void validate(const RollerSpec& s) {
  require(positive(s.radius_m), "radius_m", "must be positive");
  const bool tapered = s.kind != RollerKind::cylinder;
  if (s.kind == RollerKind::frustum)
    require(positive(s.small_end_radius_m) && s.small_end_radius_m < s.radius_m, "small_end_radius_m",
            "a frustum needs 0 < small_end_radius_m < radius_m");
  else
    require(s.small_end_radius_m == 0.0, "small_end_radius_m", "is for a frustum only");
  require(s.length_m >= 0.0 && std::isfinite(s.length_m), "length_m", "must be positive");
  require(s.half_angle_deg >= 0.0 && s.half_angle_deg < 90.0, "half_angle_deg", "must lie in (0, 90) degrees");
  if (!tapered) {
    require(s.half_angle_deg == 0.0, "half_angle_deg", "is for a cone or frustum only");
    require(s.length_m > 0.0, "length_m", "must be positive");
  } else {
    require(s.length_m > 0.0 || s.half_angle_deg > 0.0, "length_m", "give length_m or half_angle_deg");
    if (s.length_m > 0.0 && s.half_angle_deg > 0.0) {
      const double from_angle = (s.radius_m - roller_small_end_radius_m(s)) / std::tan(s.half_angle_deg * kDeg);
      require(std::abs(from_angle - s.length_m) <= 1e-9 * s.length_m, "half_angle_deg",
              "disagrees with length_m (give one of them)");
    }
  }
  const double length = roller_length_m(s), r_small = roller_small_end_radius_m(s);
  require(positive(s.chord_tolerance_m) && s.chord_tolerance_m < 0.1 * s.radius_m, "chord_tolerance_m",
          "must be positive and below a tenth of radius_m");

  if (s.wall_thickness_m != 0.0) {
    const double t = s.wall_thickness_m;
    require(positive(t), "wall_thickness_m", "must be >= 0");
    require(2.0 * t < length, "wall_thickness_m", "leaves no cavity between the end plates");
    const double alpha = std::atan2(s.radius_m - r_small, length);
    // The cavity's radius one wall from the large end: the lateral wall is t thick measured normal to it.
    const double r_in = s.radius_m - (s.radius_m - r_small) * t / length - t / std::cos(alpha);
    require(r_in > 0.0, "wall_thickness_m", "leaves no cavity inside the lateral wall");
  }

  const bool ribs = s.ribs.count != 0, lugs = s.lugs.count_around != 0 || s.lugs.rows != 0;
  require(!(ribs && lugs), "lugs", "ribs and lugs cannot be combined on one roller");
  if (ribs || lugs)
    require(s.kind != RollerKind::cone, ribs ? "ribs" : "lugs",
            "a cone's apex leaves no room for them: use a frustum (small_end_radius_m > 0)");
  if (ribs) {
    require(s.ribs.count > 0, "ribs.count", "must be >= 0");
    require(positive(s.ribs.height_m), "ribs.height_m", "must be positive");
    require(positive(s.ribs.width_m) && s.ribs.width_m < r_small, "ribs.width_m",
            "must be positive and less than the smallest radius");
    require(blocks_fit(s.ribs.count, s.ribs.width_m, r_small, s.chord_tolerance_m), "ribs.count",
            "the ribs do not fit side by side around the small end");
  }
  if (lugs) {
    require(s.lugs.count_around > 0, "lugs.count_around", "must be positive");
    require(s.lugs.rows > 0, "lugs.rows", "must be positive");
    require(positive(s.lugs.height_m), "lugs.height_m", "must be positive");
    require(positive(s.lugs.length_m) && s.lugs.length_m < length / s.lugs.rows, "lugs.length_m",
            "must be positive and less than length / rows");
    // The smallest base radius under a lug: at the small-end side of the last row.
    const double pitch = length / s.lugs.rows;
    const double z_end = (s.lugs.rows - 0.5) * pitch + 0.5 * s.lugs.length_m;  // from the large end
    const double r_min = s.radius_m - (s.radius_m - r_small) * z_end / length;
    require(positive(s.lugs.width_m) && s.lugs.width_m < r_small, "lugs.width_m",
            "must be positive and less than the smallest radius");
    require(blocks_fit(s.lugs.count_around, s.lugs.width_m, r_min, s.chord_tolerance_m), "lugs.count_around",
            "the lugs do not fit side by side around the roller");
  }
}

}  // namespace rollsim::dem::geometry
