// The scene reader and compiler in process: keys land where they belong in the SceneSpec and in the
// dem::Model and State, defaults are the documented ones, errors found while compiling still point at
// their key, and the shipped scenes (scenes/default.yaml, scenes/examples/) compile.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include <fmt/format.h>

#include "app/run_driver.h"
#include "app/scene_compiler.h"
#include "app/scene_spec.h"
#include "dem/io/lammps_data_writer.h"
#include "tests/app/tiny_scene.h"
#include "tests/support/scratch_dir.h"

namespace rollsim::app {
namespace {

namespace fs = std::filesystem;
using dem::Vec3;

class SceneCompiler : public ::testing::Test {
 protected:
  SceneCompiler() { test::write_lid_stl(dir_ / "lid.stl"); }

  SceneSpec read(const std::string& text, const std::vector<std::string>& overrides = {}) {
    YamlDocument doc = YamlDocument::from_string(text, "scene.yaml", dir_.path());
    doc.apply_overrides(overrides);
    return read_scene(doc);
  }
  // The SceneError of reading and compiling `text`.
  SceneError error_of(const std::string& text) {
    try {
      compile(read(text));
    } catch (const SceneError& e) {
      return e;
    }
    ADD_FAILURE() << "no SceneError";
    return SceneError("", 0, 0, "", "");
  }

  test::ScratchDir dir_;
};

TEST_F(SceneCompiler, KeysLandInTheSpecWithTheirDefaults) {
  const SceneSpec spec = read(test::tiny_scene());
  EXPECT_EQ(spec.name, "tiny");
  EXPECT_EQ(spec.seed, 5u);
  EXPECT_EQ(spec.time.step_s, 1e-4);
  EXPECT_EQ(spec.time.duration_s, 0.004);
  EXPECT_FALSE(spec.time.stop_when.has_value());
  EXPECT_EQ(spec.gravity, Vec3(0, 0, -9.81));  // default
  EXPECT_EQ(spec.domain_hi, Vec3(0.06, 0.06, 0.08));
  EXPECT_FALSE(spec.skin_m.has_value());
  EXPECT_EQ(spec.law.rolling, dem::RollingPart::ConstantDirectionalTorque);  // dem::ContactLaw's default
  ASSERT_EQ(spec.materials.size(), 2u);
  EXPECT_EQ(spec.materials[1].material.name, "steel");
  EXPECT_EQ(spec.materials[1].material.shear_modulus_Pa, 7.0e10);
  ASSERT_EQ(spec.interactions.size(), 2u);
  EXPECT_EQ(spec.interactions[1].properties.friction_rolling, 0.15);
  EXPECT_EQ(spec.interactions[1].properties.surface_energy_J_m2, 0.0);
  ASSERT_EQ(spec.walls.size(), 2u);
  const auto& box = std::get<dem::geometry::Box>(spec.walls[0].shape);
  EXPECT_EQ(box.half_extents, Vec3(0.025, 0.025, 0.035));
  EXPECT_FALSE(box.face_enabled[dem::geometry::box_plus_z]);
  EXPECT_TRUE(box.face_enabled[dem::geometry::box_minus_z]);
  EXPECT_EQ(spec.walls[0].torque_reference, spec.walls[0].position);  // default: the wall's position
  EXPECT_EQ(spec.walls[0].motion.kind, dem::WallMotion::Kind::Fixed);
  EXPECT_EQ(std::get<MeshFileSpec>(spec.walls[1].shape).scale_to_m, 0.001);
  const auto& fill = std::get<FillSourceSpec>(spec.particles[0]);
  EXPECT_EQ(fill.request.seed, 5u);  // the scene's seed (plus the source's index, 0)
  EXPECT_EQ(fill.request.count, 40);
  EXPECT_FALSE(fill.request.by_volume);
  EXPECT_EQ(spec.output.snapshot_interval_s, 1e-3);
  EXPECT_EQ(spec.output.fields, snapshot_field_names());  // all eight by default
}

TEST_F(SceneCompiler, CompilesMaterialsPairsWallsAndParticles) {
  const CompiledScene c = compile(read(test::tiny_scene()));
  const dem::Model& m = c.model;
  EXPECT_EQ(m.materials.size(), 2u);
  EXPECT_EQ(m.interactions.get(0, 1).restitution, 0.40);
  EXPECT_EQ(m.interactions.get(1, 0).friction_static, 0.51);
  EXPECT_FALSE(m.interactions.has(1, 1));  // steel never meets steel
  EXPECT_EQ(m.time_step_s, 1e-4);
  ASSERT_EQ(m.walls.size(), 2u);
  EXPECT_EQ(m.walls[1].material, 1);
  // The lid mesh, read in mm and scaled to m.
  const auto& lid = std::get<dem::geometry::TriangleMesh>(m.walls[1].shape);
  EXPECT_EQ(lid.triangle_count(), 2);
  EXPECT_NEAR(lid.bounds().upper.x(), 0.05, 1e-15);
  // 40 spheres with ids 1..40 inside the fill region, not overlapping.
  const dem::Particles& p = c.state.particles;
  ASSERT_EQ(p.size(), 40u);
  std::set<dem::ParticleId> ids(p.id.begin(), p.id.end());
  EXPECT_EQ(*ids.begin(), 1);
  EXPECT_EQ(*ids.rbegin(), 40);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.radius[i], 0.005);
    EXPECT_GE(p.position[i].z() - p.radius[i], 0.01 - 1e-15);
    EXPECT_LE(p.position[i].x() + p.radius[i], 0.05 + 1e-15);
    for (std::size_t j = 0; j < i; ++j) EXPECT_GE((p.position[i] - p.position[j]).norm(), 0.01 - 1e-12);
  }
  EXPECT_NEAR(c.limits.rayleigh_time_s, std::numbers::pi * 0.005 * std::sqrt(2680 / 1.2e6) / (0.1631 * 0.38 + 0.8766),
              1e-15);
}

