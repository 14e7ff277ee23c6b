#pragma once
// Reordering structure-of-arrays data: every array of a set (the particles', the bonds') gathered by one order, so
// that the arrays stay parallel. The particles follow the neighbour search's cell order (Particles::permute), the
// bonds their ends (BondList::reorder).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace rollsim::dem {

// a <- a[order[0]], a[order[1]], ...: order may be shorter than a (entries dropped); scratch is reused between the
// arrays of a set of one element type.
template <class T>
void gather_in_order(std::vector<T>& a, const std::vector<std::int32_t>& order, std::vector<T>& scratch) {
  scratch.resize(order.size());
  for (size_t k = 0; k < order.size(); ++k) scratch[k] = a[static_cast<size_t>(order[k])];
  a.swap(scratch);
}

}  // namespace rollsim::dem
