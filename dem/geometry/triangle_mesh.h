#pragma once
// A triangle mesh wall (any imported STL/OBJ/PLY part, or a roller with ribs or lugs). Triangles are thin
// double-sided sheets, as in EDEM: distances are unsigned. The mesh is immutable once built: its edge and
// vertex adjacency and its grid are made by the constructor so a query allocates nothing.
#include <array>
#include <cstdint>
#include <vector>

#include "dem/geometry/aabb.h"
#include "dem/geometry/surface_point.h"
#include "dem/geometry/triangle_grid.h"

namespace rollsim::dem::geometry {

using Triangle = std::array<std::int32_t, 3>;  // vertex indices, counter-clockwise seen from outside

class TriangleMesh {
 public:
  TriangleMesh() = default;  // no triangles; every query finds nothing
  // Throws std::invalid_argument for no triangles, an index out of range, a repeated index, a
  // degenerate (zero-area) triangle or a non-finite vertex: clean imported meshes with mesh_cleanup.h
  // first. grid_cell_size_m <= 0 lets the grid choose (see TriangleGrid).
  TriangleMesh(std::vector<Vec3> vertices_m, std::vector<Triangle> triangles, double grid_cell_size_m = 0.0);

  const std::vector<Vec3>& vertices() const { return vertices_; }          // m, local frame
  const std::vector<Triangle>& triangles() const { return triangles_; }
  std::int32_t triangle_count() const { return static_cast<std::int32_t>(triangles_.size()); }
  const Vec3& unit_normal(std::int32_t t) const { return corners_[static_cast<std::size_t>(t)].normal; }  // right-hand rule
  // A triangle's corners and unit normal side by side: what a query reads, in one cache line or two.
  struct Corners {
    Vec3 a, b, c, normal;
  };
  const Corners& corners(std::int32_t t) const { return corners_[static_cast<std::size_t>(t)]; }
  const Aabb& bounds() const { return bounds_; }
  double bounding_radius() const { return bounding_radius_; }  // m, farthest vertex from the local origin
  const TriangleGrid& grid() const { return grid_; }
  // Two closest points closer than this (m) are the same contact (1e-9 of the mesh's diagonal).
  double coincidence_tolerance() const { return tolerance_; }

  // Topology. An edge is open with one triangle, non-manifold with more than two, misoriented when its
  // two triangles run along it in the same direction (their normals disagree). Closed: none of these.
  std::int32_t edge_count() const { return static_cast<std::int32_t>(edge_start_.size()) - 1; }
  std::int32_t open_edge_count() const { return open_edges_; }
  std::int32_t non_manifold_edge_count() const { return non_manifold_edges_; }
  std::int32_t misoriented_edge_count() const { return misoriented_edges_; }
  bool is_closed() const { return open_edges_ == 0 && non_manifold_edges_ == 0 && misoriented_edges_ == 0; }
  // The two vertex indices (ascending) of edge e.
  std::array<std::int32_t, 2> edge_vertices(std::int32_t e) const { return edge_vertices_[static_cast<std::size_t>(e)]; }

  // Adjacency used by the deduplication: global edge id of edge k of triangle t (0: v0-v1, 1: v1-v2,
  // 2: v2-v0); the triangles on an edge and around a vertex, ascending.
  std::int32_t edge_of(std::int32_t t, int k) const { return triangle_edges_[static_cast<std::size_t>(t)][static_cast<std::size_t>(k)]; }
  const std::int32_t* edge_triangles_begin(std::int32_t e) const { return edge_triangles_.data() + edge_start_[static_cast<std::size_t>(e)]; }
  const std::int32_t* edge_triangles_end(std::int32_t e) const { return edge_triangles_.data() + edge_start_[static_cast<std::size_t>(e) + 1]; }
  const std::int32_t* vertex_triangles_begin(std::int32_t v) const { return vertex_triangles_.data() + vertex_start_[static_cast<std::size_t>(v)]; }
  const std::int32_t* vertex_triangles_end(std::int32_t v) const { return vertex_triangles_.data() + vertex_start_[static_cast<std::size_t>(v) + 1]; }

 private:
  std::vector<Vec3> vertices_;
  std::vector<Triangle> triangles_;
  std::vector<Corners> corners_;
  std::vector<std::array<std::int32_t, 3>> triangle_edges_;
  std::vector<std::array<std::int32_t, 2>> edge_vertices_;
  std::vector<std::int32_t> edge_start_{0}, edge_triangles_;
  std::vector<std::int32_t> vertex_start_{0}, vertex_triangles_;
  std::int32_t open_edges_ = 0, non_manifold_edges_ = 0, misoriented_edges_ = 0;
  Aabb bounds_;
  double bounding_radius_ = 0.0;
  double tolerance_ = 0.0;
  TriangleGrid grid_;
};

// Every contact of a sphere centred at `centre` with the mesh within range_m. Feature = triangle index.
// With deduplicate (the force loop): a closest point on an edge or vertex is kept only if it is also
// the closest point of every triangle sharing that edge or vertex (otherwise a neighbour's face is
// nearer and reports the contact), and contacts at the same point are one, owned by the lowest triangle
// index. Without (candidate lists): every triangle within range, each with its own closest point.
// Results are sorted by feature and do not depend on the grid.
void collect_surface_points(const TriangleMesh& mesh, const Vec3& centre, double range_m,
                            std::vector<SurfacePoint>& out, bool deduplicate = true);
// The same answer from every triangle without the grid (the reference the grid is tested against).
void collect_surface_points_brute_force(const TriangleMesh& mesh, const Vec3& centre, double range_m,
                                        std::vector<SurfacePoint>& out, bool deduplicate = true);

inline Aabb bounding_box(const TriangleMesh& mesh) { return mesh.bounds(); }
inline double bounding_radius(const TriangleMesh& mesh) { return mesh.bounding_radius(); }

}  // namespace rollsim::dem::geometry
