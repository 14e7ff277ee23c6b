// The Shape variant: dispatch gives each shape's own answer, and the rotation symmetry the neighbour
// search relies on (a roller spinning about its axis does not move its surface).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dem/geometry/shape.h"
#include "dem/geometry/shape_tessellation.h"
#include "geometry_test_support.h"

namespace rollsim::dem::geometry {
namespace {

using namespace test;  // contacts()

TEST(GeometryShape, DispatchMatchesTheShapeItself) {
  const Cylinder roller = Cylinder::solid(0.065, 0.6);
  const Shape shapes[] = {InfinitePlane(Vec3(0, 0, 0.1), Vec3::UnitZ()),
                          RectanglePlate(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 0.22, 0.2),
                          Box::open_top(Vec3(0.2, 0.175, 0.2)), roller,
                          Frustum::solid(0.225, -0.08, 0.0, 0.08), tessellate(roller, 0.5e-3)};
  const Vec3 c(0.06, 0.03, 0.19);
  for (const Shape& s : shapes) {
    std::vector<SurfacePoint> via_variant;
    collect_surface_points(s, c, 0.15, via_variant);
    const auto direct = std::visit([&](const auto& shape) { return contacts(shape, c, 0.15); }, s);
    ASSERT_EQ(via_variant.size(), direct.size()) << "alternative " << s.index();
    ASSERT_FALSE(direct.empty()) << "alternative " << s.index();
    for (size_t k = 0; k < direct.size(); ++k) {
      EXPECT_EQ(via_variant[k].feature, direct[k].feature);
      EXPECT_EQ(via_variant[k].distance, direct[k].distance);
    }
    const double r = bounding_radius(s);
    EXPECT_EQ(r, std::visit([](const auto& shape) { return bounding_radius(shape); }, s));
    EXPECT_GT(r, 0.0);
  }
  EXPECT_EQ(bounding_radius(shapes[0]), std::numeric_limits<double>::infinity());
  EXPECT_NEAR(bounding_radius(shapes[5]), std::hypot(0.065, 0.3), 1e-12);  // mesh vertices lie on the rims
  EXPECT_EQ(bounding_box(shapes[3]).upper, Vec3(0.065, 0.065, 0.3));
}

TEST(GeometryShape, BoundingBoxHelpers) {
  Aabb b;
  EXPECT_TRUE(b.empty());
  b.extend(Vec3(1, 2, 3));
  b.extend(Vec3(-1, 0, 4));
  EXPECT_FALSE(b.empty());
  EXPECT_TRUE(b.contains(Vec3(0, 1, 3.5)));
  EXPECT_FALSE(b.contains(Vec3(0, 1, 2.9)));
  const Aabb grown = b.expanded(0.5);
  EXPECT_EQ(grown.lower, Vec3(-1.5, -0.5, 2.5));
  EXPECT_TRUE(grown.overlaps(Aabb{Vec3(1.4, 2.4, 4.4), Vec3(9, 9, 9)}));
  EXPECT_FALSE(b.overlaps(Aabb{Vec3(1.4, 2.4, 4.4), Vec3(9, 9, 9)}));
}

TEST(GeometryShape, RotationSymmetry) {
  const Vec3 z = Vec3::UnitZ(), tilted = Vec3(0, 1e-3, 1).normalized();
  EXPECT_TRUE(is_rotation_symmetric(Shape(Cylinder::solid(0.065, 0.6)), z));
  EXPECT_TRUE(is_rotation_symmetric(Shape(Cylinder::solid(0.065, 0.6)), -2.0 * z));
  EXPECT_FALSE(is_rotation_symmetric(Shape(Cylinder::solid(0.065, 0.6)), tilted));
  EXPECT_TRUE(is_rotation_symmetric(Shape(Frustum::solid(0.225, 0, 0, 0.16)), z));
  EXPECT_TRUE(is_rotation_symmetric(Shape(InfinitePlane(Vec3(0, 0, 1), Vec3(0, 1, 1))), Vec3(0, 2, 2)));
  EXPECT_FALSE(is_rotation_symmetric(Shape(InfinitePlane()), Vec3::UnitX()));
  EXPECT_FALSE(is_rotation_symmetric(Shape(Box(Vec3::Constant(1))), z));
  EXPECT_FALSE(is_rotation_symmetric(Shape(tessellate(Cylinder::solid(0.065, 0.6), 0.5e-3)), z));  // facets move
  EXPECT_FALSE(is_rotation_symmetric(Shape(Cylinder::solid(0.065, 0.6)), Vec3::Zero()));
}

}  // namespace
}  // namespace rollsim::dem::geometry
