#pragma once
// Energy bookkeeping of a DEM state: kinetic (translation, rotation), gravitational potential and the
// elastic energy stored in Hertz contacts and tangential springs. Used for energy-drift checks and
// kinetic-energy stopping criteria.
#include "dem/model.h"
#include "dem/state.h"

namespace rollsim::dem {

struct EnergyBreakdown {
  double translational_J = 0;
  double rotational_J = 0;
  double gravitational_J = 0;  // -m g . x, zero at the origin
  double normal_elastic_J = 0;
  double tangential_elastic_J = 0;
  double kinetic_J() const { return translational_J + rotational_J; }
  double total_J() const {
    return translational_J + rotational_J + gravitational_J + normal_elastic_J + tangential_elastic_J;
  }
};

EnergyBreakdown compute_energy(const Model& model, const State& state);

}  // namespace rollsim::dem
