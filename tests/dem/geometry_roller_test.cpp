// Parametric rollers: the seedbed finisher's forming cone roller and pressure roller as named examples,
// mesh against analytic shape within the chord tolerance, hollow drums, ribs and lugs, spec errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "dem/geometry/roller_geometry.h"
#include "dem/geometry/shape_tessellation.h"
#include "geometry_test_support.h"

namespace rollsim::dem::geometry {
namespace {

using namespace test;  // contacts(), expect_*()

constexpr double kPi = std::numbers::pi;
constexpr double kSteel = 7850.0;  // kg/m^3, the paper's steel

// The paper's forming cone roller: large-end diameter 450 mm, "cone inclination angle" 55 degrees read
// as the half-angle between generatrix and axis (docs/geometry.md says why). The paper gives no
// small-end diameter, so it runs to the apex: 0.225 / tan 55 = 157.5 mm long.
RollerSpec forming_cone_roller() { return {.kind = RollerKind::cone, .radius_m = 0.225, .half_angle_deg = 55.0}; }

// The paper's pressure roller: outer diameter 130 mm. Its length is not given; 0.6 m is assumed here.
RollerSpec pressure_roller() { return {.kind = RollerKind::cylinder, .radius_m = 0.065, .length_m = 0.6}; }

// Smallest distance from c to the shape's surface (unsigned), from a query with a generous range.
double surface_distance(const Shape& shape, const Vec3& c) {
  std::vector<SurfacePoint> out;
  collect_surface_points(shape, c, 10.0, out);
  double d = 1e9;
  for (const auto& p : out) d = std::min(d, std::abs(p.distance));
  return d;
}

// The mesh lies within the chord tolerance of the analytic surface everywhere around it.
void expect_mesh_within_tolerance(const RollerGeometry& g, double tol, int seed) {
  ASSERT_TRUE(g.analytic.has_value());
  const Shape mesh(g.surface);
  const Aabb box = bounding_box(*g.analytic).expanded(0.02);
  std::mt19937 rng(static_cast<unsigned>(seed));
  std::uniform_real_distribution<double> ux(box.lower.x(), box.upper.x()), uy(box.lower.y(), box.upper.y()),
      uz(box.lower.z(), box.upper.z());
  double worst = 0.0;
  for (int i = 0; i < 1500; ++i) {
    const Vec3 c(ux(rng), uy(rng), uz(rng));
    worst = std::max(worst, std::abs(surface_distance(mesh, c) - surface_distance(*g.analytic, c)));
  }
  EXPECT_LE(worst, tol * (1 + 1e-9));
  EXPECT_GT(worst, 0.05 * tol);  // the test does see the chords
}

TEST(GeometryRoller, FormingConeRoller) {
  const RollerSpec spec = forming_cone_roller();
  validate(spec);
  EXPECT_NEAR(roller_length_m(spec), 0.225 / std::tan(55.0 * kPi / 180.0), 1e-15);
  EXPECT_NEAR(roller_length_m(spec), 0.15755, 1e-5);
  const RollerGeometry g = build_roller(spec, kSteel);
  ASSERT_TRUE(g.analytic.has_value());
  const Frustum& cone = std::get<Frustum>(*g.analytic);
  EXPECT_NEAR(cone.half_angle_rad(), 55.0 * kPi / 180.0, 1e-14);
  EXPECT_EQ(cone.r1_m, 0.0);
  EXPECT_EQ(cone.r0_m, 0.225);
  EXPECT_TRUE(g.surface.is_closed());
  expect_mesh_within_tolerance(g, spec.chord_tolerance_m, 1);
  // Solid steel: m = rho pi r^2 h / 3 = 65.7 kg, centre of mass h/4 above the large end.
  const double h = roller_length_m(spec);
  EXPECT_NEAR(g.mass.mass_kg, kSteel * kPi * 0.225 * 0.225 * h / 3.0, 1e-9);
  EXPECT_NEAR(g.mass.centre_of_mass_m.z(), -0.5 * h + 0.25 * h, 1e-15);
  EXPECT_TRUE(is_rotation_symmetric(g.wall_shape(), Vec3::UnitZ()));
}

TEST(GeometryRoller, HollowConeCavityIsOneWallInside) {
  RollerSpec spec = forming_cone_roller();
  spec.wall_thickness_m = 0.006;
  const std::optional<Frustum> cavity = roller_cavity(spec);
  ASSERT_TRUE(cavity.has_value());
  EXPECT_EQ(cavity->r1_m, 0.0);  // closes in its own apex, inside the outer one
  const Shape outer = *build_roller(spec, kSteel).analytic;
  // Points on the cavity's lateral surface and its base are 6 mm deep in the outer solid.
  for (double f : {0.1, 0.5, 0.9}) {
    const double z = cavity->z0_m + f * (cavity->z1_m - cavity->z0_m);
    const double r = cavity->r0_m + f * (cavity->r1_m - cavity->r0_m);
    EXPECT_NEAR(surface_distance(outer, Vec3(0, r, z)), 0.006, 1e-12);
  }
  EXPECT_NEAR(surface_distance(outer, Vec3(0.05, 0, cavity->z0_m)), 0.006, 1e-15);
  // The closed form (outer cone minus cavity cone) against the mesh of the same hollow body: the outer
  // surface and the cavity's surface turned inside out, finely tessellated.
  const MassProperties hollow = build_roller(spec, kSteel).mass;
  const TriangleMesh out_mesh = tessellate(std::get<Frustum>(outer), 0.05e-3), in_mesh = tessellate(*cavity, 0.05e-3);
  std::vector<Vec3> v = out_mesh.vertices();
  std::vector<Triangle> t = out_mesh.triangles();
  const std::int32_t base = static_cast<std::int32_t>(v.size());
  v.insert(v.end(), in_mesh.vertices().begin(), in_mesh.vertices().end());
  for (const Triangle& k : in_mesh.triangles()) t.push_back({base + k[0], base + k[2], base + k[1]});
  const MassProperties meshed = mesh_mass_properties(TriangleMesh(v, t), kSteel);
  EXPECT_NEAR(hollow.mass_kg, meshed.mass_kg, 0.005 * hollow.mass_kg);
  EXPECT_NEAR(hollow.centre_of_mass_m.z(), meshed.centre_of_mass_m.z(), 0.005 * roller_length_m(spec));
  EXPECT_NEAR(hollow.inertia_kg_m2(2, 2), meshed.inertia_kg_m2(2, 2), 0.005 * hollow.inertia_kg_m2(2, 2));
  EXPECT_NEAR(hollow.inertia_kg_m2(0, 0), meshed.inertia_kg_m2(0, 0), 0.005 * hollow.inertia_kg_m2(0, 0));
}

TEST(GeometryRoller, PressureRollerSolidAndHollow) {
  const RollerGeometry g = build_roller(pressure_roller(), kSteel);
  EXPECT_TRUE(std::holds_alternative<Cylinder>(*g.analytic));
  EXPECT_TRUE(g.surface.is_closed());
  expect_mesh_within_tolerance(g, pressure_roller().chord_tolerance_m, 2);
  // rho pi r^2 L = 7850 * pi * 0.065^2 * 0.6 = 62.52 kg.
  EXPECT_NEAR(g.mass.mass_kg, 62.517, 0.0005);
  EXPECT_NEAR(g.mass.inertia_kg_m2(2, 2), 0.5 * g.mass.mass_kg * 0.065 * 0.065, 1e-12);
  // A 5 mm drum with 5 mm end plates: rho pi (R^2 L - (R - t)^2 (L - 2t)) = 10.14 kg.
  RollerSpec drum = pressure_roller();
  drum.wall_thickness_m = 0.005;
  const double expected = kSteel * kPi * (0.065 * 0.065 * 0.6 - 0.06 * 0.06 * 0.59);
  EXPECT_NEAR(build_roller(drum, kSteel).mass.mass_kg, expected, 1e-9);
  EXPECT_NEAR(expected, 10.14, 0.005);
}

// Cross-section of a flat-topped block of width w standing h proud of a circle of radius r, measured at
// its centre line: w (r + h) minus the part of the circle's disc under it.
double block_area(double r, double h, double w) {
  return w * (r + h) - (0.5 * w * std::sqrt(r * r - 0.25 * w * w) + r * r * std::asin(0.5 * w / r));
}

TEST(GeometryRoller, RibbedPressureRoller) {
  RollerSpec spec = pressure_roller();
  spec.ribs = {12, 0.008, 0.010};
  const RollerGeometry g = build_roller(spec, kSteel);
  EXPECT_FALSE(g.analytic.has_value());
  EXPECT_TRUE(g.surface.is_closed());
  EXPECT_FALSE(is_rotation_symmetric(g.wall_shape(), Vec3::UnitZ()));
  const double expected = kSteel * 0.6 * (kPi * 0.065 * 0.065 + 12 * block_area(0.065, 0.008, 0.010));
  std::printf("ribbed roller: %d triangles, %.4f kg, %+.3f%% from the exact block area\n", g.surface.triangle_count(),
              g.mass.mass_kg, 100 * (g.mass.mass_kg / expected - 1));
  EXPECT_NEAR(g.mass.mass_kg, expected, 0.002 * expected);
  EXPECT_NEAR(g.mass.centre_of_mass_m.norm(), 0.0, 1e-12);  // twelve ribs: still balanced
  // Above rib 0's flat top (centred on +x, 73 mm out): 2 mm away, normal radial.
  auto top = contacts(g.surface, Vec3(0.075, 0.0, 0.1), 0.003);
  ASSERT_EQ(top.size(), 1u);
  EXPECT_NEAR(top[0].distance, 0.002, 1e-12);
  expect_vec_near(top[0].point, Vec3(0.073, 0, 0.1), 1e-12);
  expect_vec_near(top[0].normal, Vec3::UnitX(), 1e-12);
  // Beside the rib, 1 mm from its side wall (the plane y = 5 mm) half-way up: the wall.
  auto side = contacts(g.surface, Vec3(0.069, 0.006, -0.2), 0.003);
  ASSERT_EQ(side.size(), 1u);
  EXPECT_NEAR(side[0].distance, 0.001, 1e-12);
  expect_vec_near(side[0].normal, Vec3::UnitY(), 1e-12);
}

TEST(GeometryRoller, LuggedRollers) {
  RollerSpec spec = pressure_roller();
  spec.lugs = {8, 3, 0.01, 0.012, 0.1};
  const RollerGeometry g = build_roller(spec, kSteel);
  EXPECT_TRUE(g.surface.is_closed());
  const double expected = kSteel * (kPi * 0.065 * 0.065 * 0.6 + 24 * 0.1 * block_area(0.065, 0.01, 0.012));
  std::printf("lugged roller: %d triangles, %.4f kg, %+.3f%% from the exact block area\n", g.surface.triangle_count(),
              g.mass.mass_kg, 100 * (g.mass.mass_kg / expected - 1));
  EXPECT_NEAR(g.mass.mass_kg, expected, 0.002 * expected);
  // Lug 0 of the middle row is centred on +x at z = 0, its top at 75 mm; between rows only the drum.
  auto on_lug = contacts(g.surface, Vec3(0.077, 0, 0.0), 0.003);
  ASSERT_EQ(on_lug.size(), 1u);
  EXPECT_NEAR(on_lug[0].distance, 0.002, 1e-12);
  auto between = contacts(g.surface, Vec3(0.067, 0, 0.1), 0.003);
  ASSERT_EQ(between.size(), 1u);
  EXPECT_GE(between[0].distance, 0.002);  // the drum's chords lie inside the circle by at most the tolerance
  EXPECT_LE(between[0].distance, 0.002 + spec.chord_tolerance_m);

  const RollerSpec frustum{.kind = RollerKind::frustum,
                           .radius_m = 0.2,
                           .small_end_radius_m = 0.15,
                           .length_m = 0.3,
                           .wall_thickness_m = 0.008,
                           .lugs = {10, 2, 0.015, 0.02, 0.08}};
  const RollerGeometry f = build_roller(frustum, kSteel);
  EXPECT_TRUE(f.surface.is_closed());
  const double plain = plain_roller_mass_properties(frustum, kSteel).mass_kg;
  const double lug_mass = kSteel * 20 * 0.08 * 0.02 * 0.015;  // about: width x height x length
  EXPECT_NEAR(f.mass.mass_kg - plain, lug_mass, 0.05 * lug_mass);
}

TEST(GeometryRoller, SpecErrorsNameTheirKey) {
  const auto key_of = [](const RollerSpec& s) -> std::string {
    try {
      validate(s);
    } catch (const RollerSpecError& e) {
      return e.key();
    }
    return "";
  };
  EXPECT_EQ(key_of(pressure_roller()), "");
  RollerSpec s = pressure_roller();
  s.radius_m = -1;
  EXPECT_EQ(key_of(s), "radius_m");
  s = forming_cone_roller();
  s.ribs = {6, 0.01, 0.01};
  EXPECT_EQ(key_of(s), "ribs");
  s = forming_cone_roller();
  s.length_m = 0.2;
  EXPECT_EQ(key_of(s), "half_angle_deg");  // disagrees with the angle
  s.kind = RollerKind::frustum;
  s.half_angle_deg = 0;
  s.small_end_radius_m = 0.3;
  EXPECT_EQ(key_of(s), "small_end_radius_m");
  s = pressure_roller();
  s.wall_thickness_m = 0.07;
  EXPECT_EQ(key_of(s), "wall_thickness_m");
  s = pressure_roller();
  s.ribs = {40, 0.005, 0.012};
  EXPECT_EQ(key_of(s), "ribs.count");
  s = pressure_roller();
  s.lugs = {8, 3, 0.01, 0.012, 0.2};
  EXPECT_EQ(key_of(s), "lugs.length_m");
  s.lugs = {8, 3, 0.01, 0.012, 0.1};
  s.ribs = {4, 0.01, 0.01};
  EXPECT_EQ(key_of(s), "lugs");
  EXPECT_THROW(roller_kind_from_name("barrel"), RollerSpecError);
  EXPECT_EQ(roller_kind_from_name(roller_kind_name(RollerKind::frustum)), RollerKind::frustum);
  EXPECT_THROW(build_roller(pressure_roller(), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace rollsim::dem::geometry
