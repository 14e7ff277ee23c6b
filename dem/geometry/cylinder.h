#pragma once
// A circular cylinder about local z, centred on the origin: a solid roller (contact from outside) or a
// thin shell with optional end discs (a drum or container, contact from inside and outside).
#include <vector>

#include "dem/geometry/aabb.h"
#include "dem/geometry/axisymmetric_profile.h"

namespace rollsim::dem::geometry {

struct Cylinder {
  double radius_m = 0.5;
  double length_m = 1.0;       // along local z, from -length/2 to +length/2
  BodyModel model = BodyModel::solid;
  bool disc_at_minus_z = true;  // end discs; a solid always has both
  bool disc_at_plus_z = true;

  // Throws std::invalid_argument for non-positive or non-finite dimensions.
  static Cylinder solid(double radius_m, double length_m);
  static Cylinder shell(double radius_m, double length_m, bool disc_at_minus_z, bool disc_at_plus_z);

  detail::AxisymmetricProfile profile() const {
    return {radius_m, -0.5 * length_m, radius_m, 0.5 * length_m, disc_at_minus_z, disc_at_plus_z, model};
  }
};

// Features: 0 lateral (rims included), 1 disc at -z, 2 disc at +z (AxisymmetricFeature). On the axis
// the lateral contact is taken in the local +x direction.
inline void collect_surface_points(const Cylinder& cylinder, const Vec3& centre, double range_m,
                                   std::vector<SurfacePoint>& out, bool deduplicate = true) {
  detail::collect_axisymmetric(cylinder.profile(), centre, range_m, out, deduplicate);
}

Aabb bounding_box(const Cylinder& cylinder);
double bounding_radius(const Cylinder& cylinder);  // m, distance of a rim from the origin

}  // namespace rollsim::dem::geometry
