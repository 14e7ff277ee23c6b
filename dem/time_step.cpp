#include "dem/time_step.h"

#include <limits>

#include "dem/contact_kernels.h"

namespace rollsim::dem {

TimeStepLimits time_step_limits(const Model& model, const Particles& p, double safety_fraction, double max_fraction) {
  TimeStepLimits out;
  out.rayleigh_time_s = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < p.size(); ++i) {
    const Material& m = model.materials[static_cast<size_t>(p.material[i])];
    const double t = kernels::rayleigh_time(p.radius[i], m.density_kg_m3, m.shear_modulus_Pa, m.poisson_ratio);
    if (t < out.rayleigh_time_s) {
      out.rayleigh_time_s = t;
      out.limiting_material = m.name;
      out.limiting_radius_m = p.radius[i];
    }
  }
  out.recommended_s = safety_fraction * out.rayleigh_time_s;
  out.stable_bound_s = max_fraction * out.rayleigh_time_s;
  return out;
}

}  // namespace rollsim::dem
