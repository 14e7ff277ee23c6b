// Rigid multi-sphere clods as EDEM treats them (issue: rigid clods and stacking):
//   - a wall contact of a clod member damps with the clod's mass, so a clod dropped on steel rebounds with the
//     pair's restitution (the member's own mass gave e = 0.91 for a 90 mm clod against 0.40);
//   - the constant directional torque and the EPSD law take the arm from the contact point to the clod's centre of
//     mass, so a clod on a tilted plate stays where tan(theta) < mu_r and rolls above (closed form below);
//   - each rolling convention against its closed form (EDEM's own rotation, the relative one, LIGGGHTS' cdt);
//   - the kinetic energy of a clod counts once: released on a slope it never gains more than the potential energy.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "dem/beds/clod_templates.h"
#include "dem/beds/clumps.h"
#include "dem/contact/contact_kernels.h"
#include "dem/contact/contact_response.h"
#include "dem/energy.h"
#include "test_models.h"

using namespace rollsim::dem;
using std::numbers::pi;

namespace {

constexpr double kRho = 2680.0;
constexpr int kSoil = 0, kSteel = 1;

// The paper's soil on soil and soil on steel (docs/source-study.md), soil-steel restitution 0.40.
Model paper_model(const ContactLaw& law = {}) {
  Model m;
  m.materials = {fixtures::soil(), fixtures::steel()};
  m.interactions = InteractionTable(2);
  m.interactions.set(kSoil, kSoil, PairProperties{0.45, 0.32, 0.10, 0.0});
  m.interactions.set(kSoil, kSteel, PairProperties{0.40, 0.51, 0.15, 0.0});
  m.interactions.set(kSteel, kSteel, PairProperties{0.40, 0.51, 0.15, 0.0});
  m.law = law;
  m.gravity = Vec3(0, 0, -9.81);
  m.time_step_s = 5e-5;
  m.domain_lo = Vec3(-2, -2, -1);
  m.domain_hi = Vec3(2, 2, 2);
  return m;
}

void add_steel_floor(Model& m) {
  Wall floor;
  floor.name = "plate";
  floor.shape = geometry::InfinitePlane{Vec3::Zero(), Vec3::UnitZ()};
  floor.material = kSteel;
  m.walls.push_back(floor);
}

const ClodTemplate& paper_clod(double diameter_m) {
  static ClodTemplateCache cache;
  ClodPackingOptions o;
  return cache.get(ClodShape::sphere(diameter_m), o);
}

// Lowest member surface of a template turned by q (clod frame), m.
double lowest_surface(const ClodTemplate& t, const Quat& q = Quat::Identity()) {
  double z = 0;
  for (size_t k = 0; k < t.size(); ++k) z = std::min(z, (q * t.centres[k]).z() - t.radii[k]);
  return z;
}

// The turn that puts the template's outermost sphere (farthest surface from the spheres' centre of mass) straight
// below the centre of mass: the clod then lands on that one sphere, its contact normal through the centre of mass,
// so the impact is a central one (a contact off the centre also turns the clod and leaves less speed to its centre).
Quat outermost_sphere_down(const ClodTemplate& t) {
  const Vec3 com = sphere_set_mass_properties(t.centres, t.radii, std::vector<double>(t.size(), 1.0)).centre_of_mass_m;
  size_t best = 0;
  for (size_t k = 1; k < t.size(); ++k)
    if ((t.centres[k] - com).norm() + t.radii[k] > (t.centres[best] - com).norm() + t.radii[best]) best = k;
  return Quat::FromTwoVectors(t.centres[best] - com, -Vec3::UnitZ());
}

}  // namespace

