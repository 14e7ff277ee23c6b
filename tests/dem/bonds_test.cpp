// Parallel bonds (dem/contact/bonds.h) against their closed forms: the axial and shear stiffness of one bond are S_n A and
// S_t A, it breaks in tension at sigma_c and in shear at tau_c; a bonded chain bends as an Euler-Bernoulli beam
// of E = S_n L0, I = pi R_B^4 / 4; a bonded cube's unconfined compressive strength grows with sigma_c.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "dem/contact/bonds.h"
#include "dem/io/bond_series.h"
#include "dem/io/hdf5_run_reader.h"
#include "dem/io/xdmf_writer.h"
#include "test_models.h"

using namespace rollsim::dem;
using std::numbers::pi;

namespace {

constexpr double kRadius = 0.005;  // m

size_t index_of(const Particles& p, ParticleId id) {
  for (size_t i = 0; i < p.size(); ++i)
    if (p.id[i] == id) return i;
  ADD_FAILURE() << "no particle " << id;
  return 0;
}

Model bonded_model(const BondProperties& bond, double restitution, double friction, double dt) {
  PairProperties props{restitution, friction, 0.0, 0.0, bond};
  ContactLaw law = fixtures::law(DampingPart::HertzRestitution, TangentialPart::MindlinNoSlip, RollingPart::None);
  law.bond = BondPart::ParallelBond;
  Model m = fixtures::two_material_model(props, law);
  m.time_step_s = dt;
  return m;
}

struct Sample {
  double displacement;  // m, of sphere 1 from its start
  Vec3 force;           // N, on sphere 1
  std::int64_t broken;
};

// Two touching spheres of one clod, bonded at t = 0; sphere 0 fixed, sphere 1 moved at the prescribed velocity.
std::vector<Sample> pull(const BondProperties& bond, const Vec3& velocity, std::int64_t steps, double dt) {
  Model m = bonded_model(bond, 0.5, 0.5, dt);
  State s;
  s.particles.add(0, Vec3::Zero(), kRadius, 2680.0, 0, /*body=*/0);
  s.particles.add(1, Vec3(2 * kRadius, 0, 0), kRadius, 2680.0, 0, /*body=*/0);
  for (size_t k = 0; k < 2; ++k) {
    s.particles.inv_mass[k] = 0.0;
    s.particles.inv_inertia[k] = 0.0;
  }
  s.particles.velocity[1] = velocity;
  Simulation sim(std::move(m), std::move(s));
  std::vector<Sample> out;
  const Vec3 start(2 * kRadius, 0, 0);
  for (std::int64_t k = 0; k < steps; ++k) {
    sim.step();
    const Particles& p = sim.state().particles;
    const size_t i1 = index_of(p, 1);
    out.push_back({(p.position[i1] - start).norm(), p.force[i1], sim.state().bonds.broken_total});
  }
  EXPECT_TRUE(sim.state().bonds.formed);
  return out;
}

}  // namespace

TEST(Bonds, AxialStiffnessIsSnA) {
  const double Sn = 2.1e8, R_B = 0.004, A = pi * R_B * R_B;
  const auto path = pull(fixtures::bond(Sn, 3.0e8, 1e9, 1e9, R_B), Vec3(1e-3, 0, 0), 500, 1e-5);
  const Sample& last = path.back();
  const double k = -last.force.x() / last.displacement;
  std::printf("bond axial stiffness %.6e N/m, S_n A = %.6e N/m (error %.2e %%)\n", k, Sn * A, 100 * (k / (Sn * A) - 1));
  EXPECT_NEAR(k / (Sn * A), 1.0, 0.01);
  EXPECT_LT(std::abs(last.force.y()) + std::abs(last.force.z()), 1e-9 * std::abs(last.force.x()));
}

