// A state file (dem/io/state_file.h) with the neighbour lists (dem/io/neighbor_list_file.h) goes on bit for bit:
// a small bed of bonded clods, and one of rigid clods (clumps), falls into its bin; once it is in contact its
// state is saved, the run goes on 250 steps, and a second Simulation made from the files and the same time origin goes
// on the same 250 steps to exactly the same particles, bonds, clumps and contact histories; a third run does the same
// with EEPA, bond confinement and rate switched on (the EEPA plastic overlap and the bond overburden carried).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "dem/io/neighbor_list_file.h"
#include "dem/io/state_file.h"
#include "dem/beds/soil_bed_builder.h"
#include "paper_soil.h"
#include "tests/support/scratch_dir.h"

using namespace rollsim::dem;

namespace {

void expect_same_state(const State& a, const State& b) {
  ASSERT_EQ(a.particles.size(), b.particles.size());
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.time_s, b.time_s);
  EXPECT_EQ(a.particles.id, b.particles.id);
  EXPECT_EQ(a.particles.position, b.particles.position);
  EXPECT_EQ(a.particles.velocity, b.particles.velocity);
  EXPECT_EQ(a.particles.angular_velocity, b.particles.angular_velocity);
  EXPECT_EQ(a.particles.force, b.particles.force);
  EXPECT_EQ(a.particles.torque, b.particles.torque);
  EXPECT_EQ(a.particles.rolling_bound, b.particles.rolling_bound);  // EDEM's rolling resistance, the kick's brake
  EXPECT_EQ(a.bonds.i, b.bonds.i);
  EXPECT_EQ(a.bonds.normal_force, b.bonds.normal_force);
  EXPECT_EQ(a.bonds.shear_force, b.bonds.shear_force);
  EXPECT_EQ(a.bonds.bending_moment, b.bonds.bending_moment);
  EXPECT_EQ(a.bonds.broken_total, b.bonds.broken_total);
  EXPECT_EQ(a.clumps.position, b.clumps.position);
  EXPECT_EQ(a.clumps.angular_momentum, b.clumps.angular_momentum);
  EXPECT_EQ(a.clumps.rolling_bound, b.clumps.rolling_bound);
  EXPECT_EQ(a.pairs.partner, b.pairs.partner);
  EXPECT_EQ(a.pairs.touching, b.pairs.touching);
  ASSERT_EQ(a.pairs.history.size(), b.pairs.history.size());
  for (std::size_t k = 0; k < a.pairs.history.size(); ++k) {
    EXPECT_EQ(a.pairs.history.get(k).tangential_displacement, b.pairs.history.get(k).tangential_displacement) << k;
    EXPECT_EQ(a.pairs.history.get(k).rolling_torque, b.pairs.history.get(k).rolling_torque) << k;
    EXPECT_EQ(a.pairs.history.get(k).normal_state, b.pairs.history.get(k).normal_state) << k;  // EEPA plastic overlap
  }
  EXPECT_EQ(a.bonds.overburden_stress_Pa, b.bonds.overburden_stress_Pa);
  EXPECT_EQ(a.bonds.plastic_displacement_m, b.bonds.plastic_displacement_m);
  EXPECT_EQ(a.wall_contacts.touching, b.wall_contacts.touching);
  ASSERT_EQ(a.wall_contacts.history.size(), b.wall_contacts.history.size());
  for (std::size_t k = 0; k < a.wall_contacts.history.size(); ++k)
    EXPECT_EQ(a.wall_contacts.history[k].normal_state, b.wall_contacts.history[k].normal_state) << k;
}

// The candidate effects with history of their own: EEPA's plastic overlap in the contact records (pairs and walls)
// and confinement's overburden stress in each bond (rate and moisture keep none), and the plastic displacement of
// ductile bonds weak enough to yield as the bed lands.
constexpr double kYieldingStrength_Pa = 1.0;  // with the paper's S_n 2.1e6 N/m^3: yields at 0.5 um of stretch

void switch_effects_on(Model& m) {
  m.law.normal = NormalPart::Eepa;
  m.law.cohesion = CohesionPart::None;  // EEPA carries its own adhesion
  for (int a = 0; a < m.interactions.material_count(); ++a)
    for (int b = a; b < m.interactions.material_count(); ++b) {
      if (!m.interactions.has(a, b)) continue;
      PairProperties p = m.interactions.get(a, b);
      p.eepa.plasticity_ratio = 0.4;
      p.eepa.pull_off_force_N = 1e-3;
      p.bond.confinement_strength_ratio = 0.22;
      p.bond.confinement_bulk_density_kg_m3 = 1500.0;
      p.bond.rate_strength_gain_per_decade = 0.1;
      p.bond.normal_strength_Pa = p.bond.shear_strength_Pa = kYieldingStrength_Pa;
      p.bond.break_plastic_displacement_m = 1.0;  // yields, never breaks
      m.interactions.set(a, b, p);
    }
  m.finalize();
}

struct Variant {
  ClodKind kind;
  bool effects;  // EEPA normal law, bond confinement, rate and yield switched on
};

class CheckpointContinuation : public ::testing::TestWithParam<Variant> {};

}  // namespace

