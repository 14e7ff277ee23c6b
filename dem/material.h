#pragma once
// Intrinsic properties of one material (EDEM's "material" card): per material, never per pair.
#include <string>

namespace rollsim::dem {

struct Material {
  std::string name;
  double density_kg_m3 = 0.0;
  double shear_modulus_Pa = 0.0;
  double poisson_ratio = 0.0;

  // E = 2 G (1 + nu)
  double youngs_modulus_Pa() const { return 2.0 * shear_modulus_Pa * (1.0 + poisson_ratio); }
};

}  // namespace rollsim::dem
