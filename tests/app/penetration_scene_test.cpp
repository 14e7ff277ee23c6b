// The penetration test at reduced scale through the real executable: one bonded 50 mm clod of 10 mm spheres
// settles on a steel plate and the 6 mm needle goes 20 mm into it from its top; the firmness grows with depth
// and with the bonds' stiffness. One clod is a handful of spheres under the needle: where the tip meets the
// top sphere decides a single curve (seen over 6 packings: 31 to 131 kPa over 0-20 mm for one stiffness, and
// the firmness falling with depth in 3 of the 12 curves), so the claims are made on the mean over distinct
// packings, as the lab averages repeated penetrations.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <filesystem>
#include <vector>
#include <nlohmann/json.hpp>

#include "calibration/csv_table.h"
#include "tests/app/rollsim_cli.h"
#include "tests/support/scratch_dir.h"

namespace rollsim::test {
namespace {

std::string one_clod_scene(double bond_stiffness_N_m3, int template_seed) {
  return fmt::format(R"(name: penetration_reduced
time: {{step_s: auto, safety_fraction: 0.1, duration_s: 0.15}}
domain: {{lo: [-0.02, -0.02, -0.02], hi: [0.1, 0.1, 0.3]}}
contact_law: {{normal: hertz, damping: hertz_restitution, tangential: mindlin_no_slip, rolling: cdt, cohesion: jkr,
               bond: parallel_bond, bond_formation_time_s: 0.0, bond_contact_radius_factor: 1.2}}
materials:
  soil:  {{density_kg_m3: 2680, shear_modulus_Pa: 1.2e6, poisson_ratio: 0.38}}
  steel: {{density_kg_m3: 7850, shear_modulus_Pa: 7.0e10, poisson_ratio: 0.3}}
interactions:
  - pair: [soil, soil]
    restitution: 0.45
    friction_static: 0.32
    friction_rolling: 0.10
    surface_energy_J_m2: 5.5
    bond: {{normal_stiffness_N_m3: {0}, shear_stiffness_N_m3: {0}, normal_strength_Pa: 0.55e6, shear_strength_Pa: 0.55e6,
           disc_radius_m: 0.012}}
  - {{pair: [soil, steel], restitution: 0.40, friction_static: 0.51, friction_rolling: 0.15}}
walls:
  - {{name: plate, material: steel, shape: {{type: plane, normal: [0, 0, 1]}}}}
particles:
  - soil_bed:
      size_table: one_clod.csv
      classes: [{{size_class: "50", clod: {{shape: sphere, diameter_m: 0.05}}}}]
      bin_m: [0.08, 0.08, 0.03]
      bed_solid_fraction: 0.1
      templates_per_class: 1
      template_seed: {1}
      material: soil
measure:
  penetrometer: {{at_m: highest, material: steel, speed_m_s: 0.05, depth_m: 0.02}}
  block_diameter_mm: 50
)",
                     bond_stiffness_N_m3, template_seed);
}

struct Curve {
  std::vector<double> depth_m, firmness_kPa;
  double mean_between(double a, double b) const {
    double sum = 0;
    int n = 0;
    for (std::size_t k = 0; k < depth_m.size(); ++k)
      if (depth_m[k] >= a && depth_m[k] < b) sum += firmness_kPa[k], ++n;
    return n ? sum / n : 0.0;
  }
};

Curve run_clod(const ScratchDir& dir, const std::string& name, double stiffness, int template_seed) {
  write_text(dir / (name + ".yaml"), one_clod_scene(stiffness, template_seed));
  const CliResult r = run_rollsim({"run", name + ".yaml", "-o", name}, dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto summary = nlohmann::json::parse(read_text(dir / name / "summary.json"));
  EXPECT_EQ(summary.at("lab").at("block_diameter_mm").get<double>(), 50.0);
  const auto t = calibration::read_csv(dir / name / "lab" / "penetration.csv");
  Curve c;
  for (std::size_t row = 0; row < t.row_count(); ++row)
    if (t.number(row, t.column("depth_m")) >= 0) {
      c.depth_m.push_back(t.number(row, t.column("depth_m")));
      c.firmness_kPa.push_back(t.number(row, t.column("firmness_kPa")));
    }
  std::printf("S_n = S_t = %.2g N/m^3, packing %d: mean firmness 0-10 mm %.1f kPa, 10-20 mm %.1f kPa\n", stiffness,
              template_seed, c.mean_between(0, 0.01), c.mean_between(0.01, 0.02));
  return c;
}

// Mean firmness over [a, b) m of depth, averaged over the clods of one stiffness.
double ensemble_mean(const std::vector<Curve>& clods, double a, double b) {
  double sum = 0;
  for (const Curve& c : clods) sum += c.mean_between(a, b);
  return sum / static_cast<double>(clods.size());
}

TEST(PenetrationScene, FirmnessGrowsWithDepthAndWithBondStiffness) {
  ScratchDir dir;
  write_text(dir / "one_clod.csv", "size_class_mm,volume_fraction_pct\n50,100\n");
  constexpr int kPackings = 4;  // template seeds 1 to 4: four distinct 50 mm clods
  std::vector<Curve> soft, stiff;
  for (int seed = 1; seed <= kPackings; ++seed) {
    soft.push_back(run_clod(dir, fmt::format("soft{}", seed), 1.0e6, seed));
    stiff.push_back(run_clod(dir, fmt::format("stiff{}", seed), 8.0e6, seed));
  }
  EXPECT_GT(ensemble_mean(soft, 0.01, 0.02), ensemble_mean(soft, 0.0, 0.01));
  EXPECT_GT(ensemble_mean(stiff, 0.01, 0.02), ensemble_mean(stiff, 0.0, 0.01));
  EXPECT_GT(ensemble_mean(stiff, 0.0, 0.02), ensemble_mean(soft, 0.0, 0.02));
}

}  // namespace
}  // namespace rollsim::test
