// Triangle mesh walls: closest point and region per triangle (Ericson 5.1.5), one contact at shared
// edges and vertices (lowest triangle index), the grid against brute force, and the mesh of a box
// against the analytic box.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>

#include "dem/geometry/box.h"
#include "dem/geometry/closest_point_triangle.h"
#include "dem/geometry/mesh_cleanup.h"
#include "dem/geometry/shape_tessellation.h"
#include "dem/geometry/triangle_mesh.h"
#include "geometry_test_support.h"

namespace rollsim::dem::geometry {
namespace {

using namespace test;  // contacts(), expect_*()

const Vec3 kA(0, 0, 0), kB(1, 0, 0), kC(0, 1, 0);

TEST(GeometryClosestPointTriangle, EveryVoronoiRegion) {
  const auto foot = [](const Vec3& p) { return closest_point_on_triangle(p, kA, kB, kC); };
  TriangleFoot f = foot(Vec3(0.2, 0.3, 0.5));
  EXPECT_TRUE(f.on_face());
  expect_vec_near(f.point, Vec3(0.2, 0.3, 0), 1e-15);
  f = foot(Vec3(0.5, -0.3, 0.4));
  EXPECT_EQ(f.edge, 0);
  expect_vec_near(f.point, Vec3(0.5, 0, 0), 1e-15);
  f = foot(Vec3(1, 1, 0.2));
  EXPECT_EQ(f.edge, 1);
  expect_vec_near(f.point, Vec3(0.5, 0.5, 0), 1e-15);
  f = foot(Vec3(-0.2, 0.6, 0));
  EXPECT_EQ(f.edge, 2);
  expect_vec_near(f.point, Vec3(0, 0.6, 0), 1e-15);
  f = foot(Vec3(-0.3, -0.4, 0));
  EXPECT_EQ(f.vertex, 0);
  f = foot(Vec3(1.5, -0.1, 0.3));
  EXPECT_EQ(f.vertex, 1);
  f = foot(Vec3(-0.1, 1.3, 0));
  EXPECT_EQ(f.vertex, 2);
  expect_vec_near(f.point, kC, 0);
}

TEST(GeometryTriangleMesh, SingleTriangleIsDoubleSided) {
  const TriangleMesh tri({kA, kB, kC}, {{0, 1, 2}});
  expect_single(contacts(tri, Vec3(0.2, 0.3, 0.004), 0.005), 0, SurfaceRegion::face, 0.004, Vec3(0.2, 0.3, 0),
                Vec3::UnitZ());
  expect_single(contacts(tri, Vec3(0.2, 0.3, -0.004), 0.005), 0, SurfaceRegion::face, 0.004, Vec3(0.2, 0.3, 0),
                -Vec3::UnitZ());
  expect_single(contacts(tri, Vec3(1.003, -0.004, 0), 0.006), 0, SurfaceRegion::vertex, 0.005, kB,
                Vec3(0.6, -0.8, 0), 1e-14);
  EXPECT_EQ(tri.open_edge_count(), 3);
  EXPECT_FALSE(tri.is_closed());
}

// A flat square sheet of n x n cells, two triangles each, in z = 0 over [0, n]^2 (1 m cells).
TriangleMesh flat_sheet(int n) {
  std::vector<Vec3> v;
  std::vector<Triangle> t;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) v.emplace_back(i, j, 0);
  const auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      t.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      t.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return TriangleMesh(std::move(v), std::move(t));
}

TEST(GeometryTriangleMesh, SharedVertexAndEdgeGiveExactlyOneContact) {
  const TriangleMesh sheet = flat_sheet(4);
  // Cell (i, j) holds triangles 2 (4 j + i) (lower right) and 2 (4 j + i) + 1 (upper left). Whether the
  // single contact is labelled face, edge or vertex there is round-off; its owner is not.
  const auto expect_one = [&](const Vec3& c, std::int32_t owner, const Vec3& point) {
    auto r = contacts(sheet, c, 0.5);
    ASSERT_EQ(r.size(), 1u) << "at " << c.transpose();
    EXPECT_EQ(r[0].feature, owner);
    EXPECT_NEAR(r[0].distance, std::abs(c.z()), 1e-15);
    expect_vec_near(r[0].point, point, 1e-15);
    expect_vec_near(r[0].normal, c.z() > 0 ? Vec3::UnitZ() : Vec3(-Vec3::UnitZ()), 1e-15);
  };
  // Above vertex (2, 2), shared by triangles 10, 11, 13, 18, 20, 21.
  expect_one(Vec3(2, 2, 0.3), 10, Vec3(2, 2, 0));
  // Above the diagonal of cell (1, 0), shared by triangles 2 and 3.
  expect_one(Vec3(1.5, 0.5, 0.2), 2, Vec3(1.5, 0.5, 0));
  // Below the edge x = 2, 0 < y < 1, shared by triangles 2 and 5.
  expect_one(Vec3(2, 0.25, -0.1), 2, Vec3(2, 0.25, 0));
  // Without deduplication every triangle within range is a candidate.
  EXPECT_EQ(contacts(sheet, Vec3(2, 2, 0.3), 0.5, false).size(), 6u);
}

TEST(GeometryTriangleMesh, FlatSheetAlwaysGivesOneContactAbove) {
  const TriangleMesh sheet = flat_sheet(5);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> xy(0.0, 5.0), z(-0.4, 0.4);
  // Queries exactly above vertices and edges too: those are where double counting would happen.
  std::uniform_int_distribution<int> grid(0, 10);
  for (int i = 0; i < 4000; ++i) {
    Vec3 c(xy(rng), xy(rng), z(rng));
    if (i % 2) c.x() = 0.5 * grid(rng);
    if (i % 3 == 0) c.y() = 0.5 * grid(rng);
    auto r = contacts(sheet, c, 0.5);
    ASSERT_EQ(r.size(), 1u) << "at " << c.transpose();
    EXPECT_NEAR(r[0].distance, std::abs(c.z()), 1e-14);
    expect_vec_near(r[0].point, Vec3(c.x(), c.y(), 0), 1e-14);
  }
}

TEST(GeometryTriangleMesh, BoxMeshMatchesTheAnalyticBox) {
  // The same contacts (points and distances) from the tessellated box as from the analytic one: inner
  // corners give a contact per face, outer edges and corners one, faces split by a diagonal still one.
  for (const Box& box : {Box(Vec3(0.2, 0.175, 0.2)), Box::open_top(Vec3(0.2, 0.175, 0.2))}) {
    const TriangleMesh mesh = tessellate(box);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-0.24, 0.24);
    std::uniform_int_distribution<int> snap(0, 4);
    const double levels[5] = {-0.2, -0.175, 0.0, 0.175, 0.2};
    for (int i = 0; i < 4000; ++i) {
      Vec3 c(u(rng), u(rng), u(rng));
      // On a face plane now and then, and on an edge's line or a corner's too.
      if (i % 4 == 0) c[i % 3] = levels[snap(rng)];
      if (i % 8 == 0) c[(i + 1) % 3] = levels[snap(rng)];
      auto a = contacts(box, c, 0.03), m = contacts(mesh, c, 0.03);
      ASSERT_EQ(a.size(), m.size()) << "at " << c.transpose();
      for (const SurfacePoint& p : a) {  // its counterpart: the mesh contact at the same point
        const auto q = std::min_element(m.begin(), m.end(), [&](const SurfacePoint& x, const SurfacePoint& y) {
          return (x.point - p.point).norm() < (y.point - p.point).norm();
        });
        EXPECT_NEAR(p.distance, q->distance, 1e-14);
        expect_vec_near(p.point, q->point, 1e-14);
        if (p.distance > 0) expect_vec_near(p.normal, q->normal, 1e-12);  // in the face: either side
      }
    }
  }
}

