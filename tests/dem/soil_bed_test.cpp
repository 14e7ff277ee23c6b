// The tilled-soil bed builder (dem/beds/soil_bed_builder.h): Table 1 read, the bed's volume fractions against it, a
// small bed settled under gravity with a rough top, saved and read back (dem/io/state_file.h), and the reloaded bed
// going on at rest.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <random>

#include "dem/io/state_file.h"
#include "dem/beds/soil_bed_builder.h"
#include "paper_soil.h"

using namespace rollsim::dem;

namespace {

const std::filesystem::path kTable1 =
    std::filesystem::path(ROLLSIM_SOURCE_DIR) / "data" / "paper" / "table1_clod_size_distribution.csv";

}  // namespace

TEST(SoilBed, ReadsTable1OfThePaper) {
  const auto classes = read_clod_size_distribution(kTable1, paper_clod_diameters());
  ASSERT_EQ(classes.size(), 5u);
  EXPECT_EQ(classes[3].label, "70-109");
  EXPECT_NEAR(classes[3].volume_fraction, 0.440, 1e-12);  // the table sums to 100.0 %
  EXPECT_EQ(classes[0].clod_diameter_m, 0.0);              // fines
  EXPECT_EQ(classes[4].clod_diameter_m, 0.13);
  EXPECT_THROW(read_clod_size_distribution(kTable1, {{"<=10", 0.0}}), std::invalid_argument);
}

TEST(SoilBed, VolumeFractionsFollowTable1) {
  // Table 1's fractions with smaller clods (30, 50, 70 mm for the three clod classes) so that the test packs its
  // templates in seconds; the paper's 50 / 90 / 130 mm bed is built the same way (docs/clods.md).
  const std::map<std::string, double> diameters = {
      {"<=10", 0.0}, {"10-29", 0.0}, {"30-69", 0.03}, {"70-109", 0.05}, {"110-150", 0.07}};
  SoilBedRequest q;
  q.bin_m = Vec3(0.3, 0.2, 0.1);
  q.classes = read_clod_size_distribution(kTable1, diameters);
  q.templates_per_class = 1;
  ClodTemplateCache cache;
  const SoilBedPlan plan = plan_soil_bed(q, cache);
  double height = 0;
  const State loose = place_soil_bed(q, plan, cache, &height);
  // tolerance: a class gets whole clods, so its own share can miss by half a clod; and every class's
  // rounding changes the total the shares are of, which moves each share by up to its fraction times the
  // sum of all the classes' half clods (the 11 clods of 70 mm are 2.9 % of the bed each)
  auto half_clod_of = [&](const auto& c) {
    return c.clods > 0 ? 0.5 * c.solid_volume_m3 / static_cast<double>(c.clods) / plan.solid_volume_m3
                       : 0.5 * 4.0 / 3.0 * std::numbers::pi * 1.25e-7 / plan.solid_volume_m3;
  };
  double all_half_clods = 0;
  for (const auto& c : plan.classes) all_half_clods += half_clod_of(c);
  double spheres = 0;
  for (const auto& c : plan.classes) {
    const double half_clod = half_clod_of(c);
    const double tolerance = half_clod + c.size_class.volume_fraction * all_half_clods;
    std::printf("class %-7s: %3lld clods, %5lld spheres, volume fraction %.4f (Table 1: %.4f, tolerance %.4f)\n",
                c.size_class.label.c_str(), static_cast<long long>(c.clods), static_cast<long long>(c.spheres),
                c.achieved_fraction, c.size_class.volume_fraction, tolerance);
    EXPECT_NEAR(c.achieved_fraction, c.size_class.volume_fraction, tolerance) << c.size_class.label;
    spheres += static_cast<double>(c.spheres);
  }
  // what was placed is what was planned: count each class's spheres by the body they belong to
  ASSERT_EQ(static_cast<double>(loose.particles.size()), spheres);
  std::map<std::int32_t, int> per_body;
  for (size_t i = 0; i < loose.particles.size(); ++i) per_body[loose.particles.body[i]]++;
  std::int64_t clods = 0;
  for (const auto& c : plan.classes) clods += c.clods;
  EXPECT_EQ(static_cast<std::int64_t>(per_body.size()) - (per_body.count(-1) ? 1 : 0), clods);
  // inside the bin, and no sphere touches a sphere of another clod or a fine
  const Particles& p = loose.particles;
  double worst = -1;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec3& x = p.position[i];
    EXPECT_TRUE(x.x() > 0 && x.x() < q.bin_m.x() && x.y() > 0 && x.y() < q.bin_m.y() && x.z() > 0 && x.z() < height);
    for (size_t j = i + 1; j < p.size(); ++j)
      if (p.body[i] < 0 || p.body[i] != p.body[j])
        worst = std::max(worst, p.radius[i] + p.radius[j] - (x - p.position[j]).norm());
  }
  EXPECT_LT(worst, 0.0) << "spheres of different clods overlap by " << worst << " m";
  std::printf("loose bed: %zu spheres in %lld clods and fines, %.3f m tall\n", loose.particles.size(),
              static_cast<long long>(clods), height);
}

