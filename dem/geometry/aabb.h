#pragma once
// Axis-aligned bounding box in a shape's local frame (m). Unbounded directions hold +-infinity.
#include <limits>

#include "dem/types.h"

namespace rollsim::dem::geometry {

struct Aabb {
  Vec3 lower = Vec3::Constant(std::numeric_limits<double>::infinity());   // m
  Vec3 upper = Vec3::Constant(-std::numeric_limits<double>::infinity());  // m

  bool empty() const { return (lower.array() > upper.array()).any(); }
  void extend(const Vec3& p) {
    lower = lower.cwiseMin(p);
    upper = upper.cwiseMax(p);
  }
  Aabb expanded(double margin_m) const {
    return {(lower.array() - margin_m).matrix(), (upper.array() + margin_m).matrix()};
  }
  bool contains(const Vec3& p) const { return (p.array() >= lower.array()).all() && (p.array() <= upper.array()).all(); }
  bool overlaps(const Aabb& o) const {
    return (lower.array() <= o.upper.array()).all() && (o.lower.array() <= upper.array()).all();
  }
};

}  // namespace rollsim::dem::geometry
