#include "dem/particles.h"

#include "dem/reorder.h"

namespace rollsim::dem {

void Particles::permute(const std::vector<ParticleIndex>& order) {  // shorter than the arrays: particles removed
  std::vector<Vec3> sv;
  std::vector<double> sd;
  std::vector<std::int32_t> si;
  std::vector<ParticleId> sl;
  gather_in_order(position, order, sv);
  gather_in_order(velocity, order, sv);
  gather_in_order(angular_velocity, order, sv);
  gather_in_order(force, order, sv);
  gather_in_order(torque, order, sv);
  gather_in_order(radius, order, sd);
  gather_in_order(mass, order, sd);
  gather_in_order(inv_mass, order, sd);
  gather_in_order(inv_inertia, order, sd);
  gather_in_order(material, order, si);
  gather_in_order(id, order, sl);
  gather_in_order(body, order, si);
  gather_in_order(clump, order, si);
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
