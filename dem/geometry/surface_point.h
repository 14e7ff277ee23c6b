#pragma once
// The result of a closest-point query against a wall shape: one contact candidate per surface feature.
// Every shape answers in its own local frame; the solver maps particle centres into it and the results back.
#include <cstdint>

#include "dem/types.h"

namespace rollsim::dem::geometry {

// Which part of a feature the closest point lies on. A contact on an edge or vertex shared by several
// faces is reported once, by the face with the lowest feature id (docs/geometry.md, "dedupe rule").
enum class SurfaceRegion : std::uint8_t { face, edge, vertex };

struct SurfacePoint {
  Vec3 point;              // m, closest point on the surface, local frame
  Vec3 normal;             // unit, local frame; centre = point + distance * normal
  double distance;         // m; signed for one-sided bodies (negative: centre behind the surface / inside
                           // the solid), >= 0 for thin sheets and shells
  std::int32_t feature;    // stable id of the owning face / triangle, the key of the contact history
  SurfaceRegion region;    // face interior, edge (rim) or vertex (corner, apex) of that feature
};

}  // namespace rollsim::dem::geometry
