#include "dem/geometry/box.h"

#include <stdexcept>

namespace rollsim::dem::geometry {

Box::Box(const Vec3& half_extents_m, std::array<bool, 6> enabled) : half_extents(half_extents_m), face_enabled(enabled) {
  if (!half_extents.allFinite() || (half_extents.array() <= 0.0).any())
    throw std::invalid_argument("Box half extents must be positive and finite");
  if (std::none_of(enabled.begin(), enabled.end(), [](bool e) { return e; }))
    throw std::invalid_argument("Box needs at least one enabled face");
}

Box Box::open_top(const Vec3& half_extents_m) { return Box(half_extents_m, {true, true, true, true, true, false}); }

Aabb bounding_box(const Box& box) { return {-box.half_extents, box.half_extents}; }

double bounding_radius(const Box& box) { return box.half_extents.norm(); }

}  // namespace rollsim::dem::geometry