// The penetrometer's sample (soil_bed.one_clod): whatever bin and solid fraction say, one clod, set down on the
// floor (its lowest sphere touching z = 0) rather than dropped, so that it starts at rest on its plate.
TEST(SoilBed, OneClodIsOneClodSetDownOnTheFloor) {
  SoilBedRequest q;
  q.bin_m = Vec3(0.14, 0.14, 0.09);
  q.bed_solid_fraction = 0.05;  // 0.3 clods' worth: rounding alone would place none
  q.classes = {{"clod", 1.0, 0.09}};
  q.templates_per_class = 1;
  q.one_clod = true;
  ClodTemplateCache cache;
  const SoilBedPlan plan = plan_soil_bed(q, cache);
  ASSERT_EQ(plan.classes.size(), 1u);
  EXPECT_EQ(plan.classes[0].clods, 1);
  const State loose = place_soil_bed(q, plan, cache);
  double lowest = 1.0;
  for (std::size_t i = 0; i < loose.particles.size(); ++i) {
    EXPECT_EQ(loose.particles.body[i], 0);
    lowest = std::min(lowest, loose.particles.position[i].z() - loose.particles.radius[i]);
  }
  EXPECT_NEAR(lowest, 0.0, 1e-15);
  q.classes = {{"fines", 0.5, 0.0}, {"clod", 0.5, 0.09}};
  EXPECT_THROW(plan_soil_bed(q, cache), std::invalid_argument);  // one clod means a table of one clod class
}

// Set down on its flattest face (soil_bed.one_clod_face: flattest, "placed horizontally"), the clod's centre of
// mass is lower over the floor than turned at random, seed for seed: of 64 rotations the seed draws, the lowest.
TEST(SoilBed, OneClodOnItsFlattestFaceHasItsCentreOfMassLowest) {
  SoilBedRequest q;
  q.bin_m = Vec3(0.10, 0.10, 0.05);
  q.classes = {{"clod", 1.0, 0.05}};
  q.templates_per_class = 1;
  q.one_clod = true;
  ClodTemplateCache cache;
  const SoilBedPlan plan = plan_soil_bed(q, cache);
  auto centre_height = [&](bool flattest, std::uint64_t seed) {
    q.seed = seed;
    q.one_clod_on_flattest_face = flattest;
    const State s = place_soil_bed(q, plan, cache);
    double z = 0.0, mass = 0.0;
    for (std::size_t i = 0; i < s.particles.size(); ++i) z += s.particles.mass[i] * s.particles.position[i].z(), mass += s.particles.mass[i];
    return z / mass;  // over the floor: the lowest sphere touches z = 0
  };
  double random_sum = 0.0, flattest_sum = 0.0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const double r = centre_height(false, seed), f = centre_height(true, seed);
    EXPECT_LE(f, r) << seed;
    random_sum += r, flattest_sum += f;
    std::printf("seed %llu: centre of mass %.2f mm over the floor turned at random, %.2f mm on its flattest face\n",
                static_cast<unsigned long long>(seed), 1e3 * r, 1e3 * f);
  }
  EXPECT_LT(flattest_sum / 4, random_sum / 4 - 1.5e-3);  // 2.8 mm lower on average for the 50 mm clod
}

