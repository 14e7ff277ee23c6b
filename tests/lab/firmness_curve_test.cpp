// Firmness P = F / (pi r^2) against depth from first contact, on synthetic penetrometer records.
#include "lab/firmness_curve.h"
#include "lab/penetrometer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace rollsim::lab {
namespace {

// A synthetic push: the needle at 0.01 m/s sampled every 1 ms from z = 0.10 m over `samples` + 1 samples, soil from
// z = 0.09 m resisting with F = 2000 N/m x depth.
struct LinearRecord {
  std::vector<double> z, f;
  explicit LinearRecord(int samples) {
    for (int k = 0; k <= samples; ++k) {
      const double tip = 0.10 - 0.01 * 1e-3 * k;
      z.push_back(tip);
      f.push_back(tip < 0.09 ? 2000.0 * (0.09 - tip) : 0.0);
    }
  }
};

TEST(FirmnessCurve, LinearForceGivesItsFirmnessAtEachDepth) {
  const LinearRecord record(3000);
  const auto& [z, f] = record;
  const FirmnessCurve c = firmness_curve(z, f, 0.006);
  const double area = std::numbers::pi * 0.006 * 0.006;
  EXPECT_NEAR(c.contact_z_m, 0.09, 1.01e-5);  // within one sample of the true surface
  for (double d : {0.005, 0.01, 0.02}) EXPECT_NEAR(c.firmness_at_Pa(d), 2000.0 * d / area, 2000.0 * 1e-5 / area);
  EXPECT_TRUE(std::isnan(c.firmness_at_Pa(0.05)));  // deeper than it went (20 mm)
  EXPECT_NEAR(c.depth_m.back(), 0.02, 1.01e-5);
}

// The same record read from the surface and from the needle's start: the curve moves by the datum's offset; and
// with S the cone's wetted section (paper Eq. 2), firmness is F / (pi (d tan a)^2) until the cone is in.
TEST(FirmnessCurve, OtherDatumsShiftTheCurveAndTheWettedSectionFollowsTheCone) {
  const LinearRecord record(4000);
  const auto& [z, f] = record;
  const double area = std::numbers::pi * 0.006 * 0.006;
  // a surface 2 mm above where the tip met soil (the tip slipped past the top sphere): 2 mm more depth
  const FirmnessCurve surface = firmness_curve_from_datum(z, f, 0.092, 0.006);
  EXPECT_EQ(surface.contact_z_m, 0.092);
  EXPECT_NEAR(surface.firmness_at_Pa(0.012), 2000.0 * 0.010 / area, 1e-9 / area);
  EXPECT_NEAR(surface.firmness_at_Pa(0.001), 0.0, 1e-12);  // above the soil: no force
  // travel from the start at 0.10 m
  const FirmnessCurve travel = firmness_curve_from_datum(z, f, 0.10, 0.006);
  EXPECT_NEAR(travel.firmness_at_Pa(0.030), 2000.0 * 0.020 / area, 1e-9 / area);
  EXPECT_THROW(firmness_curve_from_datum(z, std::vector<double>{0}, 0.1), std::invalid_argument);

  const FirmnessCurve full = firmness_curve(z, f, 0.006);
  const FirmnessCurve wetted = wetted_section_curve(full, 0.006, 15.0);
  const double tan15 = std::tan(15.0 * std::numbers::pi / 180.0);  // the cone is in from 6 mm / tan 15 deg = 22.4 mm
  for (const double d : {0.005, 0.01, 0.02}) {
    const double section = std::numbers::pi * std::pow(d * tan15, 2);
    EXPECT_NEAR(wetted.firmness_at_Pa(d) / (2000.0 * d / section), 1.0, 2e-3) << d;
  }
  EXPECT_NEAR(wetted.firmness_at_Pa(0.03), full.firmness_at_Pa(0.03), 1e-9);  // the cone is in: S = pi r^2
  EXPECT_NEAR(wetted_section_m2(0.03, 0.006, 15.0), std::numbers::pi * 0.006 * 0.006, 1e-15);
  EXPECT_EQ(wetted_section_m2(-0.001, 0.006, 15.0), 0.0);  // above first contact
  EXPECT_THROW(wetted_section_curve(full, 0.006, 90.0), std::invalid_argument);
}

// The hand instrument's depth is the cone base's (0 when the base is flush with the surface): its datum lies one
// cone length, r / tan(half angle) = 22.392 mm for the paper's 6 mm, 30 degree needle, below the surface, so on a
// linear record its reading at d is the surface reading at d + 22.392 mm, with every sample before it left out.
TEST(FirmnessCurve, TheConeBaseDatumIsOneConeLengthBelowTheSurface) {
  PenetrometerSettings needle;  // the paper's: 6 mm, 15 degree half angle
  EXPECT_NEAR(needle.cone_length_m(), 0.022392304845, 1e-12);
  const LinearRecord record(8000);
  const auto& [z, f] = record;
  const double area = std::numbers::pi * 0.006 * 0.006;
  const FirmnessCurve base = firmness_curve_from_datum(z, f, 0.09 - needle.cone_length_m(), 0.006);
  const FirmnessCurve surface = firmness_curve_from_datum(z, f, 0.09, 0.006);
  for (const double d : {0.005, 0.01, 0.03}) {
    EXPECT_NEAR(base.firmness_at_Pa(d), 2000.0 * (d + needle.cone_length_m()) / area, 2000.0 * 1e-5 / area) << d;
    EXPECT_NEAR(base.firmness_at_Pa(d), surface.firmness_at_Pa(d + needle.cone_length_m()), 2000.0 * 1e-5 / area) << d;
  }
  EXPECT_GE(base.depth_m.front(), 0.0);  // no sample from before the base reached the surface
  EXPECT_GT(base.firmness_at_Pa(0.0), 0.8 * 2000.0 * needle.cone_length_m() / area);  // the cone is in at 0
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