TEST_F(SceneCompiler, WallPoseOrientationAndMotion) {
  const SceneSpec spec = read(test::tiny_scene(
      {{27, "    position: [0, 0, 0.07]\n"
            "    orientation: {axis_angle_deg: [1, 0, 0, 90]}\n"
            "    motion: {velocity_m_s: [0.5, 0, 0], angular_velocity_rad_s: [0, 2, 0], start_s: 0.001, stop_s: 0.003}\n"
            "    torque_reference: [0, 0.1, 0]"}}));
  const WallSpec& lid = spec.walls[1];
  EXPECT_TRUE(lid.orientation.isApprox(dem::Quat(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitX()))));
  EXPECT_EQ(lid.motion.kind, dem::WallMotion::Kind::Kinematic);
  EXPECT_EQ(lid.motion.velocity, Vec3(0.5, 0, 0));
  EXPECT_EQ(lid.motion.rotation_centre, lid.position);  // default: the wall's position
  EXPECT_EQ(lid.motion.start_time_s, 0.001);
  EXPECT_EQ(lid.motion.stop_time_s, 0.003);
  EXPECT_EQ(lid.torque_reference, Vec3(0, 0.1, 0));
  const SceneSpec q = read(test::tiny_scene({{27, "    orientation: {quaternion: [0, 0, 0, 2]}"}}));
  EXPECT_TRUE(q.walls[1].orientation.isApprox(dem::Quat(0, 0, 0, 1)));
}

TEST_F(SceneCompiler, EveryShapeType) {
  const std::string walls =
      "  - {name: a, material: steel, shape: {type: plane, point: [0, 0, 0.001], normal: [0, 0, 2]}}\n"
      "  - {name: b, material: steel, shape: {type: plate, size_m: [0.4, 0.2], normal: [1, 0, 0], axis_u: [0, 1, 0]}}\n"
      "  - {name: c, material: steel, shape: {type: cylinder, radius_m: 0.065, length_m: 0.6}}\n"
      "  - {name: d, material: steel, shape: {type: cylinder, radius_m: 0.2, length_m: 0.3, model: shell, disc_at_minus_z: true}}\n"
      "  - {name: e, material: steel, shape: {type: frustum, r0_m: 0.225, z0_m: 0, r1_m: 0, z1_m: 0.1575}}\n"
      "  - {name: f, material: steel, shape: {type: frustum, r0_m: 0.03, z0_m: 0, r1_m: 0.08, z1_m: 0.12, model: shell}}";
  const SceneSpec spec = read(test::tiny_scene({{20, walls}, {21, ""}, {22, ""}, {23, ""}}));
  ASSERT_EQ(spec.walls.size(), 7u);  // these six and the lid
  namespace g = dem::geometry;
  EXPECT_EQ(std::get<g::InfinitePlane>(spec.walls[0].shape).normal, Vec3::UnitZ());
  const auto& plate = std::get<g::RectanglePlate>(spec.walls[1].shape);
  EXPECT_EQ(plate.half_extent_u, 0.2);
  EXPECT_EQ(plate.half_extent_v, 0.1);
  EXPECT_EQ(std::get<g::Cylinder>(spec.walls[2].shape).model, g::BodyModel::solid);
  const auto& drum = std::get<g::Cylinder>(spec.walls[3].shape);
  EXPECT_EQ(drum.model, g::BodyModel::thin_shell);
  EXPECT_TRUE(drum.disc_at_minus_z);
  EXPECT_FALSE(drum.disc_at_plus_z);  // a shell is open unless asked
  EXPECT_EQ(std::get<g::Frustum>(spec.walls[4].shape).r1_m, 0.0);
  EXPECT_FALSE(std::get<g::Frustum>(spec.walls[5].shape).disc_at_z0);
}

