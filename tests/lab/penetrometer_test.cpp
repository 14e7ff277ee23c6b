// The virtual penetrometer in a small settled bed of the paper's sticky soil: the needle meets the surface
// where the bed is, the firmness grows with depth, a stiffer soil is firmer, and the column crop keeps only
// the spheres around the probe.
#include "lab/penetrometer.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>

#include "dem/simulation.h"
#include "dem/time_step.h"
#include "tests/dem/test_models.h"

namespace rollsim::lab {
namespace {

using namespace rollsim::dem;

struct Bed {
  Model model;
  State state;
};

// 1600 spheres of 10 mm settled 0.6 s in a 0.12 x 0.12 m box: about 5.5 cm deep.
Bed make_settled_bed(double shear_modulus_Pa) {
  ContactLaw l = fixtures::law(DampingPart::HertzRestitution, TangentialPart::MindlinNoSlip, RollingPart::ConstantDirectionalTorque);
  l.cohesion = CohesionPart::Jkr;
  Model m = fixtures::two_material_model({0.45, 0.32, 0.10, 5.5}, l);
  m.materials[0].shear_modulus_Pa = shear_modulus_Pa;
  m.interactions.set(0, 1, {0.4, 0.51, 0.15, 0.0});
  fixtures::add_open_box(m, 0.12, 0.12, 1);
  m.gravity = Vec3(0, 0, -9.81);
  m.domain_lo = Vec3(-0.01, -0.01, -0.01);
  m.domain_hi = Vec3(0.13, 0.13, 0.5);
  State s = fixtures::random_packing(1600, 0.005, 0.12, 0.12, 0.25, 11);
  m.time_step_s = 1e-5;  // finalize() wants one; the Rayleigh one follows
  m.finalize();
  m.time_step_s = time_step_limits(m, s.particles).recommended_s;
  Simulation sim(m, std::move(s));
  sim.advance(static_cast<std::int64_t>(0.6 / m.time_step_s));
  return {sim.model(), sim.state()};
}

const Bed& settled_bed(double shear_modulus_Pa) {
  static std::map<double, Bed> beds;  // one settling per soil for the whole file
  auto it = beds.find(shear_modulus_Pa);
  if (it == beds.end()) it = beds.emplace(shear_modulus_Pa, make_settled_bed(shear_modulus_Pa)).first;
  return it->second;
}

PenetrometerSettings needle_at_centre() {
  PenetrometerSettings s;
  s.x_m = 0.06;
  s.y_m = 0.06;
  s.speed_m_s = 0.05;  // quasi-static still: the tip moves 8 um per step, a hundredth of an overlap
  s.depth_m = 0.03;
  s.needle_material = "steel";
  s.crop_half_width_m = std::nullopt;
  return s;
}

TEST(Penetrometer, FirmnessGrowsWithDepthInASettledBed) {
  omp_set_num_threads(1);
  const Bed& bed = settled_bed(1.2e6);
  const PenetrometerResult r = run_penetrometer(bed.model, bed.state, needle_at_centre());
  const FirmnessCurve& c = r.curve;
  ASSERT_FALSE(c.depth_m.empty());
  std::printf("surface %.4f m, contact %.4f m; P at 5 / 10 / 20 mm: %.1f / %.1f / %.1f kPa (%zu spheres, %.1f s)\n",
              r.surface_z_m, c.contact_z_m, c.firmness_at_Pa(0.005) / 1e3, c.firmness_at_Pa(0.01) / 1e3,
              c.firmness_at_Pa(0.02) / 1e3, r.particles, r.wall_s);
  // the tip meets the bed near its top sphere (it may slip past the topmost ones: within two spheres) and
  // goes the asked depth below that
  EXPECT_NEAR(c.contact_z_m, r.surface_z_m, 0.02);
  EXPECT_NEAR(c.depth_m.back(), 0.03, 1e-3);
  EXPECT_EQ(r.particles, bed.state.particles.size());
  // resistance builds with depth: the mean over the second 10 mm above the mean over the first 10 mm
  auto mean_between = [&](double a, double b) {
    double sum = 0;
    int n = 0;
    for (std::size_t k = 0; k < c.depth_m.size(); ++k)
      if (c.depth_m[k] >= a && c.depth_m[k] < b) sum += c.firmness_Pa[k], ++n;
    return sum / n;
  };
  EXPECT_GT(mean_between(0.01, 0.02), mean_between(0.0, 0.01));
  EXPECT_GT(mean_between(0.0, 0.01), 0.0);
  // a bed in its bin stays where it is while the needle goes in: its centre of mass moves a fraction of a millimetre
  // across (a lone clod that rolls out from under the needle moves tens of millimetres)
  std::printf("the bed's centre of mass moved %.3g mm across during the push\n", 1e3 * r.max_sample_shift_m());
  EXPECT_LT(r.max_sample_shift_m(), 5e-4);
}

TEST(Penetrometer, AStifferSoilIsFirmer) {
  omp_set_num_threads(1);
  const Bed &soft = settled_bed(1.2e6), &stiff = settled_bed(4.8e6);
  auto mean_firmness = [](const PenetrometerResult& r) {
    double sum = 0;
    int n = 0;
    for (std::size_t k = 0; k < r.curve.depth_m.size(); ++k)
      if (r.curve.depth_m[k] > 0.005 && r.curve.depth_m[k] < 0.025) sum += r.curve.firmness_Pa[k], ++n;
    return sum / n;
  };
  const double p_soft = mean_firmness(run_penetrometer(soft.model, soft.state, needle_at_centre()));
  const double p_stiff = mean_firmness(run_penetrometer(stiff.model, stiff.state, needle_at_centre()));
  std::printf("mean firmness 5-25 mm: G 1.2 MPa %.1f kPa, G 4.8 MPa %.1f kPa\n", p_soft / 1e3, p_stiff / 1e3);
  EXPECT_GT(p_stiff, p_soft);
}

TEST(Penetrometer, TheColumnKeepsTheSpheresAroundTheProbe) {
  omp_set_num_threads(1);
  const Bed& bed = settled_bed(1.2e6);
  PenetrometerSettings s = needle_at_centre();
  s.crop_half_width_m = 0.03;
  s.depth_m = 0.01;
  const PenetrometerResult r = run_penetrometer(bed.model, bed.state, s);
  std::size_t inside = 0;
  for (const Vec3& x : bed.state.particles.position) inside += std::abs(x.x() - 0.06) <= 0.03 && std::abs(x.y() - 0.06) <= 0.03;
  EXPECT_EQ(r.particles, inside);
  EXPECT_LT(r.particles, bed.state.particles.size() / 2);
  s.x_m = 0.5;  // off the bed
  EXPECT_THROW(run_penetrometer(bed.model, bed.state, s), std::invalid_argument);
  s = needle_at_centre();
  s.needle_material = "tungsten";
  EXPECT_THROW(run_penetrometer(bed.model, bed.state, s), std::invalid_argument);
}

// A bed's column held by a frozen shell of its own spheres instead of side walls: the shell's spheres (those within
// 20 mm outside the crop square) are counted, and the column is at rest when the push starts (the shell's spheres
// cannot move: tests/dem/pair_reduced_mass_test.cpp), where the same column cut loose slumps from under the needle;
// the needle reads a firmness at every depth it reached.
TEST(Penetrometer, AFrozenShellHoldsTheColumnWhereTheBedHadIt) {
  omp_set_num_threads(1);
  const Bed& bed = settled_bed(1.2e6);
  PenetrometerSettings s = needle_at_centre();
  s.crop_half_width_m = 0.025;
  s.frozen_shell_m = 0.02;
  s.depth_m = 0.01;
  const PenetrometerResult r = run_penetrometer(bed.model, bed.state, s);
  std::size_t column = 0, shell = 0;
  for (const Vec3& x : bed.state.particles.position) {
    const double d = std::max(std::abs(x.x() - 0.06), std::abs(x.y() - 0.06));
    column += d <= 0.045;
    shell += d > 0.025 && d <= 0.045;
  }
  EXPECT_EQ(r.particles, column);
  EXPECT_EQ(r.fixed_particles, shell);
  EXPECT_GT(shell, 0u);
  EXPECT_FALSE(r.side_walls);
  EXPECT_LT(r.bulk_speed_at_push_m_s, 0.1 * s.speed_m_s);  // the measurement's own "at rest"
  std::printf("held by the shell: centre of mass %.3g m/s, fastest sphere %.3g m/s at the push\n", r.bulk_speed_at_push_m_s,
              r.max_speed_at_push_m_s);
  // the same column cut loose (no shell, no walls) slumps while it rests: when the push starts its centre of mass
  // moves at least ten times as fast as the held one's, or it has slumped so far that the needle meets no soil
  PenetrometerSettings loose = s;
  loose.frozen_shell_m = std::nullopt;
  loose.side_walls = PenetrometerSettings::SideWalls::off;
  try {
    const PenetrometerResult l = run_penetrometer(bed.model, bed.state, loose);
    std::printf("cut loose: centre of mass %.3g m/s at the push\n", l.bulk_speed_at_push_m_s);
    EXPECT_GT(l.bulk_speed_at_push_m_s, 10.0 * r.bulk_speed_at_push_m_s);
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("met no soil"), std::string::npos) << e.what();
  }
  for (double depth : {0.002, 0.005, 0.01}) EXPECT_TRUE(std::isfinite(r.curve.firmness_at_Pa(depth)));
  EXPECT_GT(r.curve.firmness_at_Pa(0.01), 0.0);
}

// The settled bed's model with its floor only and a wide domain: for lone samples placed on the floor by hand.
Model floor_only_model() {
  Model m = settled_bed(1.2e6).model;
  m.walls.resize(1);  // the floor only
  m.domain_lo = Vec3(-1, -1, -0.01);
  m.domain_hi = Vec3(2, 2, 0.5);
  m.finalize();
  return m;
}

// A sample that moves from under the needle is not measured: one sphere on a floor without side walls, sliding at
// 2 m/s when the test starts, is 20 mm away after the rest; the needle goes its whole travel through air and the
// test says so,
// with the sample's speed, rather than returning an empty curve.
TEST(Penetrometer, ANeedleThatMeetsNoSoilIsAnError) {
  omp_set_num_threads(1);
  const Model floor = floor_only_model();  // nothing sends the sphere back under the needle
  State one;
  one.particles.add(0, Vec3(0.06, 0.06, 0.005), 0.005, 2680.0, 0, -1);
  one.particles.velocity[0] = Vec3(2.0, 0.0, 0.0);
  PenetrometerSettings s = needle_at_centre();
  s.placement = PenetrometerSettings::Placement::highest_sphere;
  try {
    run_penetrometer(floor, one, s);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("met no soil"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("moved at 1.95 m/s"), std::string::npos) << e.what();  // friction on the floor
  }
}

// Two loose soil spheres (ids 0 and 1), for a lone sample on floor_only_model()'s floor.
State two_spheres(const Vec3& a, double radius_a_m, const Vec3& b, double radius_b_m) {
  State two;
  two.particles.add(0, a, radius_a_m, 2680.0, 0, -1);
  two.particles.add(1, b, radius_b_m, 2680.0, 0, -1);
  return two;
}

// Where the needle goes into a lone sample: under its highest sphere, or over its centre of mass (a hand tester
// pushes a clod at its middle, so the load has no lever arm about the clod's support). Two spheres apart on the
// floor, 5 and 8 mm in radius, centres at x = 45 and 63 mm: the bigger one is the highest, 3.53 mm from the centre of
// mass at x = (125 * 45 + 512 * 63) / 637 = 59.47 mm; axis_offset_from_centre_of_mass_m says so, and the needle
// placed at the centre of mass has none.
TEST(Penetrometer, TheNeedleOverTheCentreOfMassHasNoLeverArm) {
  omp_set_num_threads(1);
  const Model floor = floor_only_model();
  const State two = two_spheres(Vec3(0.045, 0.06, 0.005), 0.005, Vec3(0.063, 0.06, 0.008), 0.008);
  const double centre_x = (125.0 * 0.045 + 512.0 * 0.063) / 637.0;
  PenetrometerSettings s = needle_at_centre();
  s.depth_m = 0.003;
  s.crop_half_width_m = std::nullopt;
  s.placement = PenetrometerSettings::Placement::highest_sphere;
  const PenetrometerResult top = run_penetrometer(floor, two, s);
  EXPECT_NEAR(top.x_m, 0.063, 1e-12);
  EXPECT_NEAR(top.axis_offset_from_centre_of_mass_m, 0.063 - centre_x, 2e-5);  // 3.53 mm; the rest settles them 1 um
  s.placement = PenetrometerSettings::Placement::centre_of_mass;
  const PenetrometerResult middle = run_penetrometer(floor, two, s);
  EXPECT_NEAR(middle.x_m, centre_x, 1e-12);
  EXPECT_NEAR(middle.y_m, 0.06, 1e-12);
  EXPECT_LT(middle.axis_offset_from_centre_of_mass_m, 2e-5);
  std::printf("needle under the highest sphere: %.3f mm from the centre of mass; over it: %.4f mm\n",
              1e3 * top.axis_offset_from_centre_of_mass_m, 1e3 * middle.axis_offset_from_centre_of_mass_m);
}

// depth_from: where the push's depth_m counts from. From first contact the tip ends depth_m below where it met soil;
// from the surface it ends depth_m below the highest sphere top under the needle, whatever gap it slipped into first.
// The needle here goes in between two spheres of 15 mm radius on the floor, 3 mm apart (narrower than the 12 mm
// needle), so it meets them below their tops; depth_m is more than that gap, so the push goes on past first contact
// either way.
TEST(Penetrometer, ThePushEndsBelowFirstContactOrBelowTheSurface) {
  omp_set_num_threads(1);
  const Model floor = floor_only_model();
  const State two = two_spheres(Vec3(0.0435, 0.06, 0.015), 0.015, Vec3(0.0765, 0.06, 0.015), 0.015);
  PenetrometerSettings s = needle_at_centre();
  s.depth_m = 0.02;
  s.crop_half_width_m = std::nullopt;
  const double sample_m = s.speed_m_s * s.sample_interval_s;  // the tip's travel between samples
  const PenetrometerResult from_contact = run_penetrometer(floor, two, s);
  s.depth_from = PenetrometerSettings::DepthFrom::surface;
  const PenetrometerResult from_surface = run_penetrometer(floor, two, s);
  const double gap_m = from_contact.surface_z_m - from_contact.curve.contact_z_m;  // how far it slipped in first
  EXPECT_GT(gap_m, 5 * sample_m);
  EXPECT_NEAR(from_contact.tip_z_m.back(), from_contact.curve.contact_z_m - 0.02, 1.01 * sample_m);
  EXPECT_NEAR(from_surface.tip_z_m.back(), from_surface.surface_z_m - 0.02, 1.01 * sample_m);
  std::printf("the tip met soil %.2f mm below the surface; the push ended %.2f mm (from first contact) and %.2f mm "
              "(from the surface) below it\n",
              1e3 * gap_m, 1e3 * (from_contact.surface_z_m - from_contact.tip_z_m.back()),
              1e3 * (from_surface.surface_z_m - from_surface.tip_z_m.back()));
}

}  // namespace
}  // namespace rollsim::lab
