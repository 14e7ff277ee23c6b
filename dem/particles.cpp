#include "dem/particles.h"

namespace rollsim::dem {

namespace {
template <class T>
void permute_array(std::vector<T>& a, const std::vector<ParticleIndex>& order, std::vector<T>& scratch) {
  scratch.resize(order.size());  // shorter than a when particles were removed
  for (size_t k = 0; k < order.size(); ++k) scratch[k] = a[static_cast<size_t>(order[k])];
  a.swap(scratch);
}
}  // namespace

void Particles::permute(const std::vector<ParticleIndex>& order) {
  std::vector<Vec3> sv;
  std::vector<double> sd;
  std::vector<std::int32_t> si;
  std::vector<ParticleId> sl;
  permute_array(position, order, sv);
  permute_array(velocity, order, sv);
  permute_array(angular_velocity, order, sv);
  permute_array(force, order, sv);
  permute_array(torque, order, sv);
  permute_array(radius, order, sd);
  permute_array(mass, order, sd);
  permute_array(inv_mass, order, sd);
  permute_array(inv_inertia, order, sd);
  permute_array(material, order, si);
  permute_array(id, order, sl);
  permute_array(body, order, si);
  permute_array(clump, order, si);
}

void Particles::reserve(size_t n) {
  position.reserve(n);
  velocity.reserve(n);
  angular_velocity.reserve(n);
  force.reserve(n);
  torque.reserve(n);
  radius.reserve(n);
  mass.reserve(n);
  inv_mass.reserve(n);
  inv_inertia.reserve(n);
  material.reserve(n);
  id.reserve(n);
  body.reserve(n);
  clump.reserve(n);
}

}  // namespace rollsim::dem