// One vocabulary for walls and rollers (dem/geometry/roller_spec_reader.h): a scene's wall in the machine file's
// roller words is the body the machine builds, and a frustum by its radii is the frustum by its two stations.
TEST_F(SceneCompiler, TheMachineFilesRollerWordsDescribeAWallToo) {
  const std::string walls =
      "  - {name: a, material: steel, shape: {type: cone, radius_m: 0.225, half_angle_deg: 55}}\n"
      "  - {name: b, material: steel, shape: {type: frustum, radius_m: 0.08, small_end_radius_m: 0.03, length_m: 0.12}}\n"
      "  - {name: c, material: steel, shape: {type: frustum, r0_m: 0.08, z0_m: -0.06, r1_m: 0.03, z1_m: 0.06}}\n"
      "  - {name: d, material: steel, shape: {type: cylinder, radius_m: 0.065, length_m: 0.6, wall_thickness_m: 0.005}}";
  const SceneSpec spec = read(test::tiny_scene({{20, walls}, {21, ""}, {22, ""}, {23, ""}}));
  namespace g = dem::geometry;
  ASSERT_EQ(spec.walls.size(), 5u);  // these four and the lid
  const auto& cone = std::get<g::RollerSpec>(spec.walls[0].shape);
  EXPECT_EQ(cone.kind, g::RollerKind::cone);
  EXPECT_EQ(cone.half_angle_deg, 55.0);
  EXPECT_EQ(std::get<g::RollerSpec>(spec.walls[3].shape).wall_thickness_m, 0.005);
  const CompiledScene c = compile(spec);
  // the cone wall is the solid cone the roller's words describe: large end (0.225 m) at -L/2, apex at +L/2,
  // L = 0.225 / tan(55 deg), built here by its stations
  const double L = 0.225 / std::tan(55.0 * std::numbers::pi / 180.0);
  const g::Shape stations_cone = g::Frustum::solid(0.225, -0.5 * L, 0.0, 0.5 * L);
  auto nearest = [](const g::Shape& shape, const Vec3& x) {
    std::vector<g::SurfacePoint> points;
    g::collect_surface_points(shape, x, 1.0, points, true);
    double d = 1e9;
    for (const auto& p : points) d = std::min(d, p.distance);
    return d;
  };
  for (const Vec3& x : {Vec3(0.3, 0, 0), Vec3(0, 0.1, 0.2), Vec3(0.05, -0.2, -0.1), Vec3(0, 0, -0.3)}) {
    EXPECT_NEAR(nearest(c.model.walls[0].shape, x), nearest(stations_cone, x), 1e-12) << x.transpose();
    EXPECT_NEAR(nearest(c.model.walls[1].shape, x), nearest(c.model.walls[2].shape, x), 1e-12) << x.transpose();
  }
  // both spellings of the shape's type in one map are refused at the line
  const auto both = error_of(test::tiny_scene({{22, "    shape: {type: cone, kind: cone, radius_m: 0.1, half_angle_deg: 45}"}}));
  EXPECT_EQ(both.line(), 22);
}

TEST_F(SceneCompiler, ShapeErrorsPointAtTheirKey) {
  const auto e = error_of(test::tiny_scene({{22, "    shape: {type: cylinder, radius_m: 0.1, length_m: 0.1, disc_at_plus_z: true}"}}));
  EXPECT_EQ(e.key(), "walls[0].shape.disc_at_plus_z");
  EXPECT_EQ(e.line(), 22);
  const auto typo = error_of(test::tiny_scene({{22, "    shape: {typ: box, size_m: [0.05, 0.05, 0.07]}"}}));
  EXPECT_EQ(typo.key(), "walls[0].shape.typ");
  EXPECT_NE(typo.reason().find("did you mean 'type'?"), std::string::npos) << typo.what();
  const auto plane = error_of(test::tiny_scene({{22, "    shape: {type: plane, normal: [0, 0, 0]}"}}));
  EXPECT_EQ(plane.key(), "walls[0].shape.normal");
  const auto face = error_of(test::tiny_scene({{22, "    shape: {type: box, size_m: [0.05, 0.05, 0.07], open_faces: [top]}"}}));
  EXPECT_EQ(face.key(), "walls[0].shape.open_faces");
}

