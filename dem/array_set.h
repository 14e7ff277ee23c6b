#pragma once
// A set of parallel arrays that lists them once: the set (Particles, BondList) derives from ArraySet<Set> and
// defines `static void each_array(Self& set, F& f)` calling f on every array; for_each_array then visits them
// through a const or a non-const set alike (reserve, permute, reorder, memory_footprint).
namespace rollsim::dem {

template <class Set>
struct ArraySet {
  template <class F>
  void for_each_array(F&& f) {
    Set::each_array(static_cast<Set&>(*this), f);
  }
  template <class F>
  void for_each_array(F&& f) const {
    Set::each_array(static_cast<const Set&>(*this), f);
  }
};

}  // namespace rollsim::dem