TEST(Bonds, ShearStiffnessIsStA) {
  const double St = 3.0e8, R_B = 0.004, A = pi * R_B * R_B;
  // 5 um of shear on a 10 mm bond: the axis turns by 5e-4 rad, a second-order effect
  const auto path = pull(fixtures::bond(2.1e8, St, 1e9, 1e9, R_B), Vec3(0, 1e-3, 0), 500, 1e-5);
  const Sample& last = path.back();
  const double k = -last.force.y() / last.displacement;
  std::printf("bond shear stiffness %.6e N/m, S_t A = %.6e N/m (error %.2e %%)\n", k, St * A, 100 * (k / (St * A) - 1));
  EXPECT_NEAR(k / (St * A), 1.0, 0.01);
}

TEST(Bonds, TensionBreakAtSigmaC) {
  const double Sn = 1e9, R_B = 0.004, A = pi * R_B * R_B, sigma_c = 2e5;
  // break at a stretch of sigma_c / S_n = 0.2 mm, reached in 2000 steps
  const auto path = pull(fixtures::bond(Sn, Sn, sigma_c, 10 * sigma_c, R_B), Vec3(1e-2, 0, 0), 3000, 1e-5);
  size_t last_held = 0;
  while (last_held + 1 < path.size() && path[last_held + 1].broken == 0) ++last_held;
  ASSERT_LT(last_held + 1, path.size()) << "the bond never broke";
  const double f_break = -path[last_held].force.x();
  std::printf("bond tension break: held %.5f N, sigma_c A = %.5f N (error %.3f %%)\n", f_break, sigma_c * A,
              100 * (f_break / (sigma_c * A) - 1));
  EXPECT_NEAR(f_break / (sigma_c * A), 1.0, 0.01);
  EXPECT_EQ(path[last_held + 1].force.norm(), 0.0);  // no force once broken (the spheres are apart)
  EXPECT_EQ(path.back().broken, 1);
}

TEST(Bonds, ShearBreakAtTauC) {
  const double St = 1e9, R_B = 0.004, A = pi * R_B * R_B, tau_c = 1e5;
  // break at a shear displacement of tau_c / S_t = 0.1 mm (axis turned by 0.01 rad)
  const auto path = pull(fixtures::bond(St, St, 10 * tau_c, tau_c, R_B), Vec3(0, 1e-2, 0), 2000, 1e-5);
  size_t last_held = 0;
  while (last_held + 1 < path.size() && path[last_held + 1].broken == 0) ++last_held;
  ASSERT_LT(last_held + 1, path.size()) << "the bond never broke";
  const Vec3 f = path[last_held].force;
  // the shear force is the part across the (slightly turned) axis; report it against tau_c A
  const double f_shear = std::abs(f.y());
  std::printf("bond shear break: held %.5f N, tau_c A = %.5f N (error %.3f %%)\n", f_shear, tau_c * A,
              100 * (f_shear / (tau_c * A) - 1));
  EXPECT_NEAR(f_shear / (tau_c * A), 1.0, 0.01);
  EXPECT_EQ(path.back().broken, 1);
}