TEST(GeometryTriangleMesh, GridFindsTheSameAsBruteForce) {
  const TriangleMesh meshes[] = {tessellate(Cylinder::solid(0.065, 0.6), 0.2e-3),
                                 tessellate(Frustum::shell(0.225, -0.08, 0.05, 0.08, true, false), 1e-3),
                                 flat_sheet(6)};
  std::mt19937 rng(17);
  for (const TriangleMesh& mesh : meshes) {
    const Aabb b = mesh.bounds().expanded(0.05);
    std::uniform_real_distribution<double> ux(b.lower.x(), b.upper.x()), uy(b.lower.y(), b.upper.y()),
        uz(b.lower.z(), b.upper.z()), ur(0.0, 0.03);
    EXPECT_LT(mesh.grid().entry_count(), 32u * static_cast<size_t>(mesh.triangle_count()) + 64u);
    for (int i = 0; i < 1500; ++i) {
      const Vec3 c(ux(rng), uy(rng), uz(rng));
      const double range = ur(rng);
      for (bool dedupe : {true, false}) {
        std::vector<SurfacePoint> grid, brute;
        collect_surface_points(mesh, c, range, grid, dedupe);
        collect_surface_points_brute_force(mesh, c, range, brute, dedupe);
        ASSERT_EQ(grid.size(), brute.size());
        for (size_t k = 0; k < grid.size(); ++k) {
          EXPECT_EQ(grid[k].feature, brute[k].feature);
          EXPECT_EQ(grid[k].point, brute[k].point);
          EXPECT_EQ(grid[k].distance, brute[k].distance);
        }
      }
    }
  }
}