TEST_F(SceneCompiler, CompileErrorsKeepTheirKey) {
  // An unreadable mesh is found when compiling, and still names its line and key.
  test::write_text(dir_ / "broken.stl", "solid nothing\nendsolid nothing\n");
  const auto mesh = error_of(test::tiny_scene({{26, "    shape: {type: mesh, file: broken.stl}"}}));
  EXPECT_EQ(mesh.key(), "walls[1].shape");
  EXPECT_EQ(mesh.line(), 26);
  EXPECT_NE(mesh.reason().find("broken.stl"), std::string::npos) << mesh.what();
  // A fill region beyond the domain.
  const auto outside = error_of(test::tiny_scene({{6, "domain: {lo: [-0.01, -0.01, -0.01], hi: [0.06, 0.06, 0.03]}"}}));
  EXPECT_EQ(outside.key(), "particles[0].fill.region");
  EXPECT_NE(outside.reason().find("outside the domain"), std::string::npos) << outside.what();
}

TEST_F(SceneCompiler, SurfaceEnergyWithoutACohesionPartIsRefused) {
  const auto e = error_of(test::tiny_scene({{14, "    friction_rolling: 0.10\n    surface_energy_J_m2: 5.5"}}));
  EXPECT_EQ(e.key(), "interactions[0].surface_energy_J_m2");
}

TEST_F(SceneCompiler, FillBySolidFractionInACylinderWithTwoSizes) {
  const SceneSpec spec = read(test::tiny_scene(
      {{30, "      region: {type: cylinder, lo: [0.025, 0.025, 0.01], hi: [0.025, 0.025, 0.065], radius_m: 0.024}"},
       {32, "        - {diameter_m: 0.008, fraction: 0.5}\n        - {diameter_m: 0.004, fraction: 0.5}"},
       {33, "      solid_fraction: 0.12\n      fractions: volume"}}));
  const auto& fill = std::get<FillSourceSpec>(spec.particles[0]);
  EXPECT_TRUE(fill.request.by_volume);
  EXPECT_EQ(fill.request.sizes[1].radius_m, 0.002);
  const CompiledScene c = compile(spec);
  const dem::Particles& p = c.state.particles;
  double volume_small = 0, volume_large = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_LE(std::hypot(p.position[i].x() - 0.025, p.position[i].y() - 0.025) + p.radius[i], 0.024 + 1e-12);
    (p.radius[i] < 0.003 ? volume_small : volume_large) += std::pow(p.radius[i], 3);
  }
  const double region = std::numbers::pi * 0.024 * 0.024 * 0.055;
  EXPECT_NEAR((volume_small + volume_large) * 4.0 / 3.0 * std::numbers::pi / region, 0.12, 0.015);
  EXPECT_NEAR(volume_small / (volume_small + volume_large), 0.5, 0.15);  // by volume, random draw
  // The smallest sphere sets the time step.
  EXPECT_EQ(c.limits.limiting_radius_m, 0.002);
}

TEST_F(SceneCompiler, LammpsDataSourceKeepsIdsAndVelocities) {
  dem::Particles bed;
  bed.add(7, Vec3(0.01, 0.01, 0.02), 0.005, 2680, 0);
  bed.add(9, Vec3(0.03, 0.01, 0.02), 0.005, 2680, 0);
  bed.velocity[1] = Vec3(0.1, 0, -0.2);
  dem::io::write_lammps_sphere_data(dir_ / "bed.data", bed, Vec3::Zero(), Vec3(0.05, 0.05, 0.06), "test bed");
  const SceneSpec spec = read(test::tiny_scene(
      {{29, "  - lammps_data: {file: bed.data, material: soil}\n  - fill:"}}));
  const CompiledScene c = compile(spec);
  const dem::Particles& p = c.state.particles;
  ASSERT_EQ(p.size(), 42u);
  EXPECT_EQ(p.id[0], 7);
  EXPECT_EQ(p.id[1], 9);
  EXPECT_EQ(p.velocity[1], Vec3(0.1, 0, -0.2));
  EXPECT_EQ(p.id[2], 10);  // the fill's ids follow
  for (std::size_t i = 2; i < p.size(); ++i)  // and its spheres avoid the ones already there
    for (std::size_t j = 0; j < 2; ++j) EXPECT_GE((p.position[i] - p.position[j]).norm(), 0.01 - 1e-12);
  // The fill is the second source: its default seed is the scene's plus one.
  EXPECT_EQ(std::get<FillSourceSpec>(spec.particles[1]).request.seed, 6u);

  // A file whose density is not its material's is refused at the material key.
  const auto e = error_of(test::tiny_scene({{29, "  - lammps_data: {file: bed.data, material: steel}\n  - fill:"},
                                            {18, "    friction_rolling: 0.15\n  - {pair: [steel, steel], restitution: 0.5, "
                                                 "friction_static: 0.1, friction_rolling: 0.0}"}}));
  EXPECT_EQ(e.key(), "particles[0].lammps_data.material");
  EXPECT_NE(e.reason().find("density 2680"), std::string::npos) << e.what();
}

