// The explicit coupling's stability check: it refuses a coupling interval too long for the contact
// stiffness, and a body lighter than the soil it touches; below the bound the same roller rests quietly,
// above it (check off) it does not.
#include <gtest/gtest.h>

#include <cstdio>

#include "coupled_fixtures.h"

namespace rollsim::coupling {
namespace {

const fixtures::Bed& small_bed() {
  static const fixtures::Bed bed = fixtures::settled_bed(0.20, 0.10, 1000, 0.25);
  return bed;
}

CoSimulation roller_on_small_bed(int k, bool enforce, double density = 7850.0) {
  const fixtures::Bed& bed = small_bed();
  auto rig = fixtures::one_roller_rig(0.10, 0.05, bed.surface_z_m, 0.065, 0.06, 0.0, {}, 0.001);
  if (density != 7850.0) {  // a hollow plastic-like roller on a weightless frame
    const double scale = density / 7850.0;
    rig.machine.rollers[0].body.mass_kg *= scale;
    rig.machine.rollers[0].body.inertia_kg_m2 *= scale;
    rig.machine.frame.body.mass_kg = 1e-3;
    rig.machine.frame.body.inertia_kg_m2 *= 1e-3 / 2.0;
    rig.machine.hitch.slider_mass_kg = 1e-3;
  }
  CouplingSettings s;
  s.substeps = k;
  s.enforce_stability = enforce;
  return CoSimulation(bed.model, bed.state, rig.machine, fixtures::world_with_gravity(), rig.coupled, s);
}

TEST(CouplingStability, BoundGrowsFromOneStepToTheMidpointLimit) {
  EXPECT_NEAR(CoSimulation::frequency_bound(1), 2.0 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(CoSimulation::frequency_bound(10), 2.0 * std::sqrt(10.0 / 21.0), 1e-15);
  EXPECT_LT(CoSimulation::frequency_bound(1000), std::sqrt(2.0));
  EXPECT_GT(CoSimulation::frequency_bound(1000), 1.413);
}

TEST(CouplingStability, RefusesACouplingIntervalTooLongForTheContactStiffness) {
  CoSimulation cosim = roller_on_small_bed(60, true);
  try {
    while (cosim.time_s() < 0.3) cosim.step();
    FAIL() << "no StabilityError; h sqrt(K/M) reached " << cosim.stability(0).max_frequency_ratio;
  } catch (const StabilityError& e) {
    EXPECT_NE(std::string(e.what()).find("Lower the substeps k"), std::string::npos) << e.what();
  }
}

TEST(CouplingStability, BelowTheBoundTheRollerRestsAboveItItDoesNot) {
  // the check off: what the bound protects against
  auto vertical_speed_spread = [](CoSimulation cosim) {
    double lo = 1e9, hi = -1e9;
    try {
      while (cosim.time_s() < 0.3) {
        cosim.step();
        if (cosim.time_s() < 0.2) continue;
        lo = std::min(lo, cosim.machine().hitch_velocity_m_s());
        hi = std::max(hi, cosim.machine().hitch_velocity_m_s());
      }
    } catch (const dem::SimulationError&) {
      return 1e9;  // particles thrown out of the domain
    }
    std::printf("max h w %.3f, vertical speed in [%.4f, %.4f] m/s\n", cosim.stability(0).max_frequency_ratio, lo, hi);
    return hi - lo;
  };
  // The check's K treats every contact as a spring to ground, an upper bound: the contacted spheres rest on
  // further contacts in series. On this bed the run is still quiet at k = 60 (estimated ratio about 2.6,
  // refused by the check), rings at k = 120 (about 5.9) and throws spheres out at k = 240.
  const double quiet = vertical_speed_spread(roller_on_small_bed(5, false));
  const double wild = vertical_speed_spread(roller_on_small_bed(120, false));
  EXPECT_LT(quiet, 0.02);
  EXPECT_GT(wild, 5 * quiet);
}

TEST(CouplingStability, RefusesABodyLighterThanTheSoilItTouches) {
  CoSimulation cosim = roller_on_small_bed(1, true, 5.0);  // 7 g roller against 1.4 g spheres
  EXPECT_THROW(
      {
        while (cosim.time_s() < 0.2) cosim.step();
      },
      StabilityError);
  EXPECT_GT(cosim.stability(0).max_added_mass_ratio, 0.8);
}

}  // namespace
}  // namespace rollsim::coupling