TEST(Bonds, ChainBendsLikeAnEulerBernoulliCantilever) {
  // N + 1 spheres on the x axis, 1 % apart (no contact), bonded to their neighbours; sphere 0 clamped (fixed,
  // with its bond's moment). Gravity along -y loads every free sphere with m g. As a beam: E = S_n L0 (the bond's
  // stiffness per area over one spacing), I = pi R_B^4 / 4 = J/2, so EI = S_n (J/2) L0 and the tip deflection is
  // sum_k m g x_k^2 (3 L - x_k) / (6 EI). Bonds have no damping: the tip oscillates about the static deflection,
  // which is its time average over many periods.
  const int N = 10;
  const double L0 = 2.02 * kRadius, L = N * L0, R_B = kRadius, Sn = 1e8;
  const double J = 0.5 * pi * std::pow(R_B, 4), EI = Sn * 0.5 * J * L0;
  Model m = bonded_model(fixtures::bond(Sn, Sn, 1e12, 1e12, R_B), 0.5, 0.5, 1e-4);
  m.law.bond_contact_radius_factor = 1.2;  // neighbours at 2.02 r bond, next neighbours at 4.04 r do not
  State s;
  for (int k = 0; k <= N; ++k) s.particles.add(k, Vec3(k * L0, 0, 0), kRadius, 2680.0, 0, /*body=*/0);
  s.particles.inv_mass[0] = 0.0;
  s.particles.inv_inertia[0] = 0.0;
  const double mass = s.particles.mass[1];
  double theory = 0.0;
  const double g = 0.05;  // m/s^2: small, so the deflection stays small (linear beam theory)
  for (int k = 1; k <= N; ++k) {
    const double x = k * L0;
    theory += mass * g * x * x * (3 * L - x) / (6 * EI);
  }
  m.gravity = Vec3(0, -g, 0);
  Simulation sim(std::move(m), std::move(s));
  // fundamental period of a uniform cantilever, 2 pi / (1.875^2 sqrt(EI / (mu L^4))), mu = m / L0 (rough: the
  // spheres' rotary inertia lengthens it a little); average over about 40 of them
  const double period = 2 * pi / (1.875 * 1.875 * std::sqrt(EI / (mass / L0 * std::pow(L, 4))));
  const auto steps = static_cast<std::int64_t>(40 * period / sim.model().time_step_s);
  double sum = 0.0;
  for (std::int64_t k = 0; k < steps; ++k) {
    sim.step();
    const Particles& p = sim.state().particles;
    sum += -p.position[index_of(p, N)].y();
  }
  const double mean = sum / static_cast<double>(steps);
  std::printf("bonded chain: tip deflection %.6e m, Euler-Bernoulli %.6e m (error %.3f %%), %lld steps, %zu bonds\n",
              mean, theory, 100 * (mean / theory - 1), static_cast<long long>(steps), sim.state().bonds.size());
  EXPECT_EQ(sim.state().bonds.size(), static_cast<size_t>(N));
  EXPECT_LT(theory / L, 0.01);
  EXPECT_NEAR(mean / theory, 1.0, 0.02);
}

namespace {

// Unconfined compression of an FCC cube of bonded spheres between a fixed floor and a plate moving down at
// 0.05 m/s; returns the peak plate stress (Pa) and the bonds broken by then.
std::pair<double, std::int64_t> unconfined_compressive_strength(double sigma_c) {
  const int cells = 3;
  const double a = 2 * std::sqrt(2.0) * kRadius;  // FCC lattice constant: nearest neighbours touch
  Model m = bonded_model(fixtures::bond(1e9, 1e9, sigma_c, sigma_c, kRadius), 0.5, 0.3, 1e-5);
  State s;
  const Vec3 basis[4] = {Vec3(0, 0, 0), Vec3(0.5, 0.5, 0), Vec3(0.5, 0, 0.5), Vec3(0, 0.5, 0.5)};
  std::int64_t id = 0;
  double top = 0.0;
  for (int x = 0; x <= cells; ++x)
    for (int y = 0; y <= cells; ++y)
      for (int z = 0; z <= cells; ++z)
        for (const Vec3& b : basis) {
          const Vec3 q = (Vec3(x, y, z) + b) * a;
          if ((q.array() > cells * a + 1e-12).any()) continue;
          const Vec3 x_m = q + Vec3::Constant(kRadius);
          s.particles.add(id++, x_m, kRadius, 2680.0, 0, /*body=*/0);
          top = std::max(top, x_m.z() + kRadius);
        }
  const double side = cells * a + 2 * kRadius;
  Wall floor;
  floor.name = "floor";
  floor.shape = geometry::InfinitePlane{Vec3::Zero(), Vec3::UnitZ()};
  floor.material = 1;
  Wall plate;
  plate.name = "plate";
  plate.shape = geometry::InfinitePlane{Vec3::Zero(), -Vec3::UnitZ()};
  plate.position = Vec3(0, 0, top);
  plate.material = 1;
  plate.motion.kind = WallMotion::Kind::Kinematic;
  plate.motion.velocity = Vec3(0, 0, -0.05);
  m.walls = {floor, plate};
  m.domain_lo = Vec3(-0.05, -0.05, -0.05);
  m.domain_hi = Vec3(0.1, 0.1, 0.1);
  Simulation sim(std::move(m), std::move(s));
  double peak = 0.0;
  // 6 % strain
  const auto steps = static_cast<std::int64_t>(0.06 * side / 0.05 / 1e-5);
  for (std::int64_t k = 0; k < steps; ++k) {
    sim.step();
    peak = std::max(peak, sim.state().walls[1].force.z() / (side * side));
  }
  return {peak, sim.state().bonds.broken_total};
}

}  // namespace

