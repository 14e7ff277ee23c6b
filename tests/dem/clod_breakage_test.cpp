// Clod breakage: a single 90 mm bonded clod (a template of 10 mm spheres) dropped on a steel plate from increasing
// heights stays whole below a threshold height and breaks above it; the fragment sizes are reported.
//
// Bond values of this test: S_n = S_t = 1e8 N/m^3, sigma_c = tau_c = 50 kPa, R_B = 4 mm (a bond breaks in tension
// at a stretch of 0.5 mm). With the paper's values (2.1e6 N/m^3, 0.55 MPa, 12 mm) a bond breaks in tension only at a
// stretch of 0.26 m, and the clod stays whole from any height (checked below); docs/contact-models.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "dem/beds/clod_templates.h"
#include "dem/time_step.h"
#include "paper_soil.h"

using namespace rollsim::dem;

namespace {

struct DropResult {
  std::int64_t bonds_formed = 0, bonds_left = 0;
  std::vector<std::int64_t> fragments;  // sphere counts, largest first
  double largest_share = 0;             // of the clod's spheres
};

const ClodTemplate& clod_90mm() {
  static ClodTemplateCache cache;
  return cache.get(ClodShape::sphere(0.09), ClodPackingOptions{});
}

DropResult drop(const BondProperties& bond, double height_m) {
  Model m = fixtures::paper_soil_model();
  PairProperties soil = m.interactions.get(0, 0);
  soil.bond = bond;
  m.interactions.set(0, 0, soil);
  Wall plate;
  plate.name = "steel plate";
  plate.shape = geometry::InfinitePlane{Vec3::Zero(), Vec3::UnitZ()};
  plate.material = 1;
  m.walls.push_back(plate);
  m.gravity = Vec3(0, 0, -9.81);
  m.domain_lo = Vec3(-1, -1, -0.05);
  m.domain_hi = Vec3(1, 1, 1.5);
  const ClodTemplate& t = clod_90mm();
  State s;
  add_clod(s, t, Vec3(0, 0, t.bounding_radius_m + 1e-3), Quat::Identity(), 0, 2680.0, 0, 0, ClodKind::Bonded);
  // released at the plate with the speed of a fall from height_m
  for (auto& v : s.particles.velocity) v = Vec3(0, 0, -std::sqrt(2 * 9.81 * height_m));
  m.time_step_s = time_step_limits(m, s.particles, 0.1).recommended_s;
  Simulation sim(std::move(m), std::move(s));
  sim.step();  // the bonds form at t = 0
  DropResult r;
  r.bonds_formed = static_cast<std::int64_t>(sim.state().bonds.size()) + sim.state().bonds.broken_total;
  sim.advance(static_cast<std::int64_t>(0.1 / sim.model().time_step_s));  // impact and rebound
  r.bonds_left = static_cast<std::int64_t>(sim.state().bonds.size());
  bonded_fragments(sim.state().particles, sim.state().bonds, r.fragments);
  r.largest_share = static_cast<double>(r.fragments.front()) / static_cast<double>(t.size());
  return r;
}

// Fragment sizes as Table 1's size classes: single spheres count as fines (<= 10 mm), a piece of n spheres as a
// clod of diameter 2 r cbrt(n / phi), phi the template's solid fraction.
std::string distribution(const DropResult& r, const ClodTemplate& t) {
  const double upper_mm[] = {10, 29.5, 69.5, 109.5, 1e9};
  double share[5] = {0, 0, 0, 0, 0};
  std::int64_t total = 0;
  for (std::int64_t n : r.fragments) total += n;
  for (std::int64_t n : r.fragments) {
    const double d_mm = n == 1 ? 10.0 : 1e3 * 2 * t.radii[0] * std::cbrt(static_cast<double>(n) / t.solid_fraction());
    int b = 0;
    while (d_mm > upper_mm[b]) ++b;
    share[b] += static_cast<double>(n) / static_cast<double>(total);
  }
  char line[256];
  std::snprintf(line, sizeof line, "mass in <=10 mm %.2f, 10-29 %.2f, 30-69 %.2f, 70-109 %.2f, >=110 %.2f", share[0],
                share[1], share[2], share[3], share[4]);
  return line;
}

}  // namespace

TEST(ClodBreakage, NinetyMillimetreClodStaysWholeBelowAThresholdHeightAndBreaksAbove) {
  const BondProperties bond = fixtures::bond(1e8, 1e8, 5e4, 5e4, 0.004);
  const ClodTemplate& t = clod_90mm();
  std::printf("90 mm clod: %zu spheres of 10 mm, solid fraction %.3f\n", t.size(), t.solid_fraction());
  // "whole": the largest piece keeps at least 80 % of the clod
  auto whole = [](const DropResult& r) { return r.largest_share >= 0.8; };
  double previous_share = 1.0;
  double highest_whole = 0, lowest_broken = 1e9;
  for (double h : {0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0}) {
    const DropResult r = drop(bond, h);
    std::printf("drop from %.2f m: %lld of %lld bonds left, %zu fragments, largest %.2f; %s\n", h,
                static_cast<long long>(r.bonds_left), static_cast<long long>(r.bonds_formed), r.fragments.size(),
                r.largest_share, distribution(r, t).c_str());
    EXPECT_LE(r.largest_share, previous_share + 0.02) << "a higher drop left a larger piece";
    previous_share = r.largest_share;
    if (whole(r)) highest_whole = std::max(highest_whole, h);
    else lowest_broken = std::min(lowest_broken, h);
  }
  EXPECT_GE(highest_whole, 0.1);
  EXPECT_LE(lowest_broken, 0.5);
  EXPECT_LT(highest_whole, lowest_broken) << "whole and broken heights overlap";
  // narrow the threshold down by bisection
  double lo = highest_whole, hi = lowest_broken;
  for (int k = 0; k < 3; ++k) {
    const double mid = 0.5 * (lo + hi);
    (whole(drop(bond, mid)) ? lo : hi) = mid;
  }
  std::printf("threshold height: between %.3f and %.3f m (impact speed %.2f-%.2f m/s)\n", lo, hi,
              std::sqrt(2 * 9.81 * lo), std::sqrt(2 * 9.81 * hi));
  EXPECT_LT(hi - lo, 0.05);
}

TEST(ClodBreakage, WithThePapersBondValuesAClodSurvivesATwoMetreDrop) {
  const DropResult r = drop(fixtures::paper_bond(), 2.0);
  std::printf("paper bonds, drop from 2 m: %lld of %lld bonds left, largest piece %.3f\n",
              static_cast<long long>(r.bonds_left), static_cast<long long>(r.bonds_formed), r.largest_share);
  EXPECT_GT(r.largest_share, 0.99);
}