TEST_F(SceneCompiler, StepAutoIsTheSafetyFractionOfTheRayleighTime) {
  const CompiledScene c = compile(read(test::tiny_scene({{4, "  step_s: auto\n  safety_fraction: 0.1"}})));
  EXPECT_NEAR(c.model.time_step_s, 0.1 * c.limits.rayleigh_time_s, 1e-18);
  EXPECT_FALSE(c.unstable_step_allowed);
}

TEST_F(SceneCompiler, ShippedScenesCompile) {
  const fs::path scenes = fs::path(ROLLSIM_SOURCE_DIR) / "scenes";
  {
    const CompiledScene c = compile(load_scene(scenes / "default.yaml", {}));
    EXPECT_EQ(c.state.particles.size(), 5000u);
    EXPECT_NEAR(c.limits.rayleigh_time_s, 7.9e-4, 0.01e-4);  // the paper's soil: about 7.9e-4 s (docs/contact-models.md, time step)
    EXPECT_NEAR(c.model.time_step_s, 0.2 * c.limits.rayleigh_time_s, 1e-18);
  }
  {
    const CompiledScene c = compile(load_scene(scenes / "examples" / "roller_over_bed.yaml", {}));
    EXPECT_EQ(c.state.particles.size(), 1200u);
    const auto& roller = c.model.walls.back();
    EXPECT_EQ(roller.motion.kind, dem::WallMotion::Kind::Kinematic);
    EXPECT_NEAR(roller.motion.angular_velocity.y() * 0.065, roller.motion.velocity.x(), 1e-3);  // rolls without slip
  }
  {
    const CompiledScene c = compile(load_scene(scenes / "examples" / "hopper_mesh.yaml", {}));
    const auto& hopper = std::get<dem::geometry::TriangleMesh>(c.model.walls[1].shape);
    EXPECT_EQ(hopper.triangle_count(), 200);
    EXPECT_EQ(hopper.open_edge_count(), 2 * 4 * 5);  // the inlet and the outlet rims
    EXPECT_NEAR(hopper.bounds().upper.z(), 0.2, 1e-6);
    EXPECT_LT(fs::file_size(scenes / "examples" / "meshes" / "hopper.stl"), 50u * 1024u);
  }
}

// Issue 16: one key selects the penetrometer's clod. scenes/penetration.yaml with only the clod's diameter
// changed builds one clod of that size in a bin around it, labels the run with its size and draws Table 2's
// column of that size; every size settles from the same scene.
TEST_F(SceneCompiler, OneKeySelectsThePenetrometersClod) {
  const fs::path scene = fs::path(ROLLSIM_SOURCE_DIR) / "scenes" / "penetration.yaml";
  for (const double d : {0.05, 0.09, 0.13}) {
    SCOPED_TRACE(d);
    const std::vector<std::string> sets = {fmt::format("particles[0].soil_bed.classes[0].clod.diameter_m={}", d),
                                           "particles[0].soil_bed.template_cache_dir=" + dir_.path().string()};
    const SceneSpec spec = load_scene(scene, sets);
    const auto& bed = std::get<SoilBedSourceSpec>(spec.particles[0]);
    EXPECT_NEAR(bed.request.bin_m.x(), d + 0.05, 1e-12);
    EXPECT_NEAR(bed.request.bin_m.y(), d + 0.05, 1e-12);
    ASSERT_TRUE(spec.measure && spec.measure->block_diameter_mm);
    EXPECT_NEAR(*spec.measure->block_diameter_mm, 1e3 * d, 1e-9);
    EXPECT_EQ(spec.measure->measured_column, fmt::format("block_{}mm_kPa", std::lround(1e3 * d)));
    const CompiledScene c = compile(spec);
    const std::set<std::int32_t> bodies(c.state.particles.body.begin(), c.state.particles.body.end());
    EXPECT_EQ(bodies, std::set<std::int32_t>{0});  // one clod, no fines
    // its spheres fill a ball of about d: the clod's solid volume is 0.45 to 0.75 of the ball's
    double solid_m3 = 0;
    for (const double r : c.state.particles.radius) solid_m3 += 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const double ball_m3 = std::numbers::pi * d * d * d / 6.0;
    EXPECT_GT(solid_m3, 0.45 * ball_m3);
    EXPECT_LT(solid_m3, 0.75 * ball_m3);
  }
}