TEST_P(CheckpointContinuation, SavedStateGoesOnBitForBit) {
  SoilBedRequest q;
  q.bin_m = Vec3(0.08, 0.08, 0.04);
  q.classes = {{"fines", 0.3, 0.0}, {"small", 0.7, 0.03}};
  q.templates_per_class = 1;
  q.clod_kind = GetParam().kind;
  ClodTemplateCache cache;
  const SoilBedPlan plan = plan_soil_bed(q, cache);
  double height = 0;
  State loose = place_soil_bed(q, plan, cache, &height);
  Model m = soil_bed_model(fixtures::paper_soil_model(), q, loose, height, 1);
  m.law.bond_formation_time_s = 0.0;  // bonds from the first step, so that the saved state has them
  if (GetParam().effects) switch_effects_on(m);
  Simulation live(m, std::move(loose));
  // until the bed is in contact (the rigid clods have no bonds to touch through): spheres on spheres or walls
  const auto contacts = [&] { return live.state().pairs.touching_count() + live.state().wall_contacts.touching_count(); };
  live.advance(150);
  while (contacts() < live.state().particles.size() / 4 && live.state().step < 20000) live.advance(50);
  ASSERT_GE(contacts(), live.state().particles.size() / 4) << "the bed never landed";
  if (GetParam().kind == ClodKind::Bonded) EXPECT_GT(live.state().bonds.size(), 0u);
  if (GetParam().kind == ClodKind::Rigid) EXPECT_GT(live.state().clumps.size(), 0u);
  // EDEM's rolling resistance is in play: the saved bounds are there to compare
  const auto& bound = live.state().particles.rolling_bound;
  EXPECT_TRUE(std::any_of(bound.begin(), bound.end(), [](double b) { return b > 0.0; }));
  if (GetParam().effects) {
    // the carried values are there to compare: plastic overlaps and overburden stresses above zero
    const auto h = live.state().pairs.history.records();
    EXPECT_TRUE(std::any_of(h.begin(), h.end(), [](const ContactHistory& c) { return c.normal_state > 0.0; }));
    const auto& o = live.state().bonds.overburden_stress_Pa;
    EXPECT_TRUE(std::any_of(o.begin(), o.end(), [](double s) { return s > 0.0; }));
    // and bonds that yielded (a falling clod carries no load: on until it has landed hard enough)
    const auto yielded = [&] {
      const auto& d = live.state().bonds.plastic_displacement_m;
      return std::any_of(d.begin(), d.end(), [](double s) { return s > 0.0; });
    };
    while (!yielded() && live.state().step < 20000) live.advance(50);
    EXPECT_TRUE(yielded()) << "no bond yielded";
  }

  rollsim::test::ScratchDir dir;
  io::write_state_file(dir / "state.h5", live.state());
  live.write_neighbor_lists(dir / "lists.bin");
  Simulation resumed(m, io::read_state_file(dir / "state.h5"));
  resumed.read_neighbor_lists(dir / "lists.bin");
  resumed.set_time_origin(live.time_origin_s(), live.time_origin_step());
  // the lists read back keep the history slots of this law's parts only, as the live run's do
  EXPECT_EQ(resumed.state().pairs.history.keeps_normal_state(), GetParam().effects);  // EEPA's plastic overlap
  EXPECT_EQ(resumed.state().pairs.history.keeps_rolling_torque(), live.state().pairs.history.keeps_rolling_torque());
  EXPECT_EQ(resumed.state().pairs.history.keeps_normal_state(), live.state().pairs.history.keeps_normal_state());

  live.advance(250);
  resumed.advance(250);
  EXPECT_GT(contacts(), live.state().particles.size() / 4);  // still in contact
  EXPECT_GT(live.neighbors().stats().rebuilds, 2);  // rebuilt (and re-sorted) on the way
  expect_same_state(live.state(), resumed.state());
  EXPECT_EQ(live.neighbors().stats().rebuilds, resumed.neighbors().stats().rebuilds);
}

INSTANTIATE_TEST_SUITE_P(BondedAndRigidClods, CheckpointContinuation,
                         ::testing::Values(Variant{ClodKind::Bonded, false}, Variant{ClodKind::Rigid, false},
                                           Variant{ClodKind::Bonded, true}));

TEST(NeighborListFile, OfOtherParticlesOrCutShortIsRefused) {
  Model m = fixtures::two_material_model(PairProperties{});
  m.time_step_s = 1e-5;
  State s;
  s.particles.add(0, Vec3(0, 0, 0), 0.005, 2680.0, 0);
  s.particles.add(1, Vec3(0.0099, 0, 0), 0.005, 2680.0, 0);
  Simulation sim(m, s);
  rollsim::test::ScratchDir dir;
  sim.write_neighbor_lists(dir / "lists.bin");
  State other = sim.state();
  other.particles.id[1] = 7;
  Simulation wrong(m, other);
  EXPECT_THROW(wrong.read_neighbor_lists(dir / "lists.bin"), io::InputError);
  std::filesystem::resize_file(dir / "lists.bin", std::filesystem::file_size(dir / "lists.bin") - 5);
  Simulation same(m, sim.state());
  try {
    same.read_neighbor_lists(dir / "lists.bin");
    ADD_FAILURE() << "a cut-short file was read";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cut short"), std::string::npos) << e.what();
  }
}
