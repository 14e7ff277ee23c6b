// A roller resting on a settled bed: vertical equilibrium, convergence with the coupling interval, and
// the direction of Bekker-type scaling (heavier sinks deeper, wider sinks less).
#include <gtest/gtest.h>

#include <cstdio>

#include "coupled_fixtures.h"

namespace rollsim::coupling {
namespace {

struct Rest {
  double sinkage_m;          // bed surface minus the roller's lowest point, mean over the window
  double mean_vertical_N;    // mean DEM vertical force on the roller over the window
  double weight_N;           // of everything the roller carries
  double max_frequency_ratio, max_added_mass_ratio;
};

// Drops the rig's roller from 1 mm onto the bed and lets it settle for settle_s, averaging over the last
// window_s.
Rest rest_on(const fixtures::Bed& bed, double length_m, double ballast_kg, int k, double settle_s, double window_s) {
  auto rig = fixtures::one_roller_rig(0.5 * bed.length_m, 0.5 * bed.width_m, bed.surface_z_m, 0.065, length_m,
                                      ballast_kg, {}, 0.001);
  CouplingSettings settings;
  settings.substeps = k;
  CoSimulation cosim(bed.model, bed.state, rig.machine, fixtures::world_with_gravity(), rig.coupled, settings);
  double fz = 0.0, bottom = 0.0;
  int samples = 0;
  while (cosim.time_s() < settle_s) {
    cosim.step();
    if (cosim.time_s() > settle_s - window_s) {
      fz += cosim.exchange(0).force_N.z();
      bottom += cosim.machine().shape_pose(cosim.body_of(0)).position.z() - 0.065;
      ++samples;
    }
  }
  const double g = 9.81;
  return {bed.surface_z_m - bottom / samples, fz / samples, fixtures::carried_mass_kg(rig.machine) * g,
          cosim.stability(0).max_frequency_ratio, cosim.stability(0).max_added_mass_ratio};
}

// 1900 spheres (below dem's 2048-item threshold: the loops stay on one thread, which on a loaded
// 2-core machine is the fast way), about 70 mm deep.
const fixtures::Bed& shared_bed() {
  static const fixtures::Bed bed = fixtures::settled_bed(0.20, 0.12, 1900, 0.35);
  return bed;
}

TEST(RollerOnBed, RestingRollerCarriesItsWeight) {
  const fixtures::Bed& bed = shared_bed();
  const Rest r = rest_on(bed, 0.08, 0.0, 10, 0.5, 0.15);
  std::printf("surface %.4f m, sinkage %.4f m, Fz %.3f N, weight %.3f N, ratio %.4f, h w %.3f, added %.3f\n",
              bed.surface_z_m, r.sinkage_m, r.mean_vertical_N, r.weight_N, r.mean_vertical_N / r.weight_N,
              r.max_frequency_ratio, r.max_added_mass_ratio);
  EXPECT_NEAR(r.mean_vertical_N, r.weight_N, 0.01 * r.weight_N);
  EXPECT_GT(r.sinkage_m, 0.0);
}

TEST(RollerOnBed, SinkageConvergesWithTheCouplingInterval) {
  const fixtures::Bed& bed = shared_bed();
  const Rest k1 = rest_on(bed, 0.08, 0.0, 1, 0.4, 0.1);
  const Rest k10 = rest_on(bed, 0.08, 0.0, 10, 0.4, 0.1);
  std::printf("k=1 sinkage %.5f (h w %.3f), k=10 sinkage %.5f (h w %.3f)\n", k1.sinkage_m, k1.max_frequency_ratio,
              k10.sinkage_m, k10.max_frequency_ratio);
  EXPECT_NEAR(k10.sinkage_m, k1.sinkage_m, 0.02 * k1.sinkage_m);
}

TEST(RollerOnBed, HeavierRollersSinkDeeperAndWiderRollersLess) {
  const fixtures::Bed& bed = shared_bed();
  const Rest light = rest_on(bed, 0.06, 0.0, 10, 0.4, 0.1);
  const Rest heavy = rest_on(bed, 0.06, 15.0, 10, 0.4, 0.1);
  const Rest wide = rest_on(bed, 0.10, 15.0 - (0.10 - 0.06) * 7850 * 3.14159265 * 0.065 * 0.065, 10, 0.4, 0.1);
  std::printf("light %.5f m (%.1f N), heavy %.5f m (%.1f N), wide %.5f m (%.1f N)\n", light.sinkage_m, light.weight_N,
              heavy.sinkage_m, heavy.weight_N, wide.sinkage_m, wide.weight_N);
  EXPECT_GT(heavy.sinkage_m, light.sinkage_m);
  EXPECT_NEAR(wide.weight_N, heavy.weight_N, 1e-6 * heavy.weight_N);  // same load on a wider roller
  EXPECT_LT(wide.sinkage_m, heavy.sinkage_m);
}

}  // namespace
}  // namespace rollsim::coupling
