// The stacking angle's measuring routine: exact on points that lie on a line, and within the column
// resolution on a pile of spheres built to a known angle.
#include "lab/pile_angle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace rollsim::lab {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Spheres of radius r stacked in columns of 2r under the surface z = surface(x), for x in [r, x_end).
template <class Surface>
void fill_under(std::vector<Vec3>& centres, std::vector<double>& radii, double r, double x_end, Surface surface,
                double y = 0.1) {
  for (double x = r; x < x_end; x += 2 * r)
    for (double z = r; z + r <= surface(x) + 1e-12; z += 2 * r) centres.push_back(Vec3(x, y, z)), radii.push_back(r);
}

// A tent of single 10 mm spheres, 30 degrees each side of its crest at x = 0, on a base at the feet.
struct Heap {
  std::vector<Vec3> centres;
  std::vector<double> radii;
  double base_z_m = 0.3 - std::tan(30 * kDeg) * 0.3;
};
Heap tent_of_spheres() {
  Heap h;
  for (int k = -30; k <= 30; ++k) {
    const double x = 0.01 * k;
    h.centres.push_back(Vec3(x, 0, 0.3 - std::tan(30 * kDeg) * std::abs(x) - 0.005));
    h.radii.push_back(0.005);
  }
  return h;
}

TEST(PileAngle, LineThroughExactPointsGivesTheirSlope) {
  std::vector<BoundaryPoint> points;
  for (int k = 0; k < 20; ++k) points.push_back({0.01 * k, 0.3 - 0.81 * 0.01 * k});  // the paper's slope 0.81
  const LineFit f = fit_line(points);
  EXPECT_NEAR(f.slope, -0.81, 1e-12);
  EXPECT_NEAR(f.intercept_m, 0.3, 1e-12);
  EXPECT_NEAR(f.r_squared, 1.0, 1e-12);
  EXPECT_NEAR(f.angle_deg(), std::atan(0.81) / kDeg, 1e-10);  // 39.0 deg, as the paper's 0.81 gives
  EXPECT_NEAR(f.angle_deg(), 39.0, 0.05);
}

TEST(PileAngle, PileOfSpheresBuiltToAKnownAngleIsMeasuredAtIt) {
  // A wedge of 10 mm spheres on a plate: flat crest for x < 0.1, then a 39 degree slope down to the
  // toe, every sphere centre below the slope surface, with a random spread in y (the view's depth).
  const double r = 0.005, slope = std::tan(39.0 * kDeg), crest_z = 0.2;
  std::vector<Vec3> centres;
  std::vector<double> radii;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> y(0.0, 0.3);
  for (double x = r; x < 0.1 + crest_z / slope; x += 2 * r)
    for (double z = r; z < crest_z; z += 2 * r) {
      const double surface = x < 0.1 ? crest_z : crest_z - slope * (x - 0.1);
      if (z + r > surface + 1e-12) continue;
      centres.push_back(Vec3(x, y(rng), z));
      radii.push_back(r);
    }
  PileAngleOptions o;
  o.column_width_m = 2 * r;
  const PileAngle a = measure_pile_angle(centres, radii, o);
  ASSERT_TRUE(a.right.line.has_value());
  EXPECT_FALSE(a.left.line.has_value());  // the crest runs to the wall: no left flank
  // spheres stacked in columns of 2r follow the slope to within one sphere: the angle to within 1.5 degrees
  EXPECT_NEAR(*a.angle_deg(), 39.0, 1.5);
  EXPECT_GT(a.right.line->r_squared, 0.99);
  EXPECT_NEAR(a.crest.z_m, crest_z, 2 * r);
}

