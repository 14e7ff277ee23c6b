#pragma once
// Small helpers shared by the geometry tests.
#include <gtest/gtest.h>

#include <vector>

#include "dem/geometry/surface_point.h"

namespace rollsim::dem::geometry::test {

// One query into a fresh vector.
template <class S>
std::vector<SurfacePoint> contacts(const S& shape, const Vec3& centre, double range, bool deduplicate = true) {
  std::vector<SurfacePoint> out;
  collect_surface_points(shape, centre, range, out, deduplicate);
  return out;
}

// Every result must satisfy centre = point + distance * normal with a unit normal.
inline void expect_consistent(const std::vector<SurfacePoint>& points, const Vec3& centre, double tol = 1e-12) {
  for (const SurfacePoint& p : points) {
    EXPECT_NEAR(p.normal.norm(), 1.0, 1e-12);
    EXPECT_LE((p.point + p.distance * p.normal - centre).norm(), tol) << "feature " << p.feature;
  }
}

inline void expect_vec_near(const Vec3& actual, const Vec3& expected, double tol) {
  EXPECT_LE((actual - expected).norm(), tol) << "actual (" << actual.transpose() << ") expected ("
                                             << expected.transpose() << ")";
}

// Exactly one contact, with these values (to tol, m).
inline void expect_single(const std::vector<SurfacePoint>& points, std::int32_t feature, SurfaceRegion region,
                          double distance, const Vec3& point, const Vec3& normal, double tol = 1e-15) {
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].feature, feature);
  EXPECT_EQ(points[0].region, region);
  EXPECT_NEAR(points[0].distance, distance, tol);
  expect_vec_near(points[0].point, point, tol);
  expect_vec_near(points[0].normal, normal, 10 * tol);
}

}  // namespace rollsim::dem::geometry::test
