#pragma once
// Checked normalisation for shape constructors: a zero or non-finite direction is a set-up error.
#include <string_view>

#include "dem/types.h"

namespace rollsim::dem::geometry {

// v / |v|; throws std::invalid_argument naming `what` when |v| is zero or not finite.
Vec3 unit_vector(const Vec3& v, std::string_view what);

}  // namespace rollsim::dem::geometry