TEST(GeometryTriangleMesh, TopologyCounts) {
  const TriangleMesh closed = tessellate(Box(Vec3(1, 1, 1)));
  EXPECT_TRUE(closed.is_closed());
  EXPECT_EQ(closed.edge_count(), 18);
  EXPECT_EQ(tessellate(Box::open_top(Vec3(1, 1, 1))).open_edge_count(), 4);
  // An outward tetrahedron, then the same with its base flipped: the base's three edges now run the same
  // way in both of their triangles.
  std::vector<Vec3> v{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const TriangleMesh good(v, {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}});
  EXPECT_TRUE(good.is_closed());
  const TriangleMesh bad(v, {{0, 1, 2}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}});
  EXPECT_EQ(bad.misoriented_edge_count(), 3);
  EXPECT_FALSE(bad.is_closed());
  // Three sheets hinged on one edge.
  const TriangleMesh fan({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}}, {{0, 1, 2}, {0, 1, 3}, {0, 1, 4}});
  EXPECT_EQ(fan.non_manifold_edge_count(), 1);
}

TEST(GeometryTriangleMesh, ConstructorRejectsBadInput) {
  EXPECT_THROW(TriangleMesh({kA, kB, kC}, {}), std::invalid_argument);
  EXPECT_THROW(TriangleMesh({kA, kB, kC}, {{0, 1, 3}}), std::invalid_argument);
  EXPECT_THROW(TriangleMesh({kA, kB, Vec3(2, 0, 0)}, {{0, 1, 2}}), std::invalid_argument);  // collinear
  EXPECT_THROW(TriangleMesh({kA, kB, Vec3(0, NAN, 0)}, {{0, 1, 2}}), std::invalid_argument);
}

TEST(GeometryMeshCleanup, WeldsSoupAndDropsDegenerateAndRepeatedTriangles) {
  // A tetrahedron as STL stores it (12 corners), plus a zero-area sliver and a repeated face.
  const Vec3 p[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  std::vector<Vec3> v;
  std::vector<Triangle> t;
  for (const auto& f : faces) {
    const std::int32_t base = static_cast<std::int32_t>(v.size());
    for (int k : f) v.push_back(p[k]);
    t.push_back({base, base + 1, base + 2});
  }
  v.push_back(Vec3(0.5, 0, 0));
  t.push_back({0, 2, 12});  // (0,0,0), (1,0,0), (0.5,0,0): collinear
  t.push_back({3, 4, 5});   // the second face again
  const MeshCleanupReport r = clean_triangle_soup(v, t);
  EXPECT_EQ(r.welded_vertices, 8);
  EXPECT_EQ(r.degenerate_triangles, 1);
  EXPECT_EQ(r.duplicate_triangles, 1);
  EXPECT_EQ(r.unused_vertices, 1);
  EXPECT_EQ(v.size(), 4u);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_TRUE(TriangleMesh(v, t).is_closed());
}

}  // namespace
}  // namespace rollsim::dem::geometry
