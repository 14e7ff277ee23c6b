#pragma once
// Closest point on a triangle to a point, with the Voronoi region it falls in, after Ericson,
// "Real-Time Collision Detection" (2005), 5.1.5 ClosestPtPointTriangle. The region tells a face contact
// from one on an edge or vertex that neighbouring triangles share, which the mesh query deduplicates.
#include <cstdint>

#include "dem/types.h"

namespace rollsim::dem::geometry {

struct TriangleFoot {
  Vec3 point;                 // m
  std::int8_t edge = -1;      // 0: (a,b), 1: (b,c), 2: (c,a); -1 if not on an edge interior
  std::int8_t vertex = -1;    // 0: a, 1: b, 2: c; -1 if not at a vertex
  bool on_face() const { return edge < 0 && vertex < 0; }
};

inline TriangleFoot closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {a, -1, 0};
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {b, -1, 1};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return {a + (d1 / (d1 - d3)) * ab, 0, -1};
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {c, -1, 2};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return {a + (d2 / (d2 - d6)) * ac, 2, -1};
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
    return {b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b), 1, -1};
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  // Inside by the tests above but on the boundary to round-off: call it the edge (or vertex) it lies on,
  // so that neighbours sharing that edge see the same contact and the mesh query can deduplicate it.
  constexpr double on_boundary = 1e-10;
  const bool near_a = 1.0 - v - w <= on_boundary, near_b = v <= on_boundary, near_c = w <= on_boundary;
  const Vec3 point = a + ab * v + ac * w;
  if (near_a + near_b + near_c >= 2) {
    const std::int8_t corner = !near_a ? 0 : (!near_b ? 1 : 2);
    return {point, -1, corner};
  }
  if (near_c) return {point, 0, -1};
  if (near_a) return {point, 1, -1};
  if (near_b) return {point, 2, -1};
  return {point, -1, -1};
}

}  // namespace rollsim::dem::geometry
