// The Verlet list holds exactly the pairs within r_i + r_j + skin (against brute force), whichever axis the
// cell order runs along, and contact histories survive rebuilds and the particle reordering that comes with them.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>
#include <string>

#include "dem/neighbors/neighbor_search.h"
#include "dem/parallel.h"
#include "test_models.h"

using namespace rollsim::dem;

namespace {

// The list of s holds exactly the pairs within r_i + r_j + skin, each row's partners after i and increasing;
// returns the number of such pairs.
size_t expect_exact_sorted_list(const State& s, double skin, const std::string& what) {
  const auto& p = s.particles;
  std::set<std::pair<ParticleId, ParticleId>> listed, brute;
  for (size_t i = 0; i < p.size(); ++i)
    for (auto k = s.pairs.row_start[i]; k < s.pairs.row_start[i + 1]; ++k) {
      const size_t j = static_cast<size_t>(s.pairs.partner[static_cast<size_t>(k)]);
      EXPECT_GT(j, i) << what;
      if (k > s.pairs.row_start[i]) {
        EXPECT_GT(s.pairs.partner[static_cast<size_t>(k)], s.pairs.partner[static_cast<size_t>(k) - 1]) << what;
      }
      listed.insert({std::min(p.id[i], p.id[j]), std::max(p.id[i], p.id[j])});
    }
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = i + 1; j < p.size(); ++j) {
      const double cut = p.radius[i] + p.radius[j] + skin;
      if ((p.position[i] - p.position[j]).squaredNorm() < cut * cut)
        brute.insert({std::min(p.id[i], p.id[j]), std::max(p.id[i], p.id[j])});
    }
  EXPECT_EQ(listed, brute) << what;
  return brute.size();
}

}  // namespace

TEST(NeighborSearch, PairListEqualsBruteForce) {
  State s = fixtures::random_packing(1500, 0.004, 0.12, 0.12, 0.12, 9);
  // polydisperse: shrink some radii
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.5, 1.0);
  for (auto& r : s.particles.radius) r *= u(rng);
  NeighborSearch ns(Vec3::Zero(), Vec3::Constant(0.12), 0.002);
  std::vector<Wall> walls;
  std::vector<WallState> ws;
  ns.rebuild(s.particles, s.pairs, s.wall_contacts, walls, ws, 0);
  EXPECT_GT(expect_exact_sorted_list(s, 0.002, "polydisperse cube"), 100u);
}

// A bed long along one axis and large enough for the threaded force loop is put in cell order along that axis
// (the thread blocks then meet across its smallest face); the list is still exact and sorted.
TEST(NeighborSearch, ALongBedIsOrderedAlongItsLengthAndItsListStaysExact) {
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 size = Vec3::Constant(0.06);
    size[axis] = 0.36;
    State s = fixtures::random_packing(3000, 0.0025, size.x(), size.y(), size.z(), 5 + static_cast<unsigned>(axis));
    ASSERT_GE(static_cast<long>(s.particles.size()), kParallelMinItems);
    NeighborSearch ns(Vec3::Zero(), size, 0.002);
    std::vector<Wall> walls;
    std::vector<WallState> ws;
    ns.rebuild(s.particles, s.pairs, s.wall_contacts, walls, ws, 0);
    const auto& p = s.particles;
    // in cell order along the long axis: the first tenth of the particles lies in the first sixth of the bed
    const size_t tenth = p.size() / 10;
    for (size_t i = 0; i < tenth; ++i) ASSERT_LT(p.position[i][axis], 0.36 / 6) << "axis " << axis << " particle " << i;
    EXPECT_GT(expect_exact_sorted_list(s, 0.002, "long along axis " + std::to_string(axis)), 1000u);
  }
}

