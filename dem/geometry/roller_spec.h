#pragma once
// A designer's description of a roller: a cylinder, cone or frustum, solid or a hollow drum, optionally
// with axial ribs or with lugs. build_roller (roller_geometry.h) turns it into the analytic DEM wall, a
// closed triangle mesh of the same body (the Bullet shape, or the DEM wall when there are ribs/lugs) and
// its mass properties. The field names below are the scene keys (docs/geometry.md).
//
// Local frame: the axis is local z, the body spans z in [-length/2, +length/2], the large end (radius_m)
// at -length/2.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace rollsim::dem::geometry {

enum class RollerKind { cylinder, cone, frustum };

// Bars along the whole length (along the generatrix of a frustum), evenly spaced around, rib 0 centred
// on local +x. Each is a flat-topped block of constant width whose top is height_m above the base surface
// at the rib's centre line.
struct RollerRibs {
  std::int32_t count = 0;  // 0: none
  double height_m = 0.0;
  double width_m = 0.0;    // across the rib, tangential
};

// Blocks in `rows` rings evenly spaced along the length, count_around per ring (aligned from ring to
// ring, lug 0 centred on local +x), each like a rib cut to length_m along the axis.
struct RollerLugs {
  std::int32_t count_around = 0;  // 0: none
  std::int32_t rows = 0;
  double height_m = 0.0;
  double width_m = 0.0;   // tangential
  double length_m = 0.0;  // axial; less than length / rows so rows do not touch
};

struct RollerSpec {
  RollerKind kind = RollerKind::cylinder;
  double radius_m = 0.0;            // the cylinder's radius, or the large-end radius of a cone or frustum
  double small_end_radius_m = 0.0;  // frustum only, 0 < small < radius
  double length_m = 0.0;            // axial length; for a cone or frustum it may instead follow from
  double half_angle_deg = 0.0;      //   the half-angle between generatrix and axis (0: not given)
  double wall_thickness_m = 0.0;    // 0: solid. > 0: a hollow drum, shell and end plates this thick
  RollerRibs ribs{};
  RollerLugs lugs{};                // not together with ribs
  double chord_tolerance_m = 0.5e-3;  // most the mesh may stray inside the true surface
};

// A spec that cannot be built; key() is the offending field's scene key ("ribs.width_m").
class RollerSpecError : public std::invalid_argument {
 public:
  RollerSpecError(std::string key, const std::string& message)
      : std::invalid_argument(key + ": " + message), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

// Throws RollerSpecError for the first problem found.
void validate(const RollerSpec& spec);

// The axial length of a validated spec (from length_m, or from half_angle_deg for a cone or frustum).
double roller_length_m(const RollerSpec& spec);
// Radius at the small end: radius_m for a cylinder, 0 for a cone.
double roller_small_end_radius_m(const RollerSpec& spec);

// "cylinder", "cone", "frustum"; the parse throws RollerSpecError (key "kind") for anything else.
std::string_view roller_kind_name(RollerKind kind);
RollerKind roller_kind_from_name(std::string_view name);

}  // namespace rollsim::dem::geometry
