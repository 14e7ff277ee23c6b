#include "dem/geometry/triangle_mesh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "dem/geometry/closest_point_triangle.h"
#include "dem/geometry/mesh_cleanup.h"

namespace rollsim::dem::geometry {

TriangleMesh::TriangleMesh(std::vector<Vec3> vertices_m, std::vector<Triangle> triangles, double grid_cell_size_m)
    : vertices_(std::move(vertices_m)), triangles_(std::move(triangles)) {
  if (triangles_.empty()) throw std::invalid_argument("TriangleMesh needs at least one triangle");
  if (vertices_.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()) ||
      triangles_.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max() / 3))
    throw std::invalid_argument("TriangleMesh is too large for 32-bit indices");
  const std::int32_t nv = static_cast<std::int32_t>(vertices_.size());
  const std::size_t nt = triangles_.size();
  corners_.resize(nt);
  std::vector<Aabb> boxes(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const Triangle& tri = triangles_[t];
    for (std::int32_t v : tri)
      if (v < 0 || v >= nv)
        throw std::invalid_argument("TriangleMesh: triangle " + std::to_string(t) + " has vertex index " +
                                    std::to_string(v) + " out of range");
    const Vec3 &a = vertices_[static_cast<std::size_t>(tri[0])], &b = vertices_[static_cast<std::size_t>(tri[1])],
               &c = vertices_[static_cast<std::size_t>(tri[2])];
    if (!a.allFinite() || !b.allFinite() || !c.allFinite())
      throw std::invalid_argument("TriangleMesh: triangle " + std::to_string(t) + " has a non-finite vertex");
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0] || is_degenerate_triangle(a, b, c))
      throw std::invalid_argument("TriangleMesh: triangle " + std::to_string(t) + " is degenerate");
    corners_[t] = {a, b, c, (b - a).cross(c - a).normalized()};
    for (const Vec3* p : {&a, &b, &c}) {
      boxes[t].extend(*p);
      bounds_.extend(*p);
      bounding_radius_ = std::max(bounding_radius_, p->norm());
    }
  }
  tolerance_ = 1e-9 * (bounds_.upper - bounds_.lower).norm();

  // Edges: sort the 3 nt half-edges by their vertex pair; each run is one edge.
  struct HalfEdge {
    std::int32_t lo, hi, triangle;
    std::int8_t k;
    bool forward;  // runs lo -> hi in its triangle
  };
  std::vector<HalfEdge> half(3 * nt);
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const std::int32_t u = triangles_[t][static_cast<std::size_t>(k)], v = triangles_[t][static_cast<std::size_t>((k + 1) % 3)];
      half[3 * t + static_cast<std::size_t>(k)] = {std::min(u, v), std::max(u, v), static_cast<std::int32_t>(t),
                                                   static_cast<std::int8_t>(k), u < v};
    }
  std::sort(half.begin(), half.end(), [](const HalfEdge& x, const HalfEdge& y) {
    if (x.lo != y.lo) return x.lo < y.lo;
    if (x.hi != y.hi) return x.hi < y.hi;
    return x.triangle < y.triangle;
  });
  triangle_edges_.resize(nt);
  edge_start_.assign(1, 0);
  edge_triangles_.reserve(half.size());
  for (std::size_t i = 0; i < half.size();) {
    std::size_t j = i;
    const std::int32_t e = static_cast<std::int32_t>(edge_vertices_.size());
    int forward = 0;
    while (j < half.size() && half[j].lo == half[i].lo && half[j].hi == half[i].hi) {
      triangle_edges_[static_cast<std::size_t>(half[j].triangle)][static_cast<std::size_t>(half[j].k)] = e;
      edge_triangles_.push_back(half[j].triangle);
      forward += half[j].forward ? 1 : 0;
      ++j;
    }
    const std::size_t count = j - i;
    if (count == 1) ++open_edges_;
    if (count > 2) ++non_manifold_edges_;
    if (count == 2 && forward != 1) ++misoriented_edges_;
    edge_vertices_.push_back({half[i].lo, half[i].hi});
    edge_start_.push_back(static_cast<std::int32_t>(edge_triangles_.size()));
    i = j;
  }

  // Triangles around each vertex, ascending (counting sort).
  vertex_start_.assign(static_cast<std::size_t>(nv) + 1, 0);
  for (const Triangle& tri : triangles_)
    for (std::int32_t v : tri) ++vertex_start_[static_cast<std::size_t>(v) + 1];
  for (std::size_t v = 0; v < static_cast<std::size_t>(nv); ++v) vertex_start_[v + 1] += vertex_start_[v];
  vertex_triangles_.resize(3 * nt);
  std::vector<std::int32_t> fill(vertex_start_.begin(), vertex_start_.end() - 1);
  for (std::size_t t = 0; t < nt; ++t)
    for (std::int32_t v : triangles_[t])
      vertex_triangles_[static_cast<std::size_t>(fill[static_cast<std::size_t>(v)]++)] = static_cast<std::int32_t>(t);

  grid_ = TriangleGrid(boxes, grid_cell_size_m);
}