TEST(SoilBed, SmallBedSettlesWithARoughTopIsSavedAndGoesOnAtRestWhenReadBack) {
  // a 12 x 12 cm bin, 5 cm deep: 30 and 50 mm bonded clods and fines, the paper's soil
  SoilBedRequest q;
  q.bin_m = Vec3(0.12, 0.12, 0.05);
  q.classes = {{"fines", 0.2, 0.0}, {"small", 0.3, 0.03}, {"large", 0.5, 0.05}};
  q.templates_per_class = 1;
  ClodTemplateCache cache;
  const SoilBedPlan plan = plan_soil_bed(q, cache);
  double height = 0;
  State loose = place_soil_bed(q, plan, cache, &height);
  Model m = soil_bed_model(fixtures::paper_soil_model(), q, loose, height, 1);
  Simulation sim(m, std::move(loose));
  // 2.5 s: with EDEM's JKR form (the default: attraction from delta_c on approach, the adhesion energy released into
  // motion and not lost at making and breaking) this bed comes to rest in 2.02 s; with the hysteretic form it did in
  // 0.83 s
  const SettleReport rep = settle_soil_bed(sim, q.bin_m.z(), 2.5, 1e-6);
  const SurfaceProfile top = surface_profile(sim.state().particles, q.bin_m, 0.01);
  std::printf("small bed: %zu spheres settled in %.3f s (KE %.2e J), %lld bonds intact, %lld broken; top at %.4f m, "
              "S_d %.4f m\n",
              sim.state().particles.size(), rep.time_s, rep.kinetic_energy_J, static_cast<long long>(rep.bonds),
              static_cast<long long>(rep.broken_bonds), top.mean_height_m, top.flatness_Sd_m);
  EXPECT_LT(rep.time_s, 2.5) << "did not come to rest";
  EXPECT_GT(rep.bonds, 0);
  EXPECT_NEAR(top.mean_height_m / q.bin_m.z(), 1.0, 0.35);
  EXPECT_GT(top.flatness_Sd_m, 0.2 * q.packing.sphere_radius_m);  // clods stick out: rough
  for (const Vec3& x : sim.state().particles.position) EXPECT_LT(x.z(), height);

  const auto file = std::filesystem::temp_directory_path() / "rollsim_soil_bed_test.h5";
  io::write_state_file(file, sim.state());
  const State back = io::read_state_file(file);
  const State& now = sim.state();
  ASSERT_EQ(back.particles.size(), now.particles.size());
  EXPECT_EQ(back.particles.position, now.particles.position);
  EXPECT_EQ(back.particles.velocity, now.particles.velocity);
  EXPECT_EQ(back.particles.inv_mass, now.particles.inv_mass);
  EXPECT_EQ(back.particles.body, now.particles.body);
  EXPECT_EQ(back.bonds.size(), now.bonds.size());
  EXPECT_EQ(back.bonds.normal_force, now.bonds.normal_force);
  EXPECT_EQ(back.bonds.bending_moment, now.bonds.bending_moment);
  EXPECT_TRUE(back.bonds.formed);
  EXPECT_EQ(back.pairs.touching_count(), now.pairs.touching_count());
  EXPECT_EQ(back.wall_contacts.touching_count(), now.wall_contacts.touching_count());
  EXPECT_EQ(back.time_s, now.time_s);
  // a later run starts from the file and goes on as the saved run does: the same trajectory up to the rounding
  // of a different summation order (the reloaded run sorts its particles afresh at its first step)
  Simulation later(m, io::read_state_file(file));
  const auto steps = static_cast<std::int64_t>(0.02 / m.time_step_s);
  later.advance(steps);
  sim.advance(steps);
  std::vector<Vec3> original(sim.state().particles.size());
  for (size_t i = 0; i < original.size(); ++i)
    original[static_cast<size_t>(sim.state().particles.id[i])] = sim.state().particles.position[i];
  double apart = 0, moved = 0;
  const Particles& p = later.state().particles;
  for (size_t i = 0; i < p.size(); ++i) {
    const auto id = static_cast<size_t>(p.id[i]);
    apart = std::max(apart, (p.position[i] - original[id]).norm());
    moved = std::max(moved, (p.position[i] - back.particles.position[static_cast<size_t>(
                                                  std::find(back.particles.id.begin(), back.particles.id.end(), p.id[i]) -
                                                  back.particles.id.begin())]).norm());
  }
  std::printf("reloaded bed after %lld steps: %.2e m from the run that went on (it moved up to %.2e m)\n",
              static_cast<long long>(steps), apart, moved);
  EXPECT_LT(apart, 1e-9);
  EXPECT_EQ(later.state().bonds.size(), sim.state().bonds.size());
  std::filesystem::remove(file);
}

