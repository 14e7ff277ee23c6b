#pragma once
// A box container (the stacking test's 400 x 350 x 400 mm box): up to six rectangular faces of zero
// thickness about the local origin, each of which can be switched off (an open top, a side that is the
// baffle plate). Faces are thin sheets, contact from both sides: a particle that leaves through an open
// face and lands beside the outer wall must be pushed away from it, not pulled back in through it, so
// distances are unsigned rather than "negative outside".
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "dem/geometry/aabb.h"
#include "dem/geometry/surface_point.h"

namespace rollsim::dem::geometry {

// Face ids (the SurfacePoint feature): 2 * axis + (0 for the -side, 1 for the +side).
enum BoxFace : std::int32_t { box_minus_x = 0, box_plus_x, box_minus_y, box_plus_y, box_minus_z, box_plus_z };

struct Box {
  Vec3 half_extents = Vec3::Constant(0.5);  // m
  std::array<bool, 6> face_enabled{true, true, true, true, true, true};  // indexed by BoxFace

  Box() = default;
  // Throws std::invalid_argument for non-positive half extents or no face enabled.
  explicit Box(const Vec3& half_extents_m, std::array<bool, 6> enabled = {true, true, true, true, true, true});
  // The usual container: five faces, open at +z.
  static Box open_top(const Vec3& half_extents_m);
};

// Each enabled face is a rectangle; inside the box a centre sees every face within range (a sphere in a
// corner touches three). Outside, a closest point on an edge or corner shared by enabled faces is one
// contact, reported by the lowest face id, and only where it is the nearest point of all those faces
// (otherwise the face whose interior is nearer reports it). deduplicate = false lists every enabled face
// within range with its own closest point (a superset, for contact candidate lists).
inline void collect_surface_points(const Box& box, const Vec3& c, double range_m, std::vector<SurfacePoint>& out,
                                   bool deduplicate = true) {
  const Vec3& h = box.half_extents;
  for (int f = 0; f < 6; ++f) {
    if (!box.face_enabled[static_cast<size_t>(f)]) continue;
    const int a = f / 2;
    const double s = (f % 2) ? 1.0 : -1.0;
    Vec3 q = c.cwiseMax(-h).cwiseMin(h);
    q[a] = s * h[a];
    // Faces other than f that contain q, and whether any of them is enabled and owns q first.
    int on_edges = 0;
    bool shared_with_enabled = false, lower_enabled = false;
    for (int b = 0; b < 3; ++b) {
      if (b == a || std::abs(c[b]) < h[b]) continue;
      ++on_edges;
      const int g = 2 * b + (c[b] > 0.0 ? 1 : 0);
      if (box.face_enabled[static_cast<size_t>(g)]) {
        shared_with_enabled = true;
        lower_enabled = lower_enabled || g < f;
      }
    }
    const Vec3 w = c - q;
    const double d = w.norm();
    if (!(d < range_m)) continue;
    if (deduplicate && shared_with_enabled) {
      // q is the nearest point of every face through it only when c lies beyond f's plane as well.
      if (s * c[a] < h[a] || lower_enabled) continue;
    }
    const Vec3 inward = -s * Vec3::Unit(a);
    Vec3 n;
    if (on_edges == 0)
      n = s * c[a] > h[a] ? Vec3(-inward) : inward;
    else
      n = d > 0.0 ? Vec3(w / d) : inward;
    out.push_back({q, n, d, f,
                   on_edges == 0 ? SurfaceRegion::face : (on_edges == 1 ? SurfaceRegion::edge : SurfaceRegion::vertex)});
  }
}

Aabb bounding_box(const Box& box);
double bounding_radius(const Box& box);  // m, |half_extents|

}  // namespace rollsim::dem::geometry
