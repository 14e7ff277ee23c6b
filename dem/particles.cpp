#include "dem/particles.h"

#include "dem/reorder.h"

namespace rollsim::dem {

void Particles::permute(const std::vector<ParticleIndex>& order) {  // shorter than the arrays: particles removed
  gather_all_in_order(*this, order);
}

void Particles::reserve(size_t n) {
  for_each_array([n](auto& a) { a.reserve(n); });
}

}  // namespace rollsim::dem