// The full-scale stacking run's failure: clods that rolled 1.0-1.5 m across the plate sat in the flank's
// height band, and a fit through them gave 3.5 deg for a pile whose face stands near 55 deg. The flank is
// the run of columns connected to the crest; the rolled clods beyond the gap are counted, not fitted.
TEST(PileAngle, ClodsThatRolledAwayAreNotPartOfTheFlank) {
  const double r = 0.005, slope = std::tan(55.0 * kDeg), crest_z = 0.3;
  std::vector<Vec3> centres;
  std::vector<double> radii;
  for (double x = r; x < 0.3 + crest_z / slope; x += 2 * r)  // a 55 degree face from x = 0.3
    for (double z = r; z < crest_z; z += 2 * r) {
      const double surface = x < 0.3 ? crest_z : crest_z - slope * (x - 0.3);
      if (z + r > surface + 1e-12) continue;
      centres.push_back(Vec3(x, 0.1, z));
      radii.push_back(r);
    }
  for (const double x : {1.0, 1.2, 1.5})  // 130 mm clods of 10 mm spheres that rolled away: tops at 0.13 m
    for (double z = r; z < 0.13; z += 2 * r) centres.push_back(Vec3(x, 0.1, z)), radii.push_back(r);
  PileAngleOptions o;
  o.column_width_m = 0.02;
  const PileAngle a = measure_pile_angle(centres, radii, o);
  ASSERT_TRUE(a.right.line.has_value());
  EXPECT_NEAR(*a.angle_deg(), 55.0, 2.0);
  EXPECT_GT(a.right.line->r_squared, 0.98);
  EXPECT_EQ(a.right.detached_columns, 3u);
  ASSERT_TRUE(a.right.toe.has_value());
  EXPECT_LT(a.right.toe->x_m, 0.3 + crest_z / slope + 0.02);
  // with the connection test off (any gap allowed) the rolled clods enter the fit and flatten the line
  o.max_empty_columns = 1000;
  const PileAngle loose = measure_pile_angle(centres, radii, o);
  EXPECT_EQ(loose.right.detached_columns, 0u);
  EXPECT_LT(*loose.angle_deg(), 40.0);
  // Lone fines lying on the plate between the pile and the clods (every 20 mm from the toe to 1.5 m) leave
  // no empty column, but a column lower than two column widths is not pile: the clods stay detached.
  o = {};
  o.column_width_m = 0.02;
  for (double x = 0.52; x < 1.5; x += 0.02) centres.push_back(Vec3(x, 0.2, r)), radii.push_back(r);
  const PileAngle fines = measure_pile_angle(centres, radii, o);
  EXPECT_NEAR(*fines.angle_deg(), 55.0, 2.0);
  EXPECT_LT(fines.right.toe->x_m, 0.3 + crest_z / slope + 0.02);
  o.min_column_height_m = 0.0;  // every sphere counts: the fines join the clods to the pile
  EXPECT_LT(*measure_pile_angle(centres, radii, o).angle_deg(), 40.0);
}

TEST(PileAngle, BothFlanksOfASymmetricHeap) {
  const Heap tent = tent_of_spheres();
  PileAngleOptions o;
  o.base_z_m = tent.base_z_m;
  const PileAngle a = measure_pile_angle(tent.centres, tent.radii, o);
  ASSERT_TRUE(a.left.line && a.right.line);
  EXPECT_NEAR(a.left.line->angle_deg(), 30.0, 1e-9);
  EXPECT_NEAR(a.right.line->angle_deg(), 30.0, 1e-9);
  EXPECT_NEAR(*a.angle_deg(), 30.0, 1e-9);
}

