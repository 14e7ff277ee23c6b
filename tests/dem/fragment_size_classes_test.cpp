// The soil sorted into Table 1's size classes: a bonded piece of n spheres is a clod of cbrt(n / phi) sphere
// diameters, a loose sphere its own diameter, and the mass shares sum to one.
#include "dem/beds/fragment_size_classes.h"

#include <gtest/gtest.h>

using namespace rollsim::dem;

TEST(FragmentSizeClasses, PiecesByTheirEquivalentDiameter) {
  Particles p;
  // body 0: a chain of 20 bonded 10 mm spheres (cbrt(20 / 0.56) = 3.29 diameters: 32.9 mm, the 30-69 class)
  BondList bonds;
  for (int k = 0; k < 20; ++k) p.add(k, Vec3(0.01 * k, 0, 0), 0.005, 2680.0, 0, 0);
  for (int k = 0; k + 1 < 20; ++k) bonds.add(k, k + 1);
  // body 1: two spheres whose bond broke (two pieces of one sphere: fines), and two loose spheres
  p.add(20, Vec3(0, 0.1, 0), 0.005, 2680.0, 0, 1);
  p.add(21, Vec3(0.01, 0.1, 0), 0.005, 2680.0, 0, 1);
  p.add(22, Vec3(0, 0.2, 0), 0.005, 2680.0, 0);
  p.add(23, Vec3(0, 0.3, 0), 0.005, 2680.0, 0);
  // body 2: 3 spheres bonded (cbrt(3 / 0.56) = 1.75 diameters: 17.5 mm, 10-29)
  for (int k = 0; k < 3; ++k) p.add(24 + k, Vec3(0.01 * k, 0.4, 0), 0.005, 2680.0, 0, 2);
  bonds.add(24, 25);
  bonds.add(25, 26);
  bonds.index(p.size());
  const FragmentSizeClasses f = fragment_size_classes(p, bonds);
  EXPECT_EQ(f.bonds, 21);
  EXPECT_EQ(f.count[0], 4);  // two broken halves, two loose spheres
  EXPECT_EQ(f.count[1], 1);
  EXPECT_EQ(f.count[2], 1);
  EXPECT_EQ(f.count[3], 0);
  EXPECT_EQ(f.count[4], 0);
  EXPECT_NEAR(f.mass_fraction[0], 4.0 / 27.0, 1e-12);
  EXPECT_NEAR(f.mass_fraction[1], 3.0 / 27.0, 1e-12);
  EXPECT_NEAR(f.mass_fraction[2], 20.0 / 27.0, 1e-12);
}