TEST_F(SceneCompiler, OneClodRefusesABinAndAColumnTheTableLacks) {
  const fs::path scene = fs::path(ROLLSIM_SOURCE_DIR) / "scenes" / "penetration.yaml";
  const std::string cache = "particles[0].soil_bed.template_cache_dir=" + dir_.path().string();
  try {
    load_scene(scene, std::vector<std::string>{cache, "particles[0].soil_bed.bin_m=[0.1, 0.1, 0.05]"});
    ADD_FAILURE() << "a bin with one_clod was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("bin_m"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("one_clod"), std::string::npos) << e.what();
  }
  try {  // Table 2 has no 70 mm clod: refused when the scene is read, not after the run
    load_scene(scene, std::vector<std::string>{cache, "particles[0].soil_bed.classes[0].clod.diameter_m=0.07"});
    ADD_FAILURE() << "a column Table 2 lacks was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("block_70mm_kPa"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("measure.measured_firmness.column"), std::string::npos) << e.what();
  }
}

TEST(StepBinnedMean, MeanOverTheTailWithinABin) {
  StepBinnedMean mean(2, 16);  // tiny bins so that merging is exercised
  const std::int64_t n = 1000;
  for (std::int64_t k = 0; k < n; ++k) {
    const double row[] = {static_cast<double>(k), 1.0};
    mean.add(row);
  }
  EXPECT_EQ(mean.rows(), n);
  std::int64_t first = -1;
  const auto m = mean.mean_from(900, &first);
  EXPECT_GE(first, 900);
  EXPECT_LE(first, 900 + 2 * n / 16);  // bins are at most 2 n / max_bins rows long
  EXPECT_DOUBLE_EQ(m[0], 0.5 * static_cast<double>(first + n - 1));  // mean of first .. n-1
  EXPECT_DOUBLE_EQ(m[1], 1.0);
  // Without merging the window is exact.
  StepBinnedMean exact(1);
  for (int k = 0; k < 40; ++k) {
    const double row[] = {k < 36 ? 0.0 : 5.0};
    exact.add(row);
  }
  EXPECT_EQ(exact.mean_from(36, &first)[0], 5.0);
  EXPECT_EQ(first, 36);
  // Asked past the end: the last bin.
  EXPECT_EQ(exact.mean_from(100, &first)[0], 5.0);
  EXPECT_EQ(first, 39);
}


TEST_F(SceneCompiler, CandidateEffectKeysLandInTheModel) {
  const std::string scene = test::tiny_scene(
      {{2, "seed: 5\ncontact_law: {normal: eepa, bond: parallel_bond}"},
       {14, "    friction_rolling: 0.10\n"
            "    eepa: {plasticity_ratio: 0.6, exponent: 1.2, reference_overlap_fraction: 0.02, pull_off_force_N: 0.01,\n"
            "           adhesive_stiffness_N_m_x: 2.0e4, adhesive_exponent: 1.4}\n"
            "    bond: {normal_stiffness_N_m3: 1.0e9, shear_stiffness_N_m3: 1.0e9, normal_strength_Pa: 2.0e5,\n"
            "           shear_strength_Pa: 3.0e5, disc_radius_m: 0.004,\n"
            "           rate: {gain_per_decade: 0.1, reference_strain_rate_1_s: 0.5},\n"
            "           confinement: {strength_per_overburden_stress: 0.22, bulk_density_kg_m3: 1400},\n"
            "           yield: {break_plastic_displacement_m: 0.002}}\n"
            "    moisture: {water_content: 0.30, reference_water_content: 0.256, bond_strength_slope_per_pct: -0.05,\n"
            "               bond_strength_curvature_per_pct2: -0.002}"}});
  const CompiledScene c = compile(read(scene));
  EXPECT_EQ(c.model.law.normal, dem::NormalPart::Eepa);
  const dem::PairConstants& p = c.model.pair(0, 0);
  EXPECT_EQ(p.eepa.plasticity_ratio, 0.6);
  EXPECT_EQ(p.eepa.exponent, 1.2);
  EXPECT_EQ(p.eepa.reference_overlap_fraction, 0.02);
  EXPECT_EQ(p.eepa.pull_off_force_N, 0.01);
  EXPECT_EQ(p.eepa.adhesive_stiffness_N_m_x, 2.0e4);
  EXPECT_EQ(p.eepa.adhesive_exponent, 1.4);
  EXPECT_DOUBLE_EQ(p.eepa_stiffness_ratio, 2.5);  // 1 / (1 - 0.6)
  EXPECT_EQ(p.bond.rate_strength_gain_per_decade, 0.1);
  EXPECT_EQ(p.bond.reference_strain_rate_1_s, 0.5);
  EXPECT_EQ(p.bond.confinement_strength_ratio, 0.22);
  EXPECT_EQ(p.bond.confinement_bulk_density_kg_m3, 1400.0);
  EXPECT_EQ(p.bond.break_plastic_displacement_m, 0.002);
  EXPECT_EQ(c.model.pair(0, 1).bond.break_plastic_displacement_m, 0.0);  // brittle where the pair does not say
  // dw = 4.4 percentage points: 1 - 0.05 * 4.4 - 0.002 * 4.4^2 = 0.74128
  EXPECT_NEAR(p.bond.normal_strength_Pa / 2.0e5, 0.74128, 1e-12);
  EXPECT_NEAR(p.bond.shear_strength_Pa / 3.0e5, 0.74128, 1e-12);
  // the pair without eepa values is the elastic Hertz law: no plasticity, no adhesion
  EXPECT_EQ(c.model.pair(0, 1).eepa.plasticity_ratio, 0.0);
  EXPECT_EQ(c.model.pair(0, 1).eepa.pull_off_force_N, 0.0);
  // at the reference water content the calibrated strengths, bit for bit
  const CompiledScene at_ref = compile(read(scene, {"interactions[0].moisture.water_content=0.256"}));
  EXPECT_EQ(at_ref.model.pair(0, 0).bond.normal_strength_Pa, 2.0e5);
  EXPECT_EQ(at_ref.model.pair(0, 0).bond.shear_strength_Pa, 3.0e5);
}