// The contour rule on an even slope: points along the stair of column tops and steps lie about the slope
// surface as the column tops do, and give its angle within the column resolution.
TEST(PileAngle, ContourPointsOfAnEvenSlopeGiveItsAngle) {
  const double r = 0.005, slope = std::tan(39.0 * kDeg), crest_z = 0.2;
  std::vector<Vec3> centres;
  std::vector<double> radii;
  fill_under(centres, radii, r, 0.1 + crest_z / slope, [&](double x) { return x < 0.1 ? crest_z : crest_z - slope * (x - 0.1); });
  PileAngleOptions o;
  o.column_width_m = 2 * r;
  o.fit_points = PileFitPoints::contour;
  const PileAngle a = measure_pile_angle(centres, radii, o);
  ASSERT_TRUE(a.right.line.has_value());
  EXPECT_FALSE(a.left.line.has_value());
  EXPECT_NEAR(*a.angle_deg(), 39.0, 1.5);
  EXPECT_GT(a.right.line->r_squared, 0.99);
  EXPECT_GT(a.right.points.size(), 4 * a.right.columns.size() / 2);  // several points per column
  EXPECT_LT(a.right.largest_step_m, 2 * 2 * r * slope + 1e-9);      // no face: steps of a sphere or two
}

// The full-scale run's block (CCD row 4): the fill stands 0.45 m high to x = 0.4 with a vertical face, and
// what ran out lies below 0.15 m as a 30 degree talus. One top per column leaves the face out (it is one
// column's step): the line is the talus's. The contour has the face and gives a far steeper line, and the
// flank names the step.
TEST(PileAngle, AStandingFaceIsInTheContourFitAndNamed) {
  const double r = 0.005, talus = std::tan(30.0 * kDeg);
  std::vector<Vec3> centres;
  std::vector<double> radii;
  fill_under(centres, radii, r, 0.4 + 0.15 / talus, [&](double x) { return x < 0.4 ? 0.45 : 0.15 - talus * (x - 0.4); });
  PileAngleOptions o;
  o.column_width_m = 0.02;
  o.low_fraction = 0.1;  // the band 45 to 383 mm: the talus's top part and the face
  const PileAngle tops = measure_pile_angle(centres, radii, o);
  ASSERT_TRUE(tops.right.line.has_value());
  EXPECT_NEAR(tops.right.line->angle_deg(), 30.0, 2.0);
  EXPECT_NEAR(tops.right.largest_step_m, 0.30, 0.02);
  EXPECT_NEAR(tops.right.largest_step_x_m, 0.4, 0.02);
  o.fit_points = PileFitPoints::contour;
  const PileAngle contour = measure_pile_angle(centres, radii, o);
  ASSERT_TRUE(contour.right.line.has_value());
  EXPECT_GT(contour.right.line->angle_deg(), 50.0);  // 53.3: the face's points and the talus's in one line
  EXPECT_NEAR(contour.right.largest_step_m, 0.30, 0.02);
  // the block alone (nothing ran out): the contour still comes down to the plate at its face, and with no
  // column top in the band every point has the face's x: the line is vertical. One top per column has none.
  std::vector<Vec3> block;
  std::vector<double> block_radii;
  fill_under(block, block_radii, r, 0.4, [](double) { return 0.45; });
  EXPECT_FALSE(measure_pile_angle(block, block_radii, PileAngleOptions{}).right.line.has_value());
  const PileAngle alone = measure_pile_angle(block, block_radii, o);
  ASSERT_TRUE(alone.right.line.has_value());
  EXPECT_DOUBLE_EQ(alone.right.line->angle_deg(), 90.0);
  EXPECT_GT(alone.right.toe->x_m, 0.38);  // the block's last column
  // A fill that stood in the box with its top rising to the baffle's line: the crest is the last column, nothing
  // lies beyond it. Measuring the open side of a box, the face comes straight down from the crest (the reduced
  // stacking chain's centre runs at seeds 58 and 115 ended so and gave no angle, which stopped the calibration).
  std::vector<Vec3> leaning;
  std::vector<double> leaning_radii;
  fill_under(leaning, leaning_radii, r, 0.4, [](double x) { return 0.2 + x; });
  EXPECT_FALSE(measure_pile_angle(leaning, leaning_radii, o).right.line.has_value());  // both flanks: an edge
  o.flanks = PileFlanks::right;  // the box test's: the side the baffle opened
  const PileAngle crest_at_face = measure_pile_angle(leaning, leaning_radii, o);
  EXPECT_GT(crest_at_face.crest.x_m, 0.38);
  EXPECT_TRUE(crest_at_face.right.columns.empty());
  ASSERT_TRUE(crest_at_face.right.line.has_value());
  EXPECT_DOUBLE_EQ(crest_at_face.right.line->angle_deg(), 90.0);
}