namespace {

// Per-query state; lives on the stack of the query.
struct MeshQuery {
  const TriangleMesh& mesh;
  const Vec3& centre;
  double range;
  bool deduplicate;
  std::vector<SurfacePoint>& out;
  std::size_t first;  // where this query's results start in out

  double distance_to(std::int32_t t) const {
    const TriangleMesh::Corners& k = mesh.corners(t);
    return (centre - closest_point_on_triangle(centre, k.a, k.b, k.c).point).norm();
  }
  // A point on a shared edge or vertex is a contact only if no triangle through it is nearer.
  bool locally_nearest(const std::int32_t* begin, const std::int32_t* end, std::int32_t self, double d) const {
    const double limit = d - mesh.coincidence_tolerance();
    for (const std::int32_t* s = begin; s != end; ++s)
      if (*s != self && distance_to(*s) < limit) return false;
    return true;
  }

  void visit(std::int32_t t) {
    // The plane of the triangle is never farther than the triangle: a cheap rejection for most candidates.
    const TriangleMesh::Corners& k = mesh.corners(t);
    const Vec3& n = k.normal;
    if (!(std::abs((centre - k.a).dot(n)) < range)) return;
    const TriangleFoot foot = closest_point_on_triangle(centre, k.a, k.b, k.c);
    const Vec3 w = centre - foot.point;
    const double d = w.norm();
    if (!(d < range)) return;
    SurfacePoint sp{foot.point, n, d, t, SurfaceRegion::face};
    if (foot.on_face()) {
      if (w.dot(n) < 0.0) sp.normal = -n;
    } else {
      sp.region = foot.edge >= 0 ? SurfaceRegion::edge : SurfaceRegion::vertex;
      if (d > 0.0) sp.normal = w / d;
      if (deduplicate) {
        if (foot.edge >= 0) {
          const std::int32_t e = mesh.edge_of(t, foot.edge);
          if (!locally_nearest(mesh.edge_triangles_begin(e), mesh.edge_triangles_end(e), t, d)) return;
        } else {
          const std::int32_t v = mesh.triangles()[static_cast<std::size_t>(t)][static_cast<std::size_t>(foot.vertex)];
          if (!locally_nearest(mesh.vertex_triangles_begin(v), mesh.vertex_triangles_end(v), t, d)) return;
        }
      }
    }
    if (deduplicate) {
      const double tol2 = mesh.coincidence_tolerance() * mesh.coincidence_tolerance();
      for (std::size_t i = first; i < out.size(); ++i)
        if ((out[i].point - sp.point).squaredNorm() <= tol2) {
          if (t < out[i].feature) out[i] = sp;  // the lowest triangle index owns a shared contact
          return;
        }
    }
    out.push_back(sp);
  }

  void finish() {
    // Sort by feature (a handful of entries: insertion sort) so the order never depends on the grid.
    for (std::size_t i = first + 1; i < out.size(); ++i)
      for (std::size_t j = i; j > first && out[j - 1].feature > out[j].feature; --j) std::swap(out[j - 1], out[j]);
  }
};

}  // namespace

void collect_surface_points(const TriangleMesh& mesh, const Vec3& centre, double range_m, std::vector<SurfacePoint>& out,
                            bool deduplicate) {
  MeshQuery q{mesh, centre, range_m, deduplicate, out, out.size()};
  mesh.grid().for_each_candidate(centre, range_m, [&](std::int32_t t) { q.visit(t); });
  q.finish();
}

void collect_surface_points_brute_force(const TriangleMesh& mesh, const Vec3& centre, double range_m,
                                        std::vector<SurfacePoint>& out, bool deduplicate) {
  MeshQuery q{mesh, centre, range_m, deduplicate, out, out.size()};
  for (std::int32_t t = 0; t < mesh.triangle_count(); ++t) q.visit(t);
  q.finish();
}

}  // namespace rollsim::dem::geometry
