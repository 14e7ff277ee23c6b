#pragma once
// The closest-point engine shared by Cylinder and Frustum: a surface of revolution about local z whose
// meridian (rho, z) is one lateral segment from (r0, z0) to (r1, z1) plus optional flat end discs. A
// point's closest surface point lies in its own meridian half-plane, so the 3D query is a 2D one.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "dem/geometry/surface_point.h"

namespace rollsim::dem::geometry {

// solid: a closed body (a roller), contact from outside, signed distance (a centre inside is pushed out
// through the nearest face). thin_shell: a sheet of zero thickness (a drum, a hopper, a container wall),
// contact from either side, unsigned distance, ends open unless their discs are enabled.
enum class BodyModel : std::uint8_t { solid, thin_shell };

// Feature ids of an axisymmetric shape. A rim belongs to the lateral surface (its lowest id).
enum AxisymmetricFeature : std::int32_t { axisymmetric_lateral = 0, axisymmetric_disc_z0 = 1, axisymmetric_disc_z1 = 2 };

namespace detail {

struct AxisymmetricProfile {
  double r0, z0, r1, z1;  // m; lateral from (r0, z0) to (r1, z1), z1 > z0, r0 + r1 > 0
  bool disc_z0, disc_z1;  // end discs present (never at a zero-radius end)
  BodyModel model;
};

// Closest point of (rho, z) on a meridian segment a -> b: parameter t in [0, 1] and whether it was clamped.
struct MeridianFoot {
  double rho, z, t;
  bool at_a, at_b;
};
inline MeridianFoot foot_on_segment(double rho, double z, double ar, double az, double br, double bz) {
  const double er = br - ar, ez = bz - az;
  const double num = (rho - ar) * er + (z - az) * ez, len2 = er * er + ez * ez;
  if (num <= 0.0) return {ar, az, 0.0, true, false};
  if (num >= len2) return {br, bz, 1.0, false, true};
  const double t = num / len2;
  return {ar + t * er, az + t * ez, t, false, false};
}

inline void collect_axisymmetric(const AxisymmetricProfile& s, const Vec3& c, double range_m,
                                 std::vector<SurfacePoint>& out, bool deduplicate) {
  const double rho = std::sqrt(c.x() * c.x() + c.y() * c.y()), z = c.z();
  // On the axis every meridian is nearest: take the local x one so the answer is deterministic.
  const double ex = rho > 0.0 ? c.x() / rho : 1.0, ey = rho > 0.0 ? c.y() / rho : 0.0;
  const auto to_3d = [&](double r, double zz) { return Vec3(r * ex, r * ey, zz); };
  const double dr = s.r1 - s.r0, dz = s.z1 - s.z0, len = std::sqrt(dr * dr + dz * dz);
  const double lat_nr = dz / len, lat_nz = -dr / len;  // outward unit normal of the lateral, meridian plane
  const Vec3 lat_normal(lat_nr * ex, lat_nr * ey, lat_nz);
  const double lat_side = (rho - s.r0) * lat_nr + (z - s.z0) * lat_nz;  // > 0 outside the lateral line

  struct Candidate {
    double distance;       // m, unsigned distance to the segment
    Vec3 point, normal;
    SurfaceRegion region;
    int rim;               // -1, or the end (0: z0, 1: z1) whose rim the point was clamped onto
  };
  // Closest point on feature f (0 lateral, 1 disc z0, 2 disc z1); normal towards the centre.
  const auto candidate = [&](int f) -> Candidate {
    if (f == axisymmetric_lateral) {
      const MeridianFoot m = foot_on_segment(rho, z, s.r0, s.z0, s.r1, s.z1);
      if (!m.at_a && !m.at_b) {
        const double d = std::abs(lat_side);
        return {d, to_3d(m.rho, m.z), lat_side < 0.0 ? Vec3(-lat_normal) : lat_normal, SurfaceRegion::face, -1};
      }
      const Vec3 q = to_3d(m.rho, m.z), w = c - q;
      const double d = w.norm();
      const bool apex = m.rho == 0.0;
      return {d, q, d > 0.0 ? Vec3(w / d) : lat_normal, apex ? SurfaceRegion::vertex : SurfaceRegion::edge,
              apex ? -1 : (m.at_a ? 0 : 1)};
    }
    const bool low = f == axisymmetric_disc_z0;
    const double zd = low ? s.z0 : s.z1, rd = low ? s.r0 : s.r1;
    const Vec3 outward = low ? Vec3(-Vec3::UnitZ()) : Vec3(Vec3::UnitZ());
    if (rho <= rd) {
      const double side = low ? zd - z : z - zd;  // > 0 on the outer side of the disc
      return {std::abs(side), Vec3(c.x(), c.y(), zd), side < 0.0 ? Vec3(-outward) : outward, SurfaceRegion::face, -1};
    }
    const Vec3 q = to_3d(rd, zd), w = c - q;
    const double d = w.norm();
    return {d, q, d > 0.0 ? Vec3(w / d) : outward, SurfaceRegion::edge, low ? 0 : 1};
  };
  const bool present[3] = {true, s.disc_z0, s.disc_z1};

  if (s.model == BodyModel::thin_shell) {
    for (int f = 0; f < 3; ++f) {
      if (!present[f]) continue;
      const Candidate k = candidate(f);
      if (!(k.distance < range_m)) continue;
      if (deduplicate && k.rim >= 0) {
        // A rim is the lateral's (lowest id); it is a contact only where the disc there (if any) is
        // clamped onto the rim too, i.e. the centre lies beyond the disc's edge.
        if (f != axisymmetric_lateral) continue;
        if (present[1 + k.rim] && rho <= (k.rim == 0 ? s.r0 : s.r1)) continue;
      }
      out.push_back({k.point, k.normal, k.distance, f, k.region});
    }
    return;
  }

  // Solid: a convex body has one nearest boundary point.
  const bool inside = z >= s.z0 && z <= s.z1 && lat_side <= 0.0;
  int best = -1;
  SurfacePoint nearest{};
  if (inside) {
    const double depth[3] = {-lat_side, z - s.z0, s.z1 - z};
    for (int f = 0; f < 3; ++f)
      if (present[f] && (best < 0 || depth[f] < depth[best])) best = f;
    const Vec3 n = best == 0 ? lat_normal : (best == 1 ? Vec3(-Vec3::UnitZ()) : Vec3(Vec3::UnitZ()));
    nearest = {c + depth[best] * n, n, -depth[best], best, SurfaceRegion::face};
  } else {
    double best_d = 0.0;
    Candidate kb{};
    for (int f = 0; f < 3; ++f) {
      if (!present[f]) continue;
      const Candidate k = candidate(f);
      if (best < 0 || k.distance < best_d) {
        best = f;
        best_d = k.distance;
        kb = k;
      }
    }
    nearest = {kb.point, kb.normal, kb.distance, kb.rim >= 0 ? axisymmetric_lateral : best, kb.region};
  }
  if (deduplicate) {
    if (nearest.distance < range_m) out.push_back(nearest);
    return;
  }
  // Candidate lists: every face within range, plus the nearest one however deep the centre is inside.
  for (int f = 0; f < 3; ++f) {
    if (!present[f]) continue;
    const Candidate k = candidate(f);
    if (f == nearest.feature && nearest.distance < range_m)
      out.push_back(nearest);
    else if (k.distance < range_m)
      out.push_back({k.point, k.normal, k.distance, f, k.region});
  }
}

}  // namespace detail
}  // namespace rollsim::dem::geometry