// A materials file (`materials_file:`) gives the scene its materials and interactions as if written there.
// Line numbers in the expectations refer to this file.
const std::string kMaterialsFile =
    "name: clay\n"                                                                       // 1
    "materials:\n"                                                                       // 2
    "  soil: {density_kg_m3: 2680, shear_modulus_Pa: 1.2e6, poisson_ratio: 0.38}\n"      // 3
    "  steel: {density_kg_m3: 7850, shear_modulus_Pa: 7.0e10, poisson_ratio: 0.3}\n"     // 4
    "interactions:\n"                                                                    // 5
    "  - pair: [soil, soil]\n"                                                           // 6
    "    restitution: 0.45\n"                                                            // 7
    "    friction_static: 0.32\n"                                                        // 8
    "    friction_rolling: 0.10\n"                                                       // 9
    "    surface_energy_J_m2: 5.5\n"                                                     // 10
    "    bond: {normal_stiffness_N_m3: 2.1e6, shear_stiffness_N_m3: 2.2e6, normal_strength_Pa: 0.55e6,\n"  // 11
    "           shear_strength_Pa: 0.55e6, disc_radius_m: 0.012}\n"                      // 12
    "  - {pair: [soil, steel], restitution: 0.40, friction_static: 0.51, friction_rolling: 0.15}\n";  // 13

// The tiny scene with its materials (lines 7 to 18) taken from materials/clay.yaml.
std::string tiny_scene_with_materials_file(const std::string& extra = "") {
  return test::tiny_scene({{7, "materials_file: materials/clay.yaml" + extra},
                           {8, ""}, {9, ""}, {10, ""}, {11, ""}, {12, ""}, {13, ""}, {14, ""}, {15, ""},
                           {16, ""}, {17, ""}, {18, ""}});
}

TEST_F(SceneCompiler, AMaterialsFileGivesTheSceneItsMaterialsAndInteractions) {
  fs::create_directories(dir_ / "materials");
  test::write_text(dir_ / "materials" / "clay.yaml", kMaterialsFile);
  const SceneSpec spec = read(tiny_scene_with_materials_file());
  ASSERT_EQ(spec.materials.size(), 2u);
  EXPECT_EQ(spec.materials[0].material.name, "soil");
  EXPECT_EQ(spec.materials[0].material.density_kg_m3, 2680.0);
  ASSERT_EQ(spec.interactions.size(), 2u);
  EXPECT_EQ(spec.interactions[0].properties.friction_static, 0.32);
  EXPECT_EQ(spec.interactions[1].properties.friction_static, 0.51);
  EXPECT_EQ(spec.materials_file, (dir_ / "materials" / "clay.yaml").string());
  // the tiny scene's law has no cohesion and no bond part: the file's JKR and bond values are read, checked,
  // left out and named (a scene that wrote them itself is refused, next test)
  EXPECT_EQ(spec.interactions[0].properties.surface_energy_J_m2, 0.0);
  EXPECT_FALSE(spec.interactions[0].properties.bond.enabled());
  ASSERT_EQ(spec.interactions[0].unused_from_materials_file.size(), 2u);
  EXPECT_EQ(spec.interactions[0].unused_from_materials_file[0].rfind("interactions[0].surface_energy_J_m2 (", 0), 0u);
  EXPECT_EQ(spec.interactions[0].unused_from_materials_file[1].rfind("interactions[0].bond (", 0), 0u);
  // overrides and calibration factors address the file's values by the scene's key paths
  const SceneSpec set = read(tiny_scene_with_materials_file(), {"interactions.0.friction_static=0.6"});
  EXPECT_EQ(set.interactions[0].properties.friction_static, 0.6);
  // and compiles into the model as a scene that wrote them
  const CompiledScene compiled = compile(spec);
  EXPECT_EQ(compiled.model.pair(0, 0).friction_static, 0.32);
}

