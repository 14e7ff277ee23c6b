#pragma once
// A frustum of a cone about local z: radius r0 at z0, r1 at z1 (z1 > z0). A zero radius at one end makes
// it a cone with its apex there. Solid (a cone roller, contact from outside) or thin shell with optional
// end discs (a hopper, contact from both sides).
#include <vector>

#include "dem/geometry/aabb.h"
#include "dem/geometry/axisymmetric_profile.h"

namespace rollsim::dem::geometry {

struct Frustum {
  double r0_m = 0.5, z0_m = -0.5;  // radius at the z0 end
  double r1_m = 0.0, z1_m = 0.5;   // radius at the z1 end
  BodyModel model = BodyModel::solid;
  bool disc_at_z0 = true;          // end discs; never at a zero-radius end; a solid has every other one
  bool disc_at_z1 = false;

  // Throws std::invalid_argument for negative or non-finite radii, both radii zero, or z1 <= z0.
  static Frustum solid(double r0_m, double z0_m, double r1_m, double z1_m);
  // A disc asked for at a zero-radius end is an error too.
  static Frustum shell(double r0_m, double z0_m, double r1_m, double z1_m, bool disc_at_z0, bool disc_at_z1);

  // Half-angle between a generatrix and the axis, rad (negative when the frustum widens towards z1).
  double half_angle_rad() const;

  detail::AxisymmetricProfile profile() const { return {r0_m, z0_m, r1_m, z1_m, disc_at_z0, disc_at_z1, model}; }
};

// Features: 0 lateral (rims and apex included; the apex is region vertex), 1 disc at z0, 2 disc at z1.
// On the axis the lateral contact is taken in the local +x direction.
inline void collect_surface_points(const Frustum& frustum, const Vec3& centre, double range_m,
                                   std::vector<SurfacePoint>& out, bool deduplicate = true) {
  detail::collect_axisymmetric(frustum.profile(), centre, range_m, out, deduplicate);
}

Aabb bounding_box(const Frustum& frustum);
double bounding_radius(const Frustum& frustum);  // m, the farther of the two rims from the origin

}  // namespace rollsim::dem::geometry
