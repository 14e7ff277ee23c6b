#pragma once
// Reordering structure-of-arrays data: every array of a set (the particles', the bonds') gathered by one order, so
// that the arrays stay parallel. The particles follow the neighbour search's cell order (Particles::permute), the
// bonds their ends (BondList::reorder).
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <type_traits>
#include <vector>

#include "dem/types.h"

namespace rollsim::dem {

// a <- a[order[0]], a[order[1]], ...: order may be shorter than a (entries dropped); scratch is reused between the
// arrays of a set of one element type.
template <class T>
void gather_in_order(std::vector<T>& a, const std::vector<std::int32_t>& order, std::vector<T>& scratch) {
  scratch.resize(order.size());
  for (size_t k = 0; k < order.size(); ++k) scratch[k] = a[static_cast<size_t>(order[k])];
  a.swap(scratch);
}

// Every array of `set` (what its for_each_array visits) gathered by order, through one scratch buffer per element
// type handed from array to array, so that the arrays of one set are listed once, in the set.
template <class Set>
void gather_all_in_order(Set& set, const std::vector<std::int32_t>& order) {
  std::tuple<std::vector<Vec3>, std::vector<double>, std::vector<std::int32_t>, std::vector<std::int64_t>,
             std::vector<std::uint8_t>>
      scratch;
  set.for_each_array([&](auto& a) {
    using T = typename std::remove_reference_t<decltype(a)>::value_type;
    gather_in_order(a, order, std::get<std::vector<T>>(scratch));
  });
}

}  // namespace rollsim::dem
