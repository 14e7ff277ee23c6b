// The virtual unconfined compression test against theory: one sphere squeezed between the floor and the
// platen has a Hertz contact at each, overlap d/2 for a platen travel d, so its stress over pi R^2 is
//   sigma(eps) = (4/3) E* sqrt(R) (eps R)^1.5 / (pi R^2) = 4 E* eps^1.5 / (3 pi),   eps = d / 2R,
// whatever its radius. Unloaded, an elastic sphere lets the platen go when the force has fallen to 1 % of
// its peak, at eps_max 0.01^(2/3); an EEPA sphere of plasticity ratio lambda_p (unloading on
// k2 (delta^1.5 - delta_p^1.5), k2 = k1 / (1 - lambda_p), delta_p = delta_max lambda_p^(2/3)) at
//   eps_release = eps_max (lambda_p + 0.01 (1 - lambda_p))^(2/3).
#include "lab/compression_test.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/dem/test_models.h"

namespace rollsim::lab {
namespace {

using namespace rollsim::dem;

constexpr double kRadius_m = 0.005;

struct OneSphere {
  Model model;
  State state;
};

// A soil sphere resting exactly on a steel floor (no gravity, so no preload), low damping.
OneSphere one_sphere(double plasticity_ratio) {
  ContactLaw l = fixtures::law(DampingPart::HertzRestitution, TangentialPart::MindlinNoSlip, RollingPart::None);
  if (plasticity_ratio > 0) l.normal = NormalPart::Eepa;
  PairProperties p{0.95, 0.3, 0.0, 0.0};
  p.eepa.plasticity_ratio = plasticity_ratio;
  Model m = fixtures::two_material_model(p, l);
  Wall floor;
  floor.name = "floor";
  floor.material = 1;
  floor.shape = geometry::InfinitePlane(Vec3::Zero(), Vec3::UnitZ());
  m.walls.push_back(floor);
  m.domain_lo = Vec3(-0.05, -0.05, -0.01);
  m.domain_hi = Vec3(0.05, 0.05, 0.05);
  m.time_step_s = 2e-5;
  m.finalize();
  State s;
  s.particles.add(1, Vec3(0, 0, kRadius_m), kRadius_m, 2680.0, 0, -1);
  return {m, s};
}

CompressionSettings slow_platen() {
  CompressionSettings c;
  c.platen_material = "steel";
  c.speed_m_s = 0.005;  // 0.1 um per step: quasi-static
  c.max_strain = 0.2;
  c.start_above_m = 1e-4;
  c.rest_s = 0.0;
  c.sample_interval_s = 2e-4;
  c.report_strains = {0.05, 0.1, 0.15};
  c.average_strain_window = 0.004;
  return c;
}

// E* of soil (G 1.2 MPa, nu 0.38) on steel (G 70 GPa, nu 0.3)
double e_star_soil_steel() {
  const Material a = fixtures::soil(), b = fixtures::steel();
  auto young = [](const Material& m) { return 2 * m.shear_modulus_Pa * (1 + m.poisson_ratio); };
  return 1.0 / ((1 - a.poisson_ratio * a.poisson_ratio) / young(a) + (1 - b.poisson_ratio * b.poisson_ratio) / young(b));
}

TEST(CompressionTest, OneSphereFollowsHertzAtBothContacts) {
  const OneSphere s = one_sphere(0.0);
  const CompressionResult r = run_compression_test(s.model, s.state, slow_platen());
  EXPECT_NEAR(r.height_m, 2 * kRadius_m, 2e-6);
  EXPECT_NEAR(r.diameter_m, 2 * kRadius_m, 1e-12);
  ASSERT_EQ(r.stress_at_strain_Pa.size(), 3u);
  for (const auto& [strain, stress] : r.stress_at_strain_Pa) {
    const double theory = 4 * e_star_soil_steel() * std::pow(strain, 1.5) / (3 * std::numbers::pi);
    std::printf("strain %.2f: stress %.3f kPa, Hertz %.3f kPa\n", strain, stress / 1e3, theory / 1e3);
    EXPECT_NEAR(stress / theory, 1.0, 0.005) << "strain " << strain;
  }
  // loading goes on to the asked strain, the peak at its end (Hertz only hardens)
  EXPECT_NEAR(r.max_strain_reached, 0.2, 0.002);
  EXPECT_NEAR(r.strain_at_peak, r.max_strain_reached, 1e-9);
  ASSERT_TRUE(r.permanent_strain.has_value());
  EXPECT_NEAR(*r.permanent_strain, r.max_strain_reached * std::pow(0.01, 2.0 / 3.0), 0.001);
  EXPECT_EQ(r.bonds_formed, 0);
  EXPECT_EQ(r.broken_bond_fraction(), 0.0);
}

TEST(CompressionTest, APlasticSphereKeepsItsPermanentStrain) {
  for (const double lambda : {0.3, 0.6}) {
    const OneSphere s = one_sphere(lambda);
    const CompressionResult r = run_compression_test(s.model, s.state, slow_platen());
    ASSERT_TRUE(r.permanent_strain.has_value());
    const double theory = r.max_strain_reached * std::pow(lambda + 0.01 * (1 - lambda), 2.0 / 3.0);
    std::printf("lambda_p %.1f: permanent strain %.4f, EEPA %.4f\n", lambda, *r.permanent_strain, theory);
    EXPECT_NEAR(*r.permanent_strain / theory, 1.0, 0.01);
    // the loading branch is Hertz's
    const auto& [strain, stress] = r.stress_at_strain_Pa.back();
    EXPECT_NEAR(stress / (4 * e_star_soil_steel() * std::pow(strain, 1.5) / (3 * std::numbers::pi)), 1.0, 0.005);
  }
}

TEST(CompressionTest, BadSettingsAreRefused) {
  const OneSphere s = one_sphere(0.0);
  CompressionSettings c = slow_platen();
  c.platen_material = "glass";
  EXPECT_THROW(run_compression_test(s.model, s.state, c), std::invalid_argument);
  c = slow_platen();
  c.max_strain = 1.0;
  EXPECT_THROW(run_compression_test(s.model, s.state, c), std::invalid_argument);
  EXPECT_THROW(run_compression_test(s.model, State{}, slow_platen()), std::invalid_argument);
}

}  // namespace
}  // namespace rollsim::lab