TEST_F(SceneCompiler, ErrorsInAMaterialsFileNameThatFileAndItsLine) {
  fs::create_directories(dir_ / "materials");
  const fs::path file = dir_ / "materials" / "clay.yaml";
  const std::string shown = file.string();
  auto refusal = [&](const std::string& materials, const std::string& scene) {
    test::write_text(file, materials);
    return error_of(scene);
  };
  std::string bad = kMaterialsFile;
  bad.replace(bad.find("restitution: 0.45"), 17, "restitution: 1.45");
  const SceneError range = refusal(bad, tiny_scene_with_materials_file());
  EXPECT_EQ(range.file(), shown);
  EXPECT_EQ(range.line(), 7);
  EXPECT_EQ(range.key(), "interactions[0].restitution");
  EXPECT_NE(std::string(range.what()).find(shown + ":7:18: key 'interactions[0].restitution': must be in (0, 1]"),
            std::string::npos) << range.what();

  std::string typo = kMaterialsFile;
  typo.replace(typo.find("friction_rolling: 0.10"), 22, "friction_rollng: 0.10");
  const SceneError unknown = refusal(typo, tiny_scene_with_materials_file());
  EXPECT_EQ(unknown.file(), shown);
  EXPECT_EQ(unknown.line(), 9);
  EXPECT_NE(std::string(unknown.what()).find("friction_rolling"), std::string::npos) << unknown.what();

  const SceneError top = refusal("materials:\n  soil: {density_kg_m3: 1}\nwalls: []\n", tiny_scene_with_materials_file());
  EXPECT_EQ(top.file(), shown);
  EXPECT_EQ(top.line(), 3);
  EXPECT_EQ(top.key(), "walls");
  EXPECT_NE(std::string(top.what()).find("unknown key in a materials file"), std::string::npos) << top.what();

  const SceneError syntax = refusal("materials: [\n", tiny_scene_with_materials_file());
  EXPECT_EQ(syntax.file(), shown);
  EXPECT_NE(std::string(syntax.what()).find("YAML syntax error"), std::string::npos) << syntax.what();

  // a value has one place: interactions in the scene and in the file are refused at the scene's key
  const SceneError both = refusal(kMaterialsFile, test::tiny_scene({{7, "materials_file: materials/clay.yaml\nmaterials:"}}));
  EXPECT_EQ(both.file(), "scene.yaml");
  EXPECT_EQ(both.line(), 8);
  EXPECT_EQ(both.key(), "materials");
  EXPECT_NE(std::string(both.what()).find("is also given by the materials file '" + shown + "' (line 2)"),
            std::string::npos) << both.what();

  fs::remove(file);
  const SceneError missing = error_of(tiny_scene_with_materials_file());
  EXPECT_EQ(missing.file(), "scene.yaml");
  EXPECT_EQ(missing.line(), 7);
  EXPECT_EQ(missing.key(), "materials_file");
  EXPECT_NE(std::string(missing.what()).find("cannot read the materials file"), std::string::npos) << missing.what();
}

TEST_F(SceneCompiler, AValueTheLawDoesNotUseIsRefusedInTheSceneItself) {
  // the same bond written in the scene (not in a materials file) has no effect and is an error, as before
  const SceneError e = error_of(test::tiny_scene(
      {{14, "    friction_rolling: 0.10\n    bond: {normal_stiffness_N_m3: 2.1e6, shear_stiffness_N_m3: 2.2e6, "
            "normal_strength_Pa: 0.55e6, shear_strength_Pa: 0.55e6, disc_radius_m: 0.012}"}}));
  EXPECT_EQ(e.file(), "scene.yaml");
  EXPECT_EQ(e.key(), "interactions[0].bond");
  EXPECT_NE(std::string(e.what()).find("has no effect without contact_law.bond"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace rollsim::app