// Clods that ran out one deep onto the plate and still touch each other and the pile: an apron as high as one
// 130 mm clod, connected to a 40 degree face. In the band of the fractions alone (from 0.15 of a 0.45 m crest,
// 68 mm) the apron's tops pull the line flat; from one clod's diameter up only the face is fitted.
TEST(PileAngle, AnApronOfClodsOneDeepIsNotTheFace) {
  const double r = 0.005, slope = std::tan(40.0 * kDeg), crest_z = 0.45;
  const double toe = 0.2 + crest_z / slope;
  std::vector<Vec3> centres;
  std::vector<double> radii;
  fill_under(centres, radii, r, toe + 0.6, [&](double x) {
    const double face = x < 0.2 ? crest_z : crest_z - slope * (x - 0.2);
    return std::max(face, x < toe + 0.6 ? 0.12 : 0.0);  // the apron: 120 mm tops to 0.6 m past the toe
  });
  for (const PileFitPoints fit : {PileFitPoints::column_tops, PileFitPoints::contour}) {
    PileAngleOptions o;
    o.column_width_m = 0.02;
    o.fit_points = fit;
    const PileAngle fractions = measure_pile_angle(centres, radii, o);
    ASSERT_TRUE(fractions.right.line.has_value());
    EXPECT_LT(fractions.right.line->angle_deg(), 33.0);
    o.min_flank_height_m = 0.13;
    const PileAngle face = measure_pile_angle(centres, radii, o);
    ASSERT_TRUE(face.right.line.has_value());
    EXPECT_NEAR(face.right.line->angle_deg(), 40.0, 2.0);
  }
}

// A box test measures the flank the baffle opened: the heap's left side is left out when asked.
TEST(PileAngle, OnlyTheAskedFlankIsMeasured) {
  const Heap tent = tent_of_spheres();
  PileAngleOptions o;
  o.base_z_m = tent.base_z_m;
  o.flanks = PileFlanks::right;
  const PileAngle right = measure_pile_angle(tent.centres, tent.radii, o);
  EXPECT_FALSE(right.left.line.has_value());
  EXPECT_TRUE(right.left.columns.empty());
  ASSERT_TRUE(right.right.line.has_value());
  EXPECT_NEAR(*right.angle_deg(), 30.0, 1e-9);
  o.flanks = PileFlanks::left;
  const PileAngle left = measure_pile_angle(tent.centres, tent.radii, o);
  EXPECT_FALSE(left.right.line.has_value());
  ASSERT_TRUE(left.left.line.has_value());
  EXPECT_NEAR(*left.angle_deg(), 30.0, 1e-9);
}

TEST(PileAngle, RefusesBadOptions) {
  PileAngleOptions o;
  o.column_width_m = 0;
  EXPECT_THROW(measure_pile_angle({}, {}, o), std::invalid_argument);
  o = {};
  o.low_fraction = 0.9;
  o.high_fraction = 0.5;
  EXPECT_THROW(measure_pile_angle({}, {}, o), std::invalid_argument);
  o = {};
  o.max_empty_columns = -1;
  EXPECT_THROW(measure_pile_angle({}, {}, o), std::invalid_argument);
  o = {};
  o.min_flank_height_m = -0.01;
  EXPECT_THROW(measure_pile_angle({}, {}, o), std::invalid_argument);
  o = {};
  o.contour_step_m = 0.0;
  EXPECT_THROW(measure_pile_angle({}, {}, o), std::invalid_argument);
}

}  // namespace
}  // namespace rollsim::lab