// A rigid clod of the paper's 10 mm spheres thrown onto steel at 0.2 m/s, landing on its outermost sphere straight
// below its centre of mass: the ratio of its centre's vertical speeds after and before the impact is the soil-steel
// restitution 0.40. Before the fix the wall contacts damped with the member sphere's mass, sqrt(m_sphere / M_clod)
// of the damping asked for.
TEST(RigidClod, DroppedFlatOnSteelReboundsWithThePairsRestitution) {
  for (const double diameter : {0.05, 0.09, 0.13}) {
    Model m = paper_model();
    // no gravity: on the paper's soft soil a 90 mm clod's impact on one sphere lasts about 20 ms, in which gravity
    // would take 0.2 m/s from it; the restitution is the impact's alone (as Chung & Ooi's impact tests are)
    m.gravity = Vec3::Zero();
    add_steel_floor(m);
    const ClodTemplate& t = paper_clod(diameter);
    State s;
    const double gap = 0.002;  // m, above the plate
    const Quat turn = outermost_sphere_down(t);
    const std::int32_t c =
        add_clod(s, t, Vec3(0, 0, gap - lowest_surface(t, turn)), turn, kSoil, kRho, 0, 0, ClodKind::Rigid);
    const double v0 = 0.2;  // m/s, downwards
    s.clumps.velocity[static_cast<size_t>(c)] = Vec3(0, 0, -v0);
    for (size_t k = 0; k < s.particles.size(); ++k) s.particles.velocity[k] = Vec3(0, 0, -v0);
    Simulation sim(std::move(m), std::move(s));
    double v_in = 0, v_out = 0;
    bool touched = false;
    int max_touching = 0;
    for (int step = 0; step < 20000; ++step) {
      sim.step();
      const auto& wc = sim.state().wall_contacts;
      int touching = 0;
      for (auto f : wc.touching) touching += f;
      const double vz = sim.state().clumps.velocity[0].z();
      if (!touched) v_in = std::min(v_in, vz);
      if (touching > 0) touched = true;
      max_touching = std::max(max_touching, touching);
      if (touched && touching == 0) {  // left the plate: the rebound speed
        v_out = vz;
        break;
      }
    }
    const double e = v_out / -v_in;
    std::printf("%.0f mm rigid clod (%zu spheres, %.3f kg) on steel: in %.4f m/s, out %.4f m/s, e = %.3f "
                "(%d member contacts at most)\n",
                diameter * 1e3, t.size(), sim.state().clumps.mass[0], v_in, v_out, e, max_touching);
    EXPECT_TRUE(touched);
    EXPECT_NEAR(e, 0.40, 0.03) << diameter * 1e3 << " mm clod";
  }
}

namespace {

// A round clod that rolls smoothly: two parallel rings of 5 mm spheres at y = +-d, their centres on circles of
// radius ring_radius about the y axis, 0.01 rad apart (an angular step of 0.005 rad is the geometric resistance of
// the bumps, tan = 0.005, below the tests' margin of 0.02). It rests on one sphere of each ring; the rolling axis
// is y, and the distance from each contact point to the centre of mass is sqrt(R^2 + d^2), R its height.
struct RingClod {
  double ring_radius = 0.040, d = 0.010, r = 0.005;
  int per_ring = 628;
};

std::int32_t add_ring_clod(State& s, const RingClod& q, const Vec3& centre) {
  std::vector<ParticleIndex> members;
  for (const double y : {-q.d, q.d})
    for (int k = 0; k < q.per_ring; ++k) {
      const double a = 2 * pi * k / q.per_ring;
      const Vec3 x = centre + Vec3(q.ring_radius * std::sin(a), y, -q.ring_radius * std::cos(a));
      members.push_back(s.particles.add(static_cast<ParticleId>(s.particles.size()), x, q.r, kRho, kSoil, 0));
    }
  return s.clumps.make(s.particles, members);
}

struct TiltRun {
  double travel_m;   // of the centre of mass along the slope in 2 s
  double height_m;   // R: the centre's height above the surface at the start
  double late_travel_m;  // of the centre of mass in the second of the 2 s (creep once set down)
};

// The clod on a horizontal surface (a steel plate, or a plane of soil: one fixed soil sphere of 50 m radius) under
// gravity tilted by theta about y, for 2 s from rest.
TiltRun tilt_run(const ContactLaw& law, bool on_soil, double tan_theta) {
  Model m = paper_model(law);
  const double theta = std::atan(tan_theta);
  m.gravity = 9.81 * Vec3(std::sin(theta), 0, -std::cos(theta));
  m.time_step_s = 1e-4;
  State s;
  const RingClod q;
  const double big = 50.0;
  if (on_soil) {
    m.domain_lo = Vec3(-60, -60, -110);
    m.domain_hi = Vec3(60, 60, 10);
    const ParticleIndex b = s.particles.add(0, Vec3(0, 0, -big), big, kRho, kSoil);
    s.particles.inv_mass[static_cast<size_t>(b)] = 0.0;  // fixed
    s.particles.inv_inertia[static_cast<size_t>(b)] = 0.0;
  } else {
    add_steel_floor(m);
  }
  // the rings' lowest spheres touch the surface at the static Hertz overlap, roughly: start 0.1 mm in
  const double height = q.ring_radius + q.r - 1e-4;
  add_ring_clod(s, q, Vec3(0, 0, height));
  Simulation sim(std::move(m), std::move(s));
  const Vec3 x0 = sim.state().clumps.position[0];
  sim.advance(10000);
  const Vec3 x1 = sim.state().clumps.position[0];
  sim.advance(10000);
  return {(sim.state().clumps.position[0] - x0).x(), height, (sim.state().clumps.position[0] - x1).x()};
}

ContactLaw law_with(RollingPart rolling, RollingConvention conv) {
  ContactLaw l;
  l.rolling = rolling;
  l.rolling_convention = conv;
  return l;
}

}  // namespace