TEST(NeighborSearch, HistoryFollowsPairsThroughReordering) {
  State s = fixtures::random_packing(500, 0.005, 0.1, 0.1, 0.1, 4);
  NeighborSearch ns(Vec3::Zero(), Vec3::Constant(0.1), 0.002);
  std::vector<Wall> walls;
  std::vector<WallState> ws;
  ns.rebuild(s.particles, s.pairs, s.wall_contacts, walls, ws, 0);
  // tag every pair's history with a value that encodes its ids, oriented (lower index row)
  auto& p = s.particles;
  for (size_t i = 0; i < p.size(); ++i)
    for (auto k = s.pairs.row_start[i]; k < s.pairs.row_start[i + 1]; ++k) {
      auto& h = s.pairs.history.tangential(static_cast<size_t>(k));
      const size_t j = static_cast<size_t>(s.pairs.partner[static_cast<size_t>(k)]);
      s.pairs.touching[static_cast<size_t>(k)] = 1;
      h = Vec3(static_cast<double>(p.id[i]), static_cast<double>(p.id[j]), 1.0);
    }
  // shuffle the particles (as if they had moved a lot) and rebuild: the ordering changes
  std::vector<ParticleIndex> shuffle(p.size());
  std::iota(shuffle.begin(), shuffle.end(), 0);
  std::shuffle(shuffle.begin(), shuffle.end(), std::mt19937_64(3));
  // the search holds old-index histories; permuting behind its back would break them, so instead move
  // the particles by a tiny amount and force a rebuild with a different cell grid origin
  NeighborSearch other(Vec3::Constant(-0.013), Vec3::Constant(0.1), 0.002);
  other.rebuild(p, s.pairs, s.wall_contacts, walls, ws, 1);
  size_t checked = 0;
  for (size_t i = 0; i < p.size(); ++i)
    for (auto k = s.pairs.row_start[i]; k < s.pairs.row_start[i + 1]; ++k) {
      const auto h = s.pairs.history.get(static_cast<size_t>(k));
      const size_t j = static_cast<size_t>(s.pairs.partner[static_cast<size_t>(k)]);
      ASSERT_TRUE(s.pairs.touching[static_cast<size_t>(k)]);
      const Vec3 t = h.tangential_displacement;
      // either the same orientation (id_i, id_j, 1) or flipped: -(id_j, id_i, 1)
      if (t.z() > 0) {
        EXPECT_EQ(t.x(), static_cast<double>(p.id[i]));
        EXPECT_EQ(t.y(), static_cast<double>(p.id[j]));
      } else {
        EXPECT_EQ(-t.x(), static_cast<double>(p.id[j]));
        EXPECT_EQ(-t.y(), static_cast<double>(p.id[i]));
      }
      ++checked;
    }
  EXPECT_GT(checked, 500u);
}

TEST(NeighborSearch, ASpinningRollerThatSwingsALittleMovesItsSurfaceOnlyByTheSwing) {
  // A roller on a pitching frame: half a turn about its own axis (which moves no surface point) and a
  // 1 mrad swing. Its surface has moved by at most the swing times its bounding radius, not by the
  // whole turn's angle times it (which would rebuild the lists every step of a driven roller).
  Wall w;
  w.shape = geometry::Cylinder::solid(0.065, 0.3);
  WallState s;
  s.orientation_at_build = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitX()));  // the roller's axis tilted in the world
  const Quat twist(Eigen::AngleAxisd(3.0, Vec3::UnitZ()));                 // about its own axis (local z)
  const Quat swing(Eigen::AngleAxisd(1e-3, Vec3::UnitY()));
  s.orientation = s.orientation_at_build * swing * twist;
  const double R = geometry::bounding_radius(w.shape);
  EXPECT_NEAR(wall_surface_displacement(w, s), 1e-3 * R, 1e-9 * R);
  // the twist alone: nothing moves; a plate (no symmetry axis) moves by the whole angle
  s.orientation = s.orientation_at_build * twist;
  EXPECT_LT(wall_surface_displacement(w, s), 1e-12);
  Wall plate;
  plate.shape = geometry::RectanglePlate(Vec3::Zero(), Vec3::UnitZ(), Vec3::UnitX(), 0.2, 0.1);
  s.orientation = s.orientation_at_build * swing * twist;
  EXPECT_NEAR(wall_surface_displacement(plate, s), s.orientation.angularDistance(s.orientation_at_build) *
                                                      geometry::bounding_radius(plate.shape), 1e-12);
}
