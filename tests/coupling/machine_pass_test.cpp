// A reduced copy of the seedbed-finishing scene: the machine file's device, its rollers scaled down to
// fit a 0.85 x 0.12 m bed, a short pass; every output is there and says something physical.
#include "coupling/machine_pass.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cstdio>
#include <fstream>

#include "coupled_fixtures.h"

namespace rollsim::coupling {
namespace {

// The machine file's device reduced to a 0.12 m wide bed: a half-size cone (its large end at the pressure roller's
// left end), an 80 mm slice of the pressure roller (the cone is 78.75 mm long: its middle 39.4 mm inside the pressure
// roller's left end at y = +0.04), 6 kg of frame and ballast; the hitch pivot at x = 0.92 m.
MachinePassSettings reduced_device(double duration_s, double steady_from_s) {
  MachinePassSettings s;
  const auto file = std::filesystem::path(ROLLSIM_SOURCE_DIR) / "machines/seedbed_finisher.yaml";
  s.machine = read_machine_file(file, {"rollers[0].shape.radius_m=0.1125", "rollers[0].position_m=[-0.35, 0.000625, -0.3375]",
                                       "rollers[0].shape.wall_thickness_m=0.004", "rollers[1].shape.length_m=0.08", "frame.mass_kg=3",
                                       "frame.ballast.mass_kg=3", "hitch.slider_mass_kg=1"});
  s.pivot_m = dem::Vec3(0.92, 0.06, 0.0);
  s.duration_s = duration_s;
  s.steady_from_s = steady_from_s;
  s.coupling.substeps = 10;
  s.world = fixtures::world_with_gravity();
  return s;
}

TEST(MachinePass, ReducedSeedbedFinishingPassWritesEverySeries) {
  omp_set_num_threads(1);  // 7000 spheres: on a loaded 2-core machine one thread is the faster
  const fixtures::Bed bed = fixtures::settled_bed(0.85, 0.12, 7000, 0.3);
  MachinePassSettings s = reduced_device(0.3, 0.2);
  s.profiles = {{"centre", dem::Vec3(0.05, 0.06, 0), dem::Vec3(0.8, 0.06, 0)},
                {"across", dem::Vec3(0.30, 0.01, 0), dem::Vec3(0.30, 0.11, 0)}};
  const MachinePassResult r = run_machine_pass(bed.model, bed.state, s);
  std::printf("%lld coupling steps, %.2f s wall\n", static_cast<long long>(r.coupling_steps), r.wall_s);
  ASSERT_EQ(r.body_names.size(), 2u);
  EXPECT_EQ(r.body_names[1], "pressure_roller");
  for (const auto& b : r.summaries)
    std::printf("%s: sinkage %.4f m (max %.4f), draft %.2f N, vertical %.2f N, torque %.3f N m, power %.2f W, slip %.3f, "
                "h w %.3f, added %.3f\n",
                b.name.c_str(), b.mean_sinkage_m, b.max_sinkage_m, b.mean_draft_N, b.mean_vertical_N,
                b.mean_drive_torque_N_m, b.mean_drive_power_W, b.mean_slip, b.max_frequency_ratio, b.max_added_mass_ratio);
  const auto dir = std::filesystem::path(ROLLSIM_BINARY_DIR) / "tests/coupling/machine_pass_out";
  r.write_csv(dir);
  EXPECT_NEAR(r.simulated_s, 0.3, 1.6e-3);  // whole coupling steps of 10 DEM steps
  const std::size_t rows_expected = static_cast<std::size_t>(std::floor(r.simulated_s / 0.005)) + 1;  // every 5 ms
  ASSERT_EQ(r.series[1].size(), rows_expected);
  const BodySummary& pressure = r.summaries[1];
  const BodySummary& cone = r.summaries[0];
  EXPECT_GT(pressure.mean_sinkage_m, 0.0);
  EXPECT_GT(pressure.mean_vertical_N, 0.0);
  EXPECT_GT(pressure.mean_drive_power_W, 0.0);      // the motor drives it
  EXPECT_GT(pressure.mean_slip, 0.5);                // 290 r/min on 65 mm: 1.97 m/s at the rim against 0.47 m/s
  EXPECT_NEAR(r.series[1].back().spin_rad_s, 290.0 * 2 * 3.14159265358979 / 60.0, 0.01);
  EXPECT_EQ(r.series[0].back().drive_torque_N_m, 0.0);  // the cone rolls free
  EXPECT_GT(cone.mean_draft_N, 0.0);                  // towed: the soil holds it back
  // the two rollers carry the machine between them (the pass is short: within 25 %)
  const BuiltMachine built = build_machine(s.machine, s.pivot_m, bed.model);
  const double weight = 9.81 * fixtures::carried_mass_kg(built.spec);
  EXPECT_NEAR(cone.mean_vertical_N + pressure.mean_vertical_N, weight, 0.25 * weight);
  std::printf("floor under the rollers: cone %.2f N (%.3f of its load), pressure roller %.2f N (%.3f)\n",
              cone.mean_floor_load_N, cone.floor_share, pressure.mean_floor_load_N, pressure.floor_share);
  // and sink into the bed, not through its floor (z = 0)
  EXPECT_LT(std::max(cone.max_sinkage_m, pressure.max_sinkage_m), r.surface_z_m);
  ASSERT_EQ(r.before.size(), 2u);
  EXPECT_TRUE(std::isfinite(r.flatness_before_m[0]));
  EXPECT_TRUE(std::isfinite(r.flatness_after_m[1]));
  std::ifstream series(dir / "body_pressure_roller.csv");
  std::string header;
  std::getline(series, header);
  EXPECT_EQ(header.rfind("time_s,x_m,y_m,z_m,sinkage_m,draft_N", 0), 0u);
  int rows = 0;
  for (std::string line; std::getline(series, line);) ++rows;
  EXPECT_EQ(rows, static_cast<int>(rows_expected));
  EXPECT_TRUE(std::filesystem::exists(dir / "profiles.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "machine_summary.csv"));
}

// A bed of one or two layers of spheres on the floor: a roller's load has no depth to spread through, so the floor
// right under each roller (its plan's box grown by a sphere radius) carries it all, by the bed's force balance:
// floor_share 1 within what the rollers' bouncing leaves (measured 1.008 under the cone, 1.003 under the roller).
TEST(MachinePass, OnABedOneLayerDeepTheFloorUnderEachRollerCarriesItsLoad) {
  omp_set_num_threads(1);
  const fixtures::Bed bed = fixtures::settled_bed(0.85, 0.12, 900, 0.2);
  const MachinePassSettings s = reduced_device(0.25, 0.1);
  const MachinePassResult r = run_machine_pass(bed.model, bed.state, s);
  for (const auto& b : r.summaries) {
    std::printf("%s: vertical %.2f N, floor under it %.2f N: share %.3f\n", b.name.c_str(), b.mean_vertical_N,
                b.mean_floor_load_N, b.floor_share);
    EXPECT_GT(b.mean_vertical_N, 0.0) << b.name;
    EXPECT_NEAR(b.floor_share, 1.0, 0.05) << b.name;
  }
}

// The machine held at a prescribed depth (kinematic, as the paper's EDEM run): lowered over 0.1 s until the pressure
// roller's lowest point is 10 mm below the surface, then held with the frame level, whatever the soil pushes. The
// machine file puts both rollers' lowest points 0.45 m below the pivot, so the cone is held at the same depth; the
// vertical forces are what that depth takes, and the linkage makes up the difference to the machine's weight.
TEST(MachinePass, HeldAtAPrescribedDepthTheRollersStayThereAndReportTheForceItTakes) {
  omp_set_num_threads(1);
  const fixtures::Bed bed = fixtures::settled_bed(0.85, 0.12, 2700, 0.25);
  MachinePassSettings s = reduced_device(0.25, 0.15);
  s.prescribed_depth = MachinePassSettings::PrescribedDepth{"pressure_roller", 0.010, 0.1};
  const MachinePassResult r = run_machine_pass(bed.model, bed.state, s);
  const BuiltMachine built = build_machine(s.machine, s.pivot_m, bed.model);
  EXPECT_NEAR(r.carried_weight_N, 9.81 * fixtures::carried_mass_kg(built.spec), 1e-9 * r.carried_weight_N);
  double vertical = 0.0;
  for (std::size_t c = 0; c < r.summaries.size(); ++c) {
    const BodySummary& b = r.summaries[c];
    std::printf("%s: sinkage %.5f m (max %.5f), vertical %.2f N\n", b.name.c_str(), b.mean_sinkage_m, b.max_sinkage_m,
                b.mean_vertical_N);
    // at the depth once lowered: the true surface's lowest point 10 mm down, the series' sinkage that of the inscribed
    // mesh, which reads up to its chord tolerance (0.5 mm) less as the roller turns
    for (const BodySample& row : r.series[c])
      if (row.time_s >= 0.1 + 1e-9) {
        EXPECT_LE(row.sinkage_m, 0.010 + 1e-9) << b.name << " at " << row.time_s << " s";
        EXPECT_GE(row.sinkage_m, 0.010 - 0.5e-3 - 1e-9) << b.name << " at " << row.time_s << " s";
      }
    EXPECT_GT(b.mean_vertical_N, 0.0) << b.name;
    vertical += b.mean_vertical_N;
  }
  std::printf("weight %.2f N, the rollers' vertical force %.2f N: the linkage holds %.2f N\n", r.carried_weight_N,
              vertical, vertical - r.carried_weight_N);
  EXPECT_LT(r.hold_target_travel_m, -0.010);  // lowered from above the surface to below it
}

// Lowered onto the soil, then let float: placed 20 mm clear of the bed, the hitch is lowered at 0.1 m/s with the frame
// level until the rollers together have carried the machine's weight for 5 ms, then let go. It is held on the lowering's
// path until then, let go within the pass, and then floats: it sinks on from where it was let go without a plunge,
// and the rollers carry its weight between them.
TEST(MachinePass, LoweredOntoTheSoilItIsLetGoOnceTheSoilCarriesItAndThenFloats) {
  omp_set_num_threads(1);
  const fixtures::Bed bed = fixtures::settled_bed(0.85, 0.12, 2700, 0.25);
  MachinePassSettings s = reduced_device(0.6, 0.45);
  s.clearance_m = 0.02;
  s.lower_onto_soil = MachinePassSettings::LowerOntoSoil{0.1, 0.005};
  const MachinePassResult r = run_machine_pass(bed.model, bed.state, s);
  ASSERT_GE(r.released_at_s, 0.0);
  // 20 mm of clearance at 0.1 m/s: 0.2 s before the rollers reach the surface
  EXPECT_GT(r.released_at_s, 0.02 / 0.1);
  EXPECT_LT(r.released_at_s, 0.45);
  // held until then: the hitch's travel is the lowering's, 0.1 m/s, to rounding
  EXPECT_NEAR(r.travel_at_release_m, -0.1 * r.released_at_s, 1e-9);
  const std::size_t pressure = 1;
  double sink_at_release = 0.0, deepest_after = -INFINITY;
  for (const BodySample& row : r.series[pressure]) {
    if (row.time_s <= r.released_at_s + 1e-9) sink_at_release = row.sinkage_m;
    else deepest_after = std::max(deepest_after, row.sinkage_m);
  }
  const double vertical = r.summaries[0].mean_vertical_N + r.summaries[1].mean_vertical_N;
  std::printf("let go at %.3f s after %.1f mm of lowering, sinkage %.2f mm then, %.2f mm at the deepest after; the "
              "rollers carry %.1f N of its %.1f N from 0.45 s\n", r.released_at_s, -1e3 * r.travel_at_release_m,
              1e3 * sink_at_release, 1e3 * deepest_after, vertical, r.carried_weight_N);
  EXPECT_LT(deepest_after - sink_at_release, 0.004);
  EXPECT_NEAR(vertical, r.carried_weight_N, 0.25 * r.carried_weight_N);
}

}  // namespace
}  // namespace rollsim::coupling
