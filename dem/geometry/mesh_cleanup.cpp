#include "dem/geometry/mesh_cleanup.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

namespace rollsim::dem::geometry {

bool is_degenerate_triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double longest2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  return !(longest2 > 0.0) || (b - a).cross(c - a).norm() <= 1e-12 * longest2;
}

MeshCleanupReport clean_triangle_soup(std::vector<Vec3>& vertices, std::vector<Triangle>& triangles) {
  MeshCleanupReport report;
  const std::int32_t nv = static_cast<std::int32_t>(vertices.size());
  for (const Triangle& t : triangles)
    for (std::int32_t v : t) {
      if (v < 0 || v >= nv) throw std::invalid_argument("mesh: vertex index " + std::to_string(v) + " out of range");
      if (!vertices[static_cast<std::size_t>(v)].allFinite())
        throw std::invalid_argument("mesh: vertex " + std::to_string(v) + " has a non-finite coordinate");
    }

  // Weld bit-identical positions: sort indices by position, map each to the first of its run.
  std::vector<std::int32_t> order(vertices.size());
  std::iota(order.begin(), order.end(), 0);
  const auto less = [&](std::int32_t i, std::int32_t j) {
    const Vec3 &a = vertices[static_cast<std::size_t>(i)], &b = vertices[static_cast<std::size_t>(j)];
    if (a.x() != b.x()) return a.x() < b.x();
    if (a.y() != b.y()) return a.y() < b.y();
    if (a.z() != b.z()) return a.z() < b.z();
    return i < j;
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<std::int32_t> weld(vertices.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::int32_t i = order[k];
    if (k > 0 && vertices[static_cast<std::size_t>(order[k - 1])] == vertices[static_cast<std::size_t>(i)]) {
      weld[static_cast<std::size_t>(i)] = weld[static_cast<std::size_t>(order[k - 1])];
      ++report.welded_vertices;
    } else {
      weld[static_cast<std::size_t>(i)] = i;
    }
  }

  // Drop degenerate and repeated triangles (the same vertex set, either orientation).
  std::vector<Triangle> kept;
  kept.reserve(triangles.size());
  std::vector<std::array<std::int32_t, 4>> seen;  // sorted corners + kept index
  for (Triangle t : triangles) {
    for (auto& v : t) v = weld[static_cast<std::size_t>(v)];
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0] ||
        is_degenerate_triangle(vertices[static_cast<std::size_t>(t[0])], vertices[static_cast<std::size_t>(t[1])],
                               vertices[static_cast<std::size_t>(t[2])])) {
      ++report.degenerate_triangles;
      continue;
    }
    kept.push_back(t);
  }
  seen.reserve(kept.size());
  for (std::size_t k = 0; k < kept.size(); ++k) {
    std::array<std::int32_t, 3> s = kept[k];
    std::sort(s.begin(), s.end());
    seen.push_back({s[0], s[1], s[2], static_cast<std::int32_t>(k)});
  }
  std::sort(seen.begin(), seen.end());
  std::vector<char> duplicate(kept.size(), 0);
  for (std::size_t k = 1; k < seen.size(); ++k)
    if (seen[k][0] == seen[k - 1][0] && seen[k][1] == seen[k - 1][1] && seen[k][2] == seen[k - 1][2]) {
      duplicate[static_cast<std::size_t>(seen[k][3])] = 1;  // the later one of the run (ties sort by index)
      ++report.duplicate_triangles;
    }

  // Compact: keep used vertices in their original order.
  std::vector<std::int32_t> new_index(vertices.size(), -1);
  triangles.clear();
  for (std::size_t k = 0; k < kept.size(); ++k)
    if (!duplicate[k]) {
      triangles.push_back(kept[k]);
      for (std::int32_t v : kept[k]) new_index[static_cast<std::size_t>(v)] = 0;
    }
  std::vector<Vec3> used;
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    if (new_index[v] < 0) {
      if (weld[v] == static_cast<std::int32_t>(v)) ++report.unused_vertices;
      continue;
    }
    new_index[v] = static_cast<std::int32_t>(used.size());
    used.push_back(vertices[v]);
  }
  for (Triangle& t : triangles)
    for (auto& v : t) v = new_index[static_cast<std::size_t>(v)];
  vertices = std::move(used);
  return report;
}

}  // namespace rollsim::dem::geometry
