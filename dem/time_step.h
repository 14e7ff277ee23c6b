#pragma once
// Choosing and checking the time step. Explicit DEM is stable only while dt resolves the stiffest
// contact: the Rayleigh time of the smallest, softest particle sets the bound.
#include <string>

#include "dem/model.h"
#include "dem/particles.h"

namespace rollsim::dem {

struct TimeStepLimits {
  double rayleigh_time_s = 0.0;     // smallest Rayleigh time over the particles present
  double recommended_s = 0.0;       // safety_fraction * rayleigh_time
  double stable_bound_s = 0.0;      // max_fraction * rayleigh_time: above it, refused unless overridden
  std::string limiting_material;    // name of the material that sets the bound
  double limiting_radius_m = 0.0;
};

// safety_fraction: default choice (0.2 T_R); max_fraction: the refusal bound (0.4 T_R, the top of the
// 10-40 % range commonly used in explicit DEM).
TimeStepLimits time_step_limits(const Model& model, const Particles& particles, double safety_fraction = 0.2,
                                double max_fraction = 0.4);

}  // namespace rollsim::dem
