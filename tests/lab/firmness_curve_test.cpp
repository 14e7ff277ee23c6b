// Firmness P = F / (pi r^2) against depth from first contact, on synthetic penetrometer records.
#include "lab/firmness_curve.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace rollsim::lab {
namespace {

TEST(FirmnessCurve, LinearForceGivesItsFirmnessAtEachDepth) {
  // the needle at 0.01 m/s sampled every 1 ms from z = 0.10 m; soil from z = 0.09 m resisting with
  // F = 2000 N/m x depth
  std::vector<double> z, f;
  for (int k = 0; k <= 3000; ++k) {
    const double tip = 0.10 - 0.01 * 1e-3 * k;
    z.push_back(tip);
    f.push_back(tip < 0.09 ? 2000.0 * (0.09 - tip) : 0.0);
  }
  const FirmnessCurve c = firmness_curve(z, f, 0.006);
  const double area = std::numbers::pi * 0.006 * 0.006;
  EXPECT_NEAR(c.contact_z_m, 0.09, 1.01e-5);  // within one sample of the true surface
  for (double d : {0.005, 0.01, 0.02}) EXPECT_NEAR(c.firmness_at_Pa(d), 2000.0 * d / area, 2000.0 * 1e-5 / area);
  EXPECT_TRUE(std::isnan(c.firmness_at_Pa(0.05)));  // deeper than it went (20 mm)
  EXPECT_NEAR(c.depth_m.back(), 0.02, 1.01e-5);
}

TEST(FirmnessCurve, NoContactGivesAnEmptyCurve) {
  const std::vector<double> z{0.1, 0.09, 0.08}, f{0, 0, 0};
  const FirmnessCurve c = firmness_curve(z, f);
  EXPECT_TRUE(c.depth_m.empty());
  EXPECT_TRUE(std::isnan(c.firmness_at_Pa(0.0)));
  EXPECT_THROW(firmness_curve(z, std::vector<double>{0, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace rollsim::lab