// EDEM's arm (the contact point's distance from the clod's centre of mass): static for tan(theta) below
// mu_r sqrt(R^2 + d^2) / R and rolling above, on steel (mu_r 0.15) and on soil (mu_r 0.10), with the constant
// directional torque and with the EPSD law (fully mobilised at mu_r R_r F_n). One diameter: 0.09 m. Below the threshold
// the clod comes to rest once set down, and stays: it moves less than a nanometre in the second second. (With each
// contact's torque capped at what stops the rotation by itself, the constant torque let it creep on at tau dt / I:
// 0.16 mm in that second on steel, 0.10 mm on soil; dem/rolling_brake.h.)
TEST(RigidClod, RoundClodOnATiltedPlateStaysBelowTheRollingFrictionAndRollsAbove) {
  const RingClod q;
  const double diameter = 2 * (q.ring_radius + q.r);
  struct Case {
    const char* name;
    RollingPart part;
    bool on_soil;
    double mu_r;
  };
  for (const Case& c : {Case{"cdt on steel", RollingPart::ConstantDirectionalTorque, false, 0.15},
                        Case{"cdt on soil", RollingPart::ConstantDirectionalTorque, true, 0.10},
                        Case{"epsd on steel", RollingPart::ElasticPlasticSpringDashpot, false, 0.15}}) {
    const ContactLaw law = law_with(c.part, RollingConvention::Edem);
    const double R = q.ring_radius + q.r;
    const double tan_c = c.mu_r * std::sqrt(R * R + q.d * q.d) / R;  // the closed form's threshold
    const TiltRun below = tilt_run(law, c.on_soil, tan_c - 0.02);
    const TiltRun above = tilt_run(law, c.on_soil, tan_c + 0.02);
    std::printf("%s: threshold tan %.4f; at tan %.4f the clod moved %.4f m in 2 s (%.3g m in the second), at tan %.4f "
                "%.4f m\n", c.name, tan_c, tan_c - 0.02, below.travel_m, below.late_travel_m, tan_c + 0.02, above.travel_m);
    EXPECT_LT(std::abs(below.travel_m), diameter) << c.name;
    EXPECT_LT(std::abs(below.late_travel_m), 1e-9) << c.name;
    EXPECT_GT(above.travel_m, diameter) << c.name;
  }
}

// The 'relative' convention (rollsim before EDEM's form) takes the member sphere's radius as the arm: the clod's
// threshold is mu_r r / R = 0.017 on steel, so it rolls at tan 0.13, where EDEM's form holds it.
TEST(RigidClod, RelativeConventionTakesTheMemberRadiusAndTheClodRollsAtLowTilt) {
  const TiltRun rel =
      tilt_run(law_with(RollingPart::ConstantDirectionalTorque, RollingConvention::Relative), false, 0.13);
  const TiltRun edem = tilt_run(law_with(RollingPart::ConstantDirectionalTorque, RollingConvention::Edem), false, 0.13);
  std::printf("tan 0.13 on steel: relative moved %.3f m, edem %.4f m in 2 s\n", rel.travel_m, edem.travel_m);
  EXPECT_GT(rel.travel_m, 0.09);
  EXPECT_LT(std::abs(edem.travel_m), 0.01);
}

