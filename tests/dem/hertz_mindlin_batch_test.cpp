// The batched Hertz-Mindlin kernel against the reference law (evaluate_contact) on random contacts in every
// regime: new and continuing contacts, sticking and sliding springs, rolling with and without the stop cap,
// no rotation, no rolling friction, in each rolling convention (EDEM's own-rotation torque, the relative rotation,
// LIGGGHTS' cdt); with the constants per lane (several materials) and shared by the batch (one
// material). With JKR lanes (EDEM's friction offset and the hysteretic one): adhesive contacts touching and apart
// (down to delta_c), beside lanes of no surface energy, which take Hertz's force. And the property the force loop's
// thread independence rests on: a contact's result does not depend on its lane or on the batch it is in.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "dem/contact/contact_response.h"
#include "dem/contact/hertz_mindlin_batch.h"
#include "dem/model.h"

namespace rollsim::dem {
namespace {

struct RandomContact {
  Vec3 d, v, wi, wj, s;
  double ri, rj, mi, mj, Ii, Ij;
  bool was_touching;
  int pair;  // material pair index
  double gamma = 0.0;  // JKR surface energy, J/m^2 (0: Hertz)
  double body_arm_i = 0.0, body_arm_j = 0.0;  // EDEM's rolling arms to clods' centres of mass, m (0: the spheres')
};

// Soil on soil and soil on a stiffer, rougher material: two pair constants.
Model two_material_model() {
  Model m;
  m.materials = {Material{"soil", 2680.0, 1.2e6, 0.38}, Material{"steel", 7850.0, 7.0e10, 0.3}};
  m.interactions = InteractionTable(2);
  m.interactions.set(0, 0, PairProperties{0.45, 0.32, 0.10, 0.0});
  m.interactions.set(0, 1, PairProperties{0.40, 0.51, 0.15, 0.0});
  m.interactions.set(1, 1, PairProperties{0.60, 0.20, 0.0, 0.0});  // no rolling friction
  m.time_step_s = 1e-5;
  m.finalize();
  return m;
}

// one_pair >= 0: every contact of that material pair (a batch with shared constants)
std::vector<RandomContact> random_contacts(int count, unsigned seed, int one_pair = -1) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
  auto vec = [&](double scale) -> Vec3 { return Vec3(u(rng), u(rng), u(rng)) * scale; };
  std::vector<RandomContact> out;
  for (int c = 0; c < count; ++c) {
    RandomContact k;
    k.ri = 0.004 + 0.004 * pos(rng);
    k.rj = 0.004 + 0.004 * pos(rng);
    const double overlap = (0.0005 + 0.05 * pos(rng)) * std::min(k.ri, k.rj);
    k.d = vec(1.0).normalized() * (k.ri + k.rj - overlap);
    k.v = vec(c % 5 == 0 ? 1.0 : 0.05);
    k.wi = c % 7 == 0 ? Vec3(Vec3::Zero()) : vec(c % 3 == 0 ? 50.0 : 0.01);  // fast, slow (capped), or none
    k.wj = c % 7 == 0 ? Vec3(k.wi) : vec(c % 3 == 0 ? 50.0 : 0.01);
    // stretches from nothing to well beyond the Coulomb limit (sliding)
    k.s = vec(c % 4 == 0 ? 1e-3 : 1e-6);
    k.was_touching = c % 6 != 0;
    k.mi = 2680.0 * 4.18879 * k.ri * k.ri * k.ri;
    k.mj = 2680.0 * 4.18879 * k.rj * k.rj * k.rj;
    k.Ii = 0.4 * k.mi * k.ri * k.ri;
    k.Ij = 0.4 * k.mj * k.rj * k.rj;
    k.pair = one_pair >= 0 ? one_pair : c % 3 == 0 ? 1 : c % 3 == 1 ? 0 : 3;
    out.push_back(k);
  }
  return out;
}

// JKR lanes: three in four adhesive (gamma 5.5 J/m^2, the paper's soil), a third of those apart within delta_c (a
// gap of up to 0.95 |delta_c|, as the force loop lists them), the rest of no surface energy (touching, Hertz's).
std::vector<RandomContact> random_jkr_contacts(int count, unsigned seed, const Model& m, int one_pair = -1) {
  auto out = random_contacts(count, seed, one_pair);
  std::mt19937_64 rng(seed + 1000);
  std::uniform_real_distribution<double> pos(0.0, 1.0);
  for (size_t c = 0; c < out.size(); ++c) {
    RandomContact& k = out[c];
    if (c % 4 == 3) continue;
    k.gamma = 5.5;
    if (c % 3 != 0) continue;
    const double R_star = k.ri * k.rj / (k.ri + k.rj);
    const double delta_c = kernels::jkr_critical_overlap(m.pair_constants[static_cast<size_t>(k.pair)].E_star, R_star, k.gamma);
    const double overlap = 0.95 * pos(rng) * delta_c;  // <= 0
    k.d = k.d.normalized() * (k.ri + k.rj - overlap);
  }
  return out;
}

void put(HertzMindlinBatch& b, const RandomContact& k, const Model& m) {
  const int l = b.size++;
  const PairConstants& c = m.pair_constants[static_cast<size_t>(k.pair)];
  b.dx[l] = k.d.x(), b.dy[l] = k.d.y(), b.dz[l] = k.d.z();
  b.radius_i[l] = k.ri, b.radius_j[l] = k.rj;
  b.vx[l] = k.v.x(), b.vy[l] = k.v.y(), b.vz[l] = k.v.z();
  b.wix[l] = k.wi.x(), b.wiy[l] = k.wi.y(), b.wiz[l] = k.wi.z();
  b.wjx[l] = k.wj.x(), b.wjy[l] = k.wj.y(), b.wjz[l] = k.wj.z();
  b.R_star[l] = k.ri * k.rj / (k.ri + k.rj), b.m_star[l] = k.mi * k.mj / (k.mi + k.mj);
  b.inv_inertia_i[l] = 1.0 / k.Ii, b.inv_inertia_j[l] = 1.0 / k.Ij;
  if (b.shared == nullptr) {
    b.E_star[l] = c.E_star, b.G_star[l] = c.G_star;
    b.damping_factor[l] = c.damping_factor, b.tangential_damping_ratio[l] = c.tangential_damping_ratio;
    b.friction_static[l] = c.friction_static, b.friction_rolling[l] = c.friction_rolling;
  } else {
    EXPECT_EQ(b.shared, &c) << "a batch with shared constants holds contacts of one material pair only";
  }
  b.was_touching[l] = k.was_touching ? 1.0 : 0.0;
  b.surface_energy[l] = k.gamma;
  if (b.body_arms) b.rolling_arm_i[l] = k.body_arm_i, b.rolling_arm_j[l] = k.body_arm_j;
  b.sx[l] = k.s.x(), b.sy[l] = k.s.y(), b.sz[l] = k.s.z();
}

template <RollingPart R, CohesionPart C = CohesionPart::None>
ContactResult reference(const RandomContact& k, const Model& m, ContactHistory& h) {
  using Law = StaticLaw<DampingPart::HertzRestitution, TangentialPart::MindlinNoSlip, R, C>;
  const double dist = k.d.norm();
  const Vec3 n = k.d / dist;
  const double overlap = k.ri + k.rj - dist;
  ContactGeometry g;
  g.normal = n;
  g.overlap = overlap;
  g.R_star = k.ri * k.rj / (k.ri + k.rj);
  g.m_star = k.mi * k.mj / (k.mi + k.mj);
  g.arm_i = k.ri - 0.5 * overlap;
  g.arm_j = k.rj - 0.5 * overlap;
  // the arms as the force loop sets them for two spheres (set_rolling_geometry)
  const RollingConvention conv = m.law.rolling_convention;
  g.radius_i = conv == RollingConvention::Edem ? g.arm_i : conv == RollingConvention::Liggghts ? g.R_star : k.ri;
  g.radius_j = conv == RollingConvention::Edem ? g.arm_j : conv == RollingConvention::Liggghts ? g.R_star : k.rj;
  if (conv == RollingConvention::Edem && k.body_arm_i > 0.0) g.radius_i = k.body_arm_i, g.radius_j = k.body_arm_j;
  g.inv_inertia_i = 1.0 / k.Ii;
  g.inv_inertia_j = 1.0 / k.Ij;
  g.rolling_inertia = 0.0;
  g.surface_energy_J_m2 = k.gamma;
  ContactKinematics kin;
  kin.relative_velocity = k.v - (g.arm_i * k.wi + g.arm_j * k.wj).cross(n);
  kin.relative_angular_velocity = k.wi - k.wj;
  kin.angular_velocity_i = k.wi;
  kin.angular_velocity_j = k.wj;
  h.tangential_displacement = k.s;
  return evaluate_contact<Law>(m.law, m.pair_constants[static_cast<size_t>(k.pair)], g, kin, h, k.was_touching,
                               m.time_step_s);
}

// |a - b| within rel of the larger magnitude (round-off: a few ulps of the terms summed)
void expect_close(const Vec3& a, const Vec3& b, double scale, const char* what, int c) {
  for (int e = 0; e < 3; ++e) EXPECT_NEAR(a[e], b[e], 1e-12 * scale) << what << " component " << e << " contact " << c;
}

// Lane l of an evaluated batch against the reference's result r and history h (contact c).
// bounds: the law sums EDEM's rolling-resistance bounds (uses_rolling_bounds): the lanes write them only then
void expect_lane_matches(const HertzMindlinBatch& b, int l, const ContactResult& r, const ContactHistory& h, int c,
                         bool bounds) {
  const double fscale = r.force_on_i.norm() + 1e-30;
  const double tscale = r.torque_on_i.norm() + r.torque_on_j.norm() + 1e-30;
  expect_close(Vec3(b.fx[l], b.fy[l], b.fz[l]), r.force_on_i, fscale, "force", c);
  expect_close(Vec3(b.tix[l], b.tiy[l], b.tiz[l]), r.torque_on_i, tscale, "torque on i", c);
  expect_close(Vec3(b.tjx[l], b.tjy[l], b.tjz[l]), r.torque_on_j, tscale, "torque on j", c);
  expect_close(Vec3(b.sx[l], b.sy[l], b.sz[l]), h.tangential_displacement, h.tangential_displacement.norm() + 1e-30,
               "spring", c);
  // EDEM's rolling resistance bounds; under the other laws the reference's are 0 and the lanes' are not read
  if (!bounds) {
    EXPECT_EQ(r.rolling_bound_i + r.rolling_bound_j, 0.0) << "contact " << c;
    return;
  }
  const double bscale = r.rolling_bound_i + r.rolling_bound_j + 1e-30;
  EXPECT_NEAR(b.bound_i[l], r.rolling_bound_i, 1e-12 * bscale) << "rolling bound on i, contact " << c;
  EXPECT_NEAR(b.bound_j[l], r.rolling_bound_j, 1e-12 * bscale) << "rolling bound on j, contact " << c;
}

// shared_pair >= 0: all contacts of that pair, its constants shared by the batch
template <RollingPart Rolling>
void check_against_reference(unsigned seed, int shared_pair = -1,
                             RollingConvention conv = RollingConvention::Relative) {
  Model m = two_material_model();
  m.law.rolling_convention = conv;
  const auto contacts = random_contacts(200, seed, shared_pair);
  int sliding = 0, capped = 0;
  for (size_t first = 0; first < contacts.size(); first += HertzMindlinBatch::kLanes) {
    HertzMindlinBatch b;
    if (shared_pair >= 0) b.shared = &m.pair_constants[static_cast<size_t>(shared_pair)];
    for (size_t c = first; c < std::min(contacts.size(), first + HertzMindlinBatch::kLanes); ++c) put(b, contacts[c], m);
    evaluate_hertz_mindlin_batch<Rolling>(b, conv, m.time_step_s);
    for (int l = 0; l < b.size; ++l) {
      const int c = static_cast<int>(first) + l;
      ContactHistory h;
      const ContactResult r = reference<Rolling>(contacts[static_cast<size_t>(c)], m, h);
      expect_lane_matches(b, l, r, h, c,
                          Rolling == RollingPart::ConstantDirectionalTorque && conv == RollingConvention::Edem);
      // regimes reached: the spring at the Coulomb limit, the rolling torque capped (edem: where the kick's brake would
      // stop the rotation within the step, dem/rolling_brake.h; the contact itself hands on only the bound)
      const RandomContact& k = contacts[static_cast<size_t>(c)];
      if ((h.tangential_displacement - k.s).norm() > 0.5 * k.s.norm() && k.was_touching && k.s.norm() > 1e-4) ++sliding;
      const PairConstants& pc = m.pair_constants[static_cast<size_t>(k.pair)];
      const double overlap = k.ri + k.rj - k.d.norm(), Rs = k.ri * k.rj / (k.ri + k.rj);
      const double fn_el = 4.0 / 3.0 * pc.E_star * std::sqrt(Rs * overlap) * overlap;
      const double T_dt = pc.friction_rolling * fn_el * m.time_step_s;  // the torque's impulse per unit arm
      bool cap = false;
      if (conv == RollingConvention::Edem)
        cap = k.wi.norm() > 0 && T_dt * (k.ri - 0.5 * overlap) / k.Ii > k.wi.norm();
      else if (conv == RollingConvention::Liggghts)
        cap = T_dt * Rs * (1 / k.Ii + 1 / k.Ij) > ((k.wi - k.wj) - k.d.normalized() * k.d.normalized().dot(k.wi - k.wj)).norm();
      else
        cap = T_dt * (k.ri / k.Ii + k.rj / k.Ij) > (k.wi - k.wj).norm();
      if (Rolling == RollingPart::ConstantDirectionalTorque && pc.friction_rolling > 0 && k.wi != k.wj && cap)
        ++capped;
    }
  }
  EXPECT_GT(sliding, 10);
  if (Rolling == RollingPart::ConstantDirectionalTorque) {
    EXPECT_GT(capped, 10);
  }
}

// The JKR lanes against evaluate_contact with JKR's cohesion part (dem/contact/parts/jkr_cohesion.h) in its convention.
// body_arms: the contacts are of clod members, EDEM's rolling arms those of their clods (25 to 65 mm)
template <RollingPart Rolling, BatchCohesion Cohesion>
void check_jkr_against_reference(unsigned seed, int shared_pair, RollingConvention conv, bool body_arms = false) {
  Model m = two_material_model();
  m.law.rolling_convention = conv;
  constexpr bool kJkr = Cohesion != BatchCohesion::None;
  m.law.cohesion = kJkr ? CohesionPart::Jkr : CohesionPart::None;
  m.law.jkr_convention = Cohesion == BatchCohesion::JkrEdem ? JkrConvention::Edem : JkrConvention::Hysteretic;
  auto contacts = kJkr ? random_jkr_contacts(200, seed, m, shared_pair) : random_contacts(200, seed, shared_pair);
  if (body_arms) {
    std::mt19937_64 rng(seed + 2000);
    std::uniform_real_distribution<double> arm(0.025, 0.065);
    for (auto& k : contacts) k.body_arm_i = arm(rng), k.body_arm_j = arm(rng);
  }
  int apart = 0, hertz = 0, sliding = 0;
  for (size_t first = 0; first < contacts.size(); first += HertzMindlinBatch::kLanes) {
    HertzMindlinBatch b;
    if (shared_pair >= 0) b.shared = &m.pair_constants[static_cast<size_t>(shared_pair)];
    b.body_arms = body_arms;
    for (size_t c = first; c < std::min(contacts.size(), first + HertzMindlinBatch::kLanes); ++c) put(b, contacts[c], m);
    evaluate_hertz_mindlin_batch<Rolling, Cohesion>(b, conv, m.time_step_s);
    for (int l = 0; l < b.size; ++l) {
      const int c = static_cast<int>(first) + l;
      const RandomContact& k = contacts[static_cast<size_t>(c)];
      ContactHistory h;
      const ContactResult r = reference<Rolling, kJkr ? CohesionPart::Jkr : CohesionPart::None>(k, m, h);
      expect_lane_matches(b, l, r, h, c,
                          Rolling == RollingPart::ConstantDirectionalTorque && conv == RollingConvention::Edem);
      apart += k.gamma > 0.0 && k.d.norm() > k.ri + k.rj;
      hertz += k.gamma == 0.0;
      if ((h.tangential_displacement - k.s).norm() > 0.5 * k.s.norm() && k.was_touching && k.s.norm() > 1e-4) ++sliding;
    }
  }
  if (kJkr) {
    EXPECT_GT(apart, 20) << "adhesive contacts apart, within delta_c";
    EXPECT_GT(hertz, 20) << "lanes without surface energy";
  }
  EXPECT_GT(sliding, 10);
}

TEST(HertzMindlinBatch, MatchesTheReferenceLawWithJkrLanesInEachConvention) {
  using enum RollingConvention;
  check_jkr_against_reference<RollingPart::ConstantDirectionalTorque, BatchCohesion::JkrEdem>(21, -1, Edem);
  check_jkr_against_reference<RollingPart::ConstantDirectionalTorque, BatchCohesion::JkrEdem>(22, 0, Edem);
  check_jkr_against_reference<RollingPart::ConstantDirectionalTorque, BatchCohesion::JkrHysteretic>(23, -1, Edem);
  check_jkr_against_reference<RollingPart::ConstantDirectionalTorque, BatchCohesion::JkrEdem>(24, -1, Liggghts);
  check_jkr_against_reference<RollingPart::ConstantDirectionalTorque, BatchCohesion::JkrHysteretic>(25, 0, Relative);
  check_jkr_against_reference<RollingPart::None, BatchCohesion::JkrEdem>(26, -1, Relative);
  check_jkr_against_reference<RollingPart::None, BatchCohesion::JkrHysteretic>(27, 0, Relative);
}

// Rigid clods' members: EDEM's rolling torque takes the arm to the clod's centre of mass (set by the force loop's
// gather), with and without JKR.
TEST(HertzMindlinBatch, MatchesTheReferenceLawWithClodMembersRollingArms) {
  using enum RollingConvention;
  check_jkr_against_reference<RollingPart::ConstantDirectionalTorque, BatchCohesion::JkrEdem>(41, -1, Edem, true);
  check_jkr_against_reference<RollingPart::ConstantDirectionalTorque, BatchCohesion::JkrEdem>(42, 0, Edem, true);
  check_jkr_against_reference<RollingPart::ConstantDirectionalTorque, BatchCohesion::JkrHysteretic>(43, 0, Edem, true);
  check_jkr_against_reference<RollingPart::ConstantDirectionalTorque, BatchCohesion::None>(44, -1, Edem, true);
  check_jkr_against_reference<RollingPart::ConstantDirectionalTorque, BatchCohesion::None>(45, 0, Edem, true);
}

TEST(HertzMindlinBatch, MatchesTheReferenceLawWithConstantTorqueRolling) {
  check_against_reference<RollingPart::ConstantDirectionalTorque>(7);
}

TEST(HertzMindlinBatch, MatchesTheReferenceLawWithEdemsAndLiggghtsRollingConventions) {
  check_against_reference<RollingPart::ConstantDirectionalTorque>(12, -1, RollingConvention::Edem);
  check_against_reference<RollingPart::ConstantDirectionalTorque>(13, 0, RollingConvention::Edem);
  check_against_reference<RollingPart::ConstantDirectionalTorque>(14, -1, RollingConvention::Liggghts);
  check_against_reference<RollingPart::ConstantDirectionalTorque>(15, 0, RollingConvention::Liggghts);
}

TEST(HertzMindlinBatch, MatchesTheReferenceLawWithoutRolling) { check_against_reference<RollingPart::None>(8); }

TEST(HertzMindlinBatch, MatchesTheReferenceLawWithConstantsSharedByTheBatch) {
  check_against_reference<RollingPart::ConstantDirectionalTorque>(10, 0);  // soil on soil: rolling friction 0.10
  check_against_reference<RollingPart::None>(11, 3);                       // steel on steel
}

TEST(HertzMindlinBatch, ResultDoesNotDependOnTheLaneOrTheBatch) {
  const Model m = two_material_model();
  for (const int shared_pair : {-1, 0}) {  // constants per lane, then shared
    const auto contacts = random_contacts(50, 9, shared_pair);
    const PairConstants* shared = shared_pair >= 0 ? &m.pair_constants[static_cast<size_t>(shared_pair)] : nullptr;
    HertzMindlinBatch all;
    all.shared = shared;
    for (const auto& k : contacts) put(all, k, m);
    evaluate_hertz_mindlin_batch<RollingPart::ConstantDirectionalTorque>(all, m.law.rolling_convention, m.time_step_s);
    for (int c : {0, 1, 7, 37, 49}) {
      HertzMindlinBatch one;
      one.shared = shared;
      for (int pad = 0; pad < c % 5; ++pad) put(one, contacts[static_cast<size_t>((c + 11) % 50)], m);  // other lanes
      const int l = one.size;
      put(one, contacts[static_cast<size_t>(c)], m);
      evaluate_hertz_mindlin_batch<RollingPart::ConstantDirectionalTorque>(one, m.law.rolling_convention, m.time_step_s);
      const double got[] = {one.fx[l], one.fy[l], one.fz[l], one.tix[l], one.tjz[l], one.sx[l], one.sy[l], one.sz[l]};
      const double want[] = {all.fx[c], all.fy[c], all.fz[c], all.tix[c], all.tjz[c], all.sx[c], all.sy[c], all.sz[c]};
      EXPECT_EQ(std::memcmp(got, want, sizeof got), 0)
          << "contact " << c << " in lane " << l << (shared ? " (shared constants)" : "");
    }
  }
}

}  // namespace
}  // namespace rollsim::dem
