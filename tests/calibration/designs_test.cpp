// Designs checked for their defining properties (run counts, balance, orthogonality, resolution,
// rotatability) and against the paper's own design tables (Tables 5, 7, 10).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <set>

#include "support/csv_table.h"
#include "support/input_error.h"
#include "calibration/designs/design_box_behnken.h"
#include "calibration/designs/design_central_composite.h"
#include "calibration/designs/design_factorial.h"
#include "calibration/designs/design_plackett_burman.h"
#include "calibration/fitting/model_terms.h"
#include "calibration/designs/steepest_ascent.h"
#include "paper_data.h"

namespace rollsim::calibration {
namespace {

std::vector<FactorCoding> unit_factors(int k) {
  std::vector<FactorCoding> factors;
  for (int i = 0; i < k; ++i) factors.push_back({std::string(1, static_cast<char>('A' + i)), 0.0, 1.0});
  return factors;
}

// X'X of a model over the design is diagonal: every pair of model columns is orthogonal.
bool model_is_orthogonal(const Eigen::MatrixXd& coded, ModelOrder order) {
  const Eigen::MatrixXd X = model_matrix(model_terms(static_cast<int>(coded.cols()), order), coded);
  const Eigen::MatrixXd xtx = X.transpose() * X;
  const Eigen::MatrixXd off = xtx - Eigen::MatrixXd(xtx.diagonal().asDiagonal());
  return off.cwiseAbs().maxCoeff() < 1e-9;
}

// Prediction variance of the quadratic model (in units of sigma^2) at coded x.
double prediction_variance(const Eigen::MatrixXd& coded, const Eigen::VectorXd& x) {
  const auto terms = model_terms(static_cast<int>(coded.cols()), ModelOrder::quadratic);
  const Eigen::MatrixXd X = model_matrix(terms, coded);
  const Eigen::RowVectorXd row = model_row(terms, x);
  return row * (X.transpose() * X).inverse() * row.transpose();
}

// Rotatable: the prediction variance is the same at every point of a sphere about the centre. Checked at
// the axis points, the diagonal direction and a few irregular directions, at three radii.
double rotatability_spread(const Eigen::MatrixXd& coded) {
  const auto k = coded.cols();
  double worst = 0.0;
  for (const double radius : {0.5, 1.0, 1.5}) {
    std::vector<Eigen::VectorXd> directions;
    for (Eigen::Index i = 0; i < k; ++i) directions.push_back(Eigen::VectorXd::Unit(k, i));
    directions.push_back(Eigen::VectorXd::Ones(k));
    Eigen::VectorXd irregular(k);
    for (Eigen::Index i = 0; i < k; ++i) irregular(i) = std::sin(1.7 * static_cast<double>(i) + 0.3);
    directions.push_back(irregular);
    double lo = 1e300;
    double hi = 0.0;
    for (auto d : directions) {
      const double v = prediction_variance(coded, radius * d.normalized());
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    worst = std::max(worst, (hi - lo) / hi);
  }
  return worst;
}

bool balanced(const Eigen::MatrixXd& columns) { return columns.colwise().sum().cwiseAbs().maxCoeff() < 1e-12; }

TEST(FullFactorial, RunCountsBalanceAndOrthogonalInteractionModel) {
  for (int k = 1; k <= 6; ++k) {
    const Design d = full_factorial(unit_factors(k));
    EXPECT_EQ(d.runs(), 1 << k);
    EXPECT_TRUE(balanced(d.coded));
    EXPECT_TRUE(model_is_orthogonal(d.coded, ModelOrder::interaction));
  }
  const Design three = multilevel_factorial(unit_factors(2), 3);
  EXPECT_EQ(three.runs(), 9);
  EXPECT_EQ(std::set<double>(three.coded.col(0).begin(), three.coded.col(0).end()), (std::set<double>{-1, 0, 1}));
}

TEST(FractionalFactorial, TabulatedGeneratorsGiveTheirResolutionAndOrthogonalMainEffects) {
  // (k, p, resolution) of the textbook table.
  const std::vector<std::array<int, 3>> table{{3, 1, 3}, {4, 1, 4}, {5, 1, 5}, {5, 2, 3}, {6, 1, 6}, {6, 2, 4},
                                              {6, 3, 3}, {7, 1, 7}, {7, 2, 4}, {7, 3, 4}, {7, 4, 3}, {8, 2, 5},
                                              {8, 3, 4}, {8, 4, 4}, {9, 2, 6}, {9, 3, 4}, {9, 4, 4}, {9, 5, 3}};
  for (const auto& [k, p, resolution] : table) {
    SCOPED_TRACE(testing::Message() << "2^(" << k << "-" << p << ")");
    const auto generators = standard_generators(k, p);
    EXPECT_EQ(design_resolution(k, generators), resolution);
    const Design d = fractional_factorial(unit_factors(k), generators);
    EXPECT_EQ(d.runs(), 1 << (k - p));
    EXPECT_TRUE(balanced(d.coded));
    EXPECT_TRUE(model_is_orthogonal(d.coded, ModelOrder::linear));
    // Resolution V and up: two-factor interactions are clear of main effects and of each other.
    if (resolution >= 5) {
      EXPECT_TRUE(model_is_orthogonal(d.coded, ModelOrder::interaction));
    }
  }
  // Resolution III really aliases: 2^(3-1) with C=AB has C identical to the AB column.
  const Design d = fractional_factorial(unit_factors(3), {"C=AB"});
  EXPECT_EQ(d.coded.col(2), (d.coded.col(0).array() * d.coded.col(1).array()).matrix());
  EXPECT_FALSE(model_is_orthogonal(d.coded, ModelOrder::interaction));
}

TEST(PlackettBurman, EverySizeHasBalancedMutuallyOrthogonalColumns) {
  for (const int n : plackett_burman_sizes()) {
    SCOPED_TRACE(n);
    const Design d = plackett_burman(unit_factors(3), n);
    Eigen::MatrixXd all(n, n - 1);
    all << d.coded, d.dummy_coded;
    EXPECT_EQ(d.runs(), n);
    EXPECT_TRUE(balanced(all));
    EXPECT_LT((all.transpose() * all - n * Eigen::MatrixXd::Identity(n - 1, n - 1)).cwiseAbs().maxCoeff(), 1e-9);
  }
  EXPECT_EQ(plackett_burman(unit_factors(11)).runs(), 12);
  EXPECT_EQ(plackett_burman(unit_factors(12)).runs(), 16);
}

TEST(PlackettBurman, TwelveRunDesignIsThePapersTable7) {
  const support::CsvTable table = support::read_csv(paper::paper_csv("table7_plackett_burman_firmness.csv"));
  const Design d = plackett_burman(unit_factors(5), 12);
  ASSERT_EQ(d.dummy_coded.cols(), 6);
  for (std::size_t r = 0; r < 12; ++r) {
    for (int c = 0; c < 11; ++c) {
      const double ours = c < 5 ? d.coded(static_cast<Eigen::Index>(r), c) : d.dummy_coded(static_cast<Eigen::Index>(r), c - 5);
      EXPECT_EQ(ours, table.number(r, table.column(fmt::format("X{}", c + 5)))) << "run " << r + 1 << " column " << c;
    }
  }
}

TEST(CentralComposite, RotatableAlphaMakesTheVarianceDependOnlyOnRadius) {
  for (int k = 2; k <= 5; ++k) {
    SCOPED_TRACE(k);
    const Design d = central_composite(unit_factors(k), {AlphaKind::rotatable, 0.0}, 5);
    EXPECT_EQ(d.runs(), (1 << k) + 2 * k + 5);
    EXPECT_NEAR(d.coded.maxCoeff(), std::pow(1 << k, 0.25), 1e-12);
    EXPECT_LT(rotatability_spread(d.coded), 1e-9);
  }
  // A face-centred design is not rotatable: the same check tells the difference.
  const Design face = central_composite(unit_factors(3), {AlphaKind::face_centred, 1.0}, 5);
  EXPECT_GT(rotatability_spread(face.coded), 0.05);
  // Half-fraction core: 2^(5-1) + 10 + 6 runs, rotatable with alpha = 16^(1/4) = 2.
  const Design half = central_composite(unit_factors(5), {AlphaKind::rotatable, 0.0}, 6, {"E=ABCD"});
  EXPECT_EQ(half.runs(), 32);
  EXPECT_LT(rotatability_spread(half.coded), 1e-9);
}

TEST(CentralComposite, FourFactorRotatableDesignIsThePapersTable5) {
  const support::CsvTable table = support::read_csv(paper::paper_csv("table5_ccd_stacking_angle.csv"));
  const std::vector<std::string> names{"mu_s_soil_soil", "mu_r_soil_soil", "mu_s_soil_steel", "surface_energy_J_m2"};
  std::vector<FactorCoding> factors{coding_from_range(names[0], 0.3, 0.9), coding_from_range(names[1], 0.05, 0.15),
                                    coding_from_range(names[2], 0.4, 0.6), coding_from_range(names[3], 3.0, 9.0)};
  const Design d = central_composite(factors, {AlphaKind::rotatable, 0.0}, 6);
  const Eigen::MatrixXd real = d.real();
  ASSERT_EQ(static_cast<std::size_t>(d.runs()), table.row_count());
  for (std::size_t r = 0; r < table.row_count(); ++r) {
    for (std::size_t f = 0; f < names.size(); ++f) {
      EXPECT_NEAR(real(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(f)), table.number(r, table.column(names[f])), 1e-12)
          << "run " << r + 1 << " " << names[f];
    }
  }
}

// A replicated design: the whole design again after itself, as many times as asked, each copy a block, so that
// the first 30 runs of a CCD x 4 are one whole CCD. Every point then has pure error (4 runs at each factorial
// and axial point of Table 5's design, 24 at its centre), and the quadratic model stays estimable.
TEST(ReplicatedDesign, EveryRunRepeatedInWholeCopiesNumberedAsBlocks) {
  Design d = central_composite(unit_factors(4), {AlphaKind::rotatable, 0.0}, 6);
  const Design once = d;
  replicate_design(d, 1);
  EXPECT_EQ(d.runs(), 30);
  EXPECT_TRUE(d.block.empty());
  EXPECT_EQ(design_csv_text(d).find("block"), std::string::npos);  // an unreplicated design's file as before

  replicate_design(d, 4);
  ASSERT_EQ(d.runs(), 120);
  ASSERT_EQ(d.block.size(), 120u);
  ASSERT_EQ(d.point_type.size(), 120u);
  for (Eigen::Index r = 0; r < 120; ++r) {
    EXPECT_EQ(d.coded.row(r), once.coded.row(r % 30)) << r;
    EXPECT_EQ(d.point_type[static_cast<std::size_t>(r)], once.point_type[static_cast<std::size_t>(r % 30)]);
    EXPECT_EQ(d.block[static_cast<std::size_t>(r)], 1 + r / 30) << r;
  }
  const Eigen::MatrixXd X = model_matrix(model_terms(4, ModelOrder::quadratic), d.coded);
  EXPECT_EQ(Eigen::FullPivLU<Eigen::MatrixXd>(X).rank(), 15);
  // design.csv carries the block, which the sweep does not take for a scene setting
  const support::CsvTable csv = support::parse_csv(design_csv_text(d), "design.csv");
  ASSERT_EQ(csv.row_count(), 120u);
  EXPECT_EQ(csv.number(119, csv.column("block")), 4.0);
  EXPECT_EQ(csv.number(30, csv.column("std_order")), 31.0);

  // Centre points added afterwards join the last block; replicating a replicated design numbers on.
  add_centre_points(d, 2);
  EXPECT_EQ(d.block.back(), 4);
  Design twice = once;
  replicate_design(twice, 2);
  replicate_design(twice, 2);
  EXPECT_EQ(twice.block.back(), 4);
  EXPECT_THROW(replicate_design(twice, 0), support::InputError);
}

TEST(BoxBehnken, RunCountsThreeLevelsAndEstimableQuadraticForThreeToSevenFactors) {
  const std::map<int, int> edge_runs{{3, 12}, {4, 24}, {5, 40}, {6, 48}, {7, 56}};
  for (const auto& [k, runs] : edge_runs) {
    SCOPED_TRACE(k);
    const Design d = box_behnken(unit_factors(k), 3);
    EXPECT_EQ(d.runs(), runs + 3);
    EXPECT_TRUE(balanced(d.coded));
    for (Eigen::Index c = 0; c < k; ++c) {
      EXPECT_EQ(std::set<double>(d.coded.col(c).begin(), d.coded.col(c).end()), (std::set<double>{-1, 0, 1}));
    }
    // Main effects and interactions orthogonal to each other; the full quadratic has full rank.
    EXPECT_TRUE(model_is_orthogonal(d.coded, ModelOrder::interaction));
    const Eigen::MatrixXd X = model_matrix(model_terms(k, ModelOrder::quadratic), d.coded);
    EXPECT_EQ(Eigen::FullPivLU<Eigen::MatrixXd>(X).rank(), X.cols());
    // No run at a corner of the cube: at most three factors away from the centre at once.
    EXPECT_LE(d.coded.cwiseAbs().rowwise().sum().maxCoeff(), 3.0);
  }
  // Box and Behnken: the 4- and 7-factor designs are rotatable, the 3-factor one is not.
  EXPECT_LT(rotatability_spread(box_behnken(unit_factors(4), 3).coded), 1e-9);
  EXPECT_LT(rotatability_spread(box_behnken(unit_factors(7), 6).coded), 1e-9);
  EXPECT_GT(rotatability_spread(box_behnken(unit_factors(3), 3).coded), 0.01);
}

TEST(BoxBehnken, ThreeFactorDesignIsThePapersTable10) {
  const support::CsvTable table = support::read_csv(paper::paper_csv("table10_box_behnken_firmness.csv"));
  const std::vector<std::string> names{"bond_kn_N_m3", "bond_kt_N_m3", "bond_radius_mm"};
  const Design d = box_behnken({coding_from_range(names[0], 1e6, 4e6), coding_from_range(names[1], 1e6, 4e6),
                                coding_from_range(names[2], 11.0, 13.0)},
                               5);
  const Eigen::MatrixXd real = d.real();
  ASSERT_EQ(static_cast<std::size_t>(d.runs()), table.row_count());
  for (std::size_t r = 0; r < table.row_count(); ++r) {
    for (std::size_t f = 0; f < names.size(); ++f) {
      EXPECT_DOUBLE_EQ(real(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(f)), table.number(r, table.column(names[f])));
    }
  }
}

TEST(SteepestAscent, PathFollowsTheGradientAndThePapersTable9IsWithinOneAndAHalfDegreesOfIt) {
  // The first-order fit of Table 7 restricted to the three factors the paper kept (X5, X6, X9).
  const FitReport fit = paper::fit_table7();
  PolynomialSurface surface = fit.fit.surface();
  SteepestAscentOptions options;
  options.origin = -Eigen::VectorXd::Ones(5);
  options.origin(2) = options.origin(3) = 0.0;  // X7, X8 held at their centre (0.55 MPa)
  options.moves = {true, true, false, false, true};
  options.step = 0.5;
  options.points = 5;
  const Design path = steepest_ascent(fit.fit.data.factors, surface, options);
  ASSERT_EQ(path.runs(), 5);
  const Eigen::VectorXd step = (path.coded.row(1) - path.coded.row(0)).transpose();
  // The largest effect (X9) moves exactly one step; the others in proportion to their coefficients.
  EXPECT_NEAR(step(4), 0.5, 1e-12);
  EXPECT_NEAR(step(0) / step(4), fit.fit.coefficients(1) / fit.fit.coefficients(5), 1e-12);
  EXPECT_EQ(step(2), 0.0);
  for (Eigen::Index i = 2; i < 5; ++i) {
    EXPECT_LT((path.coded.row(i) - path.coded.row(i - 1) - step.transpose()).norm(), 1e-12);
  }
  // Table 9 moves X5, X6 and X9 in equal coded steps of 0.5 (1.5e6 N/m, 1.5e6 N/m, 1 mm).
  const Eigen::Vector3d ours(step(0), step(1), step(4));
  const Eigen::Vector3d paper(0.5, 0.5, 0.5);
  const double degrees = std::acos(ours.normalized().dot(paper.normalized())) * 180.0 / M_PI;
  EXPECT_LT(degrees, 1.5);  // 1.31 degrees
  EXPECT_GT(degrees, 0.1);  // close, not identical: the paper rounded the steps
}

TEST(RunOrder, RandomOrderIsAReproduciblePermutation) {
  Design a = box_behnken(unit_factors(3), 5);
  Design b = a;
  Design c = a;
  randomize_run_order(a, 42);
  randomize_run_order(b, 42);
  randomize_run_order(c, 43);
  EXPECT_EQ(a.run_order, b.run_order);
  EXPECT_NE(a.run_order, c.run_order);
  std::vector<int> sorted = a.run_order;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < static_cast<int>(sorted.size()); ++i) EXPECT_EQ(sorted[static_cast<std::size_t>(i)], i);
}

}  // namespace
}  // namespace rollsim::calibration