TEST(SoilBed, BondedAndRigidBedIsIndependentOfThreadCount) {
  // above kParallelMinItems particles and bonds, so the bond, JKR and clump loops really run on several threads
  ClodTemplateCache cache;
  auto run = [&cache](int threads) {
    omp_set_num_threads(threads);
    SoilBedRequest q;
    q.bin_m = Vec3(0.24, 0.16, 0.06);
    q.classes = {{"fines", 0.3, 0.0}, {"clods", 0.7, 0.05}};
    q.templates_per_class = 1;
    q.loose_solid_fraction = 0.3;
    const SoilBedPlan plan = plan_soil_bed(q, cache);
    double height = 0;
    State s = place_soil_bed(q, plan, cache, &height);
    // every third clod rigid
    std::map<std::int32_t, std::vector<ParticleIndex>> members;
    for (size_t i = 0; i < s.particles.size(); ++i)
      if (s.particles.body[i] >= 0 && s.particles.body[i] % 3 == 0) members[s.particles.body[i]].push_back(static_cast<ParticleIndex>(i));
    for (const auto& [body, m] : members) s.clumps.make(s.particles, m);
    // each clod (and fine) thrown at its own random velocity, so that they collide at once
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    std::map<std::int32_t, Vec3> throw_of;
    for (size_t i = 0; i < s.particles.size(); ++i) {
      const std::int32_t key = s.particles.body[i] >= 0 ? s.particles.body[i] : -1 - static_cast<std::int32_t>(i);
      if (!throw_of.count(key)) throw_of[key] = Vec3(u(rng), u(rng), u(rng));
      if (s.particles.clump[i] < 0) s.particles.velocity[i] = throw_of[key];
    }
    for (size_t c = 0; c < s.clumps.size(); ++c) s.clumps.velocity[c] = throw_of[s.clumps.body[c]];
    const Model m = soil_bed_model(fixtures::paper_soil_model(), q, s, height, 1);
    Simulation sim(m, std::move(s));
    sim.advance(150);  // thrown clods and fines hit each other and the bin
    EXPECT_GE(sim.state().bonds.size(), 2048u);
    EXPECT_GT(sim.state().wall_contacts.touching_count(), 0u);
    const auto& st = sim.state();
    size_t between_bodies = 0;  // JKR contacts
    for (size_t i = 0; i + 1 < st.pairs.row_start.size(); ++i)
      for (std::int32_t k = st.pairs.row_start[i]; k < st.pairs.row_start[i + 1]; ++k) {
        const auto j = static_cast<size_t>(st.pairs.partner[static_cast<size_t>(k)]);
        between_bodies += st.pairs.touching[static_cast<size_t>(k)] &&
                          (st.particles.body[i] < 0 || st.particles.body[i] != st.particles.body[j]);
      }
    EXPECT_GT(between_bodies, 10u);
    EXPECT_GE(sim.state().particles.size(), 2048u);
    std::uint64_t h = 1469598103934665603ull;
    std::vector<size_t> by_id(sim.state().particles.size());
    for (size_t i = 0; i < by_id.size(); ++i) by_id[static_cast<size_t>(sim.state().particles.id[i])] = i;
    for (size_t i : by_id)
      for (const Vec3* v : {&sim.state().particles.position[i], &sim.state().particles.velocity[i]})
        for (int a = 0; a < 3; ++a) {
          std::uint64_t bits;
          std::memcpy(&bits, v->data() + a, sizeof bits);
          h = (h ^ bits) * 1099511628211ull;
        }
    return h;
  };
  const auto one = run(1), two = run(2), three = run(3);
  omp_set_num_threads(2);
  EXPECT_EQ(one, two);
  EXPECT_EQ(one, three);
}