TEST(Bonds, UnconfinedCompressiveStrengthGrowsWithSigmaC) {
  double previous = 0.0;
  std::vector<double> ucs;
  for (double sigma_c : {2e4, 4e4, 8e4}) {
    const auto [strength, broken] = unconfined_compressive_strength(sigma_c);
    std::printf("bonded FCC cube: sigma_c = tau_c = %.0f Pa -> UCS %.1f Pa (%lld bonds broken)\n", sigma_c, strength,
                static_cast<long long>(broken));
    EXPECT_GT(broken, 0) << "the cube did not fail through its bonds";
    EXPECT_GT(strength, 1.2 * previous);
    previous = strength;
    ucs.push_back(strength);
  }
  EXPECT_GT(ucs.back() / ucs.front(), 2.0);
}

TEST(Bonds, BrokenBondCountsGoToTheRunFile) {
  const auto file = std::filesystem::temp_directory_path() / "rollsim_bond_series_test.h5";
  const double Sn = 1e9, R_B = 0.004, sigma_c = 2e5;
  Model m = bonded_model(fixtures::bond(Sn, Sn, sigma_c, 10 * sigma_c, R_B), 0.5, 0.5, 1e-5);
  // a row of 5 spheres (1 um apart) moved apart at prescribed speeds: the four bonds stretch at 0.01, 0.02, 0.03 and
  // 0.04 m/s and break one after the other (at a stretch of sigma_c / S_n = 0.2 mm)
  State s;
  const double speed[5] = {0.0, 0.01, 0.03, 0.06, 0.10};
  for (int k = 0; k < 5; ++k) {
    s.particles.add(k, Vec3(2.001 * kRadius * k, 0, 0), kRadius, 2680.0, 0, 0);  // apart: no contact
    s.particles.inv_mass.back() = 0.0;
    s.particles.inv_inertia.back() = 0.0;
    s.particles.velocity.back() = Vec3(speed[k], 0, 0);
  }
  Simulation sim(std::move(m), std::move(s));
  {
    rollsim::dem::io::Hdf5RunWriter writer(file, {"bond test", "test", 1, {}});
    for (int k = 0; k < 3000; ++k) {
      sim.step();
      rollsim::dem::io::append_bond_series_row(writer, sim.state());
    }
    writer.close();
  }
  const auto table = rollsim::dem::io::read_series(file, "bonds");
  ASSERT_EQ(table.row_count(), 3000u);
  ASSERT_EQ(table.columns.size(), 5u);
  EXPECT_EQ(table.columns[2], "broken_in_step");
  double sum = 0.0;
  int rows_with_breaks = 0;
  for (size_t r = 0; r < table.row_count(); ++r) {
    sum += table.at(r, 2);
    rows_with_breaks += table.at(r, 2) > 0;
    EXPECT_EQ(table.at(r, 1), static_cast<double>(r + 1));  // the step
  }
  EXPECT_EQ(rows_with_breaks, 4);
  std::printf("bond series: %zu rows, %.0f bonds broken in all, %lld intact at the end\n", table.row_count(), sum,
              static_cast<long long>(table.at(table.row_count() - 1, 4)));
  EXPECT_EQ(sum, 4.0);
  EXPECT_EQ(table.at(table.row_count() - 1, 3), 4.0);
  EXPECT_EQ(table.at(table.row_count() - 1, 4), 0.0);
  EXPECT_EQ(sim.state().bonds.broken_total, 4);
  std::filesystem::remove(file);
  std::filesystem::remove(rollsim::dem::io::xdmf_path_for(file));
}
