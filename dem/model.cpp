#include "dem/model.h"

#include <stdexcept>
#include <string>

#include "dem/contact/moisture.h"

namespace rollsim::dem {

int Model::material_index(const std::string& name) const {
  for (size_t i = 0; i < materials.size(); ++i)
    if (materials[i].name == name) return static_cast<int>(i);
  return -1;
}

// The candidate effects' parameters of one pair (the scene reader refuses the same values with file:line:key).
void Model::check_effects(int a, int b) const {
  const PairProperties& p = interactions.get(a, b);
  const std::string pair = "pair " + materials[static_cast<size_t>(a)].name + "-" + materials[static_cast<size_t>(b)].name;
  const EepaProperties& e = p.eepa;
  if (!(e.plasticity_ratio >= 0.0 && e.plasticity_ratio < 1.0))
    throw std::invalid_argument(pair + ": EEPA plasticity ratio must be in [0, 1)");
  if (!(e.exponent > 0.0) || !(e.adhesive_exponent > 0.0) || !(e.reference_overlap_fraction > 0.0))
    throw std::invalid_argument(pair + ": EEPA exponents and reference overlap fraction must be > 0");
  if (!(e.pull_off_force_N >= 0.0) || !(e.adhesive_stiffness_N_m_x >= 0.0))
    throw std::invalid_argument(pair + ": EEPA pull-off force and adhesive stiffness must be >= 0");
  if (p.moisture.enabled) {
    const MoistureProperties& w = p.moisture;
    const double fs = moisture_factor(w.water_content, w.reference_water_content, w.surface_energy_slope_per_pct,
                                      w.surface_energy_curvature_per_pct2);
    const double fb = moisture_factor(w.water_content, w.reference_water_content, w.bond_strength_slope_per_pct,
                                      w.bond_strength_curvature_per_pct2);
    if (!(fs >= 0.0) || !(fb >= 0.0))
      throw std::invalid_argument(pair + ": the moisture factors at the water content must be >= 0");
  }
  const BondProperties& bond = p.bond;
  if (!(bond.rate_strength_gain_per_decade >= 0.0) || !(bond.reference_strain_rate_1_s > 0.0))
    throw std::invalid_argument(pair + ": bond rate gain must be >= 0 and the reference strain rate > 0");
  if (!(bond.confinement_strength_ratio >= 0.0) || !(bond.confinement_bulk_density_kg_m3 >= 0.0))
    throw std::invalid_argument(pair + ": bond confinement ratio and bulk density must be >= 0");
  if (!(bond.break_plastic_displacement_m >= 0.0))
    throw std::invalid_argument(pair + ": a bond's plastic displacement at break must be >= 0");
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
  for (int a = 0; a < interactions.material_count(); ++a)
    for (int b = a; b < interactions.material_count(); ++b)
      if (interactions.has(a, b)) check_effects(a, b);
  pair_constants = interactions.derive(materials, law.normal);
}

}  // namespace rollsim::dem