// EDEM's form with the member sphere's own arm (contact_law.rolling_arm: sphere_centre, the other reading of EDEM's
// help): the same threshold mu_r r / R = 0.017 as 'relative', so the clod rolls at tan 0.13 too, and below that
// threshold it comes to rest as the clod's arm does (the kick's brake, dem/rolling_brake.h): at tan 0.005 it moves
// less than a nanometre in the second second.
TEST(RigidClod, EdemsFormWithTheSpheresArmRollsAtLowTiltAndRestsBelowItsThreshold) {
  ContactLaw law = law_with(RollingPart::ConstantDirectionalTorque, RollingConvention::Edem);
  law.rolling_arm = RollingArm::SphereCentre;
  const TiltRun rolls = tilt_run(law, false, 0.13);
  const TiltRun rests = tilt_run(law, false, 0.005);
  std::printf("sphere's arm on steel: tan 0.13 moved %.3f m in 2 s; tan 0.005 %.2e m in the second second\n",
              rolls.travel_m, rests.late_travel_m);
  EXPECT_GT(rolls.travel_m, 0.09);
  EXPECT_LT(std::abs(rests.late_travel_m), 1e-9);
}

namespace {

// A sphere of radius r on a steel plate spinning about the vertical (twisting) at w0 for 0.01 s: its spin, rad/s.
double twisting_spin_after(RollingConvention conv, double w0) {
  Model m = paper_model(law_with(RollingPart::ConstantDirectionalTorque, conv));
  add_steel_floor(m);
  m.time_step_s = 2e-5;
  const double r = 0.005;
  const double mass = 4.0 / 3.0 * pi * r * r * r * kRho;
  const double Es = kernels::effective_youngs_modulus(fixtures::soil().youngs_modulus_Pa(), fixtures::soil().poisson_ratio,
                                                      fixtures::steel().youngs_modulus_Pa(), fixtures::steel().poisson_ratio);
  const double overlap = std::pow(3.0 * mass * 9.81 / (4.0 * Es * std::sqrt(r)), 2.0 / 3.0);
  State s;
  s.particles.add(0, Vec3(0, 0, r - overlap), r, kRho, kSoil);
  s.particles.angular_velocity[0] = Vec3(0, 0, w0);
  Simulation sim(std::move(m), std::move(s));
  sim.advance(500);
  return sim.state().particles.angular_velocity[0].z();
}

}  // namespace

// Twisting: EDEM's form opposes the sphere's own rotation, so a spin about the normal slows at
// dw/dt = mu_r m g (r - delta) / (2/5 m r^2) as the relative form's does; LIGGGHTS' cdt removes the twisting part and
// leaves the spin alone (no torsion law here either).
TEST(RollingConventions, TwistingIsResistedByEdemsAndTheRelativeFormAndNotByLiggghts) {
  const double w0 = 20.0, r = 0.005, mu_r = 0.15, t = 0.01;
  const double slowing = mu_r * 9.81 * r / (0.4 * r * r);  // rad/s^2, within the overlap's 1 %
  for (const RollingConvention conv : {RollingConvention::Edem, RollingConvention::Relative}) {
    const double w = twisting_spin_after(conv, w0);
    std::printf("%s: spin %.3f rad/s after %.1f s, closed form %.3f\n", std::string(rolling_convention_name(conv)).c_str(),
                w, t, w0 - slowing * t);
    EXPECT_NEAR(w, w0 - slowing * t, 0.02 * slowing * t);
  }
  EXPECT_NEAR(twisting_spin_after(RollingConvention::Liggghts, w0), w0, 1e-6 * w0);
}

