#include "dem/particles.h"

#include "dem/reorder.h"

namespace rollsim::dem {

void Particles::permute(const std::vector<ParticleIndex>& order) {  // shorter than the arrays: particles removed
  gather_all_in_order(*this, order);
}

std::optional<Vec3> free_mass_mean(const Particles& p, const std::vector<Vec3>& field) {
  double mass = 0.0;
  Vec3 sum = Vec3::Zero();
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.inv_mass[i] == 0.0) continue;
    mass += p.mass[i];
    sum += p.mass[i] * field[i];
  }
  if (!(mass > 0.0)) return std::nullopt;
  return Vec3(sum / mass);
}

void Particles::reserve(size_t n) {
  for_each_array([n](auto& a) { a.reserve(n); });
}

}  // namespace rollsim::dem
