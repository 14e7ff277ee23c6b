#include "dem/model.h"

#include <stdexcept>

namespace rollsim::dem {

int Model::material_index(const std::string& name) const {
  for (size_t i = 0; i < materials.size(); ++i)
    if (materials[i].name == name) return static_cast<int>(i);
  return -1;
}

void Model::finalize() {
  if (materials.empty()) throw std::invalid_argument("model: no materials");
  for (const auto& m : materials) {
    if (!(m.density_kg_m3 > 0)) throw std::invalid_argument("material '" + m.name + "': density must be > 0");
    if (!(m.shear_modulus_Pa > 0)) throw std::invalid_argument("material '" + m.name + "': shear modulus must be > 0");
    if (!(m.poisson_ratio > -1.0 && m.poisson_ratio < 0.5))
      throw std::invalid_argument("material '" + m.name + "': Poisson ratio must be in (-1, 0.5)");
  }
  if (interactions.material_count() != static_cast<int>(materials.size()))
    throw std::invalid_argument("model: interaction table size does not match the material count");
  validate(law);
  for (const auto& w : walls)
    if (w.material < 0 || w.material >= static_cast<int>(materials.size()))
      throw std::invalid_argument("wall '" + w.name + "': bad material index");
  if (!(time_step_s > 0)) throw std::invalid_argument("model: time step must be > 0");
  if ((domain_hi.array() <= domain_lo.array()).any()) throw std::invalid_argument("model: empty domain");
  pair_constants = interactions.derive(materials);
}

}  // namespace rollsim::dem