// Two spheres pressed together and turning as one (no relative rotation): EDEM's form puts mu_r F_n R_i against each
// one's own rotation, R_i the contact point's distance from its centre (the contact hands that bound to the kick,
// dem/rolling_brake.h: no torque of its own); the relative and LIGGGHTS forms none.
TEST(RollingConventions, EdemOpposesEachParticlesOwnRotationTheOthersTheRelativeOne) {
  Model m = paper_model();
  m.finalize();
  const PairConstants& c = m.pair(kSoil, kSoil);
  const double r = 0.005, overlap = 1e-4;
  ContactGeometry g{};
  g.normal = Vec3::UnitX();
  g.overlap = overlap;
  g.R_star = r / 2;
  g.m_star = 0.5 * 4.0 / 3.0 * pi * r * r * r * kRho;
  g.arm_i = g.arm_j = r - overlap / 2;
  g.inv_inertia_i = g.inv_inertia_j = 1.0 / (0.4 * 2 * g.m_star * r * r);
  ContactKinematics k{};
  k.relative_velocity = Vec3::Zero();
  k.angular_velocity_i = k.angular_velocity_j = Vec3(0, 0, 3.0);
  k.relative_angular_velocity = Vec3::Zero();
  using Law = StaticLaw<DampingPart::HertzRestitution, TangentialPart::MindlinNoSlip, RollingPart::ConstantDirectionalTorque>;
  const double fn = kernels::hertz_normal_force(c.E_star, g.R_star, overlap);
  for (const RollingConvention conv : {RollingConvention::Edem, RollingConvention::Relative, RollingConvention::Liggghts}) {
    ContactLaw law;
    law.rolling_convention = conv;
    g.radius_i = g.radius_j = conv == RollingConvention::Edem ? g.arm_i : conv == RollingConvention::Liggghts ? g.R_star : r;
    ContactHistory h;
    const ContactResult res = evaluate_contact<Law>(law, c, g, k, h, false, m.time_step_s);
    const double want = conv == RollingConvention::Edem ? c.friction_rolling * fn * g.arm_i : 0.0;
    EXPECT_NEAR(res.rolling_bound_i, want, 1e-12) << rolling_convention_name(conv);
    EXPECT_NEAR(res.rolling_bound_j, want, 1e-12) << rolling_convention_name(conv);
    EXPECT_NEAR(res.torque_on_i.z(), 0.0, 1e-12) << rolling_convention_name(conv);
    EXPECT_NEAR(res.torque_on_j.z(), 0.0, 1e-12) << rolling_convention_name(conv);
  }
}

// A rigid clod released at rest on a plate under gravity tilted by 8 deg (sliding, rolling and rocking): its kinetic
// energy never exceeds the potential energy released, and the system's energy (kinetic + potential + elastic)
// never grows beyond 1e-6 of it. Before the fix the clod's rotation was counted once per member.
TEST(RigidClod, KineticEnergyOnASlopeNeverExceedsThePotentialEnergyReleased) {
  Model m = paper_model();
  add_steel_floor(m);
  const double theta = 8.0 * pi / 180.0;
  m.gravity = 9.81 * Vec3(std::sin(theta), 0, -std::cos(theta));
  const ClodTemplate& t = paper_clod(0.05);
  State s;
  add_clod(s, t, Vec3(0, 0, 0.001 - lowest_surface(t)), Quat::Identity(), kSoil, kRho, 0, 0, ClodKind::Rigid);
  Simulation sim(std::move(m), std::move(s));
  const EnergyBreakdown e0 = compute_energy(sim.model(), sim.state());
  double worst_gain = -1e300, worst_kinetic_excess = -1e300, released = 0;
  for (int k = 0; k < 200; ++k) {
    sim.advance(50);
    const EnergyBreakdown e = compute_energy(sim.model(), sim.state());
    released = e0.gravitational_J - e.gravitational_J;
    worst_kinetic_excess = std::max(worst_kinetic_excess, e.kinetic_J() - std::max(released, 0.0) - e0.elastic_J());
    worst_gain = std::max(worst_gain, e.total_J() - e0.total_J());
  }
  const double scale = std::max(released, 1e-3);
  std::printf("clod on 8 deg: %.4g J released, kinetic %.4g J at the end, worst gain of the total %.3g J, "
              "worst kinetic excess %.3g J\n",
              released, kinetic_energy(sim.state()), worst_gain, worst_kinetic_excess);
  EXPECT_GT(released, 0.0);
  EXPECT_LT(worst_kinetic_excess, 1e-6 * scale);
  EXPECT_LT(worst_gain, 1e-6 * scale);
  EXPECT_DOUBLE_EQ(kinetic_energy(sim.state()), compute_energy(sim.model(), sim.state()).kinetic_J());
}
