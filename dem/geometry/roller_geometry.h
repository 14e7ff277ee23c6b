#pragma once
// A roller built from its RollerSpec: the same body as an analytic DEM wall (when it has no ribs or
// lugs), as a closed triangle mesh (always: the Bullet collision shape, and the DEM wall of a ribbed or
// lugged roller) and as mass properties for the rigid-body side.
#include <optional>

#include "dem/geometry/mass_properties.h"
#include "dem/geometry/roller_spec.h"
#include "dem/geometry/shape.h"

namespace rollsim::dem::geometry {

struct RollerGeometry {
  std::optional<Shape> analytic;  // Cylinder::solid or Frustum::solid; empty with ribs or lugs
  TriangleMesh surface;           // closed outer surface (chords inside the true surface by <= tolerance)
  MassProperties mass;            // of the real body: a hollow drum's cavity is taken out

  // The wall the DEM should use: the analytic shape when there is one, else the mesh.
  Shape wall_shape() const { return analytic ? *analytic : Shape(surface); }
};

// Throws RollerSpecError for an invalid spec and std::invalid_argument for a non-positive density.
// The mass uses closed forms for the plain body (so it does not depend on the chord tolerance) plus the
// ribs or lugs measured on the mesh (the mesh with them minus the same mesh without them).
RollerGeometry build_roller(const RollerSpec& spec, double density_kg_per_m3);

// Mass properties of the spec's plain body (no ribs or lugs), cavity included, in closed form.
MassProperties plain_roller_mass_properties(const RollerSpec& spec, double density_kg_per_m3);

// A hollow drum's cavity as a solid frustum in the roller's frame (empty for a solid roller): its lateral
// surface lies wall_thickness_m inside the outer one, measured along the normal, and its flat ends the same
// distance inside the end faces; in a cone it closes in its own apex.
std::optional<Frustum> roller_cavity(const RollerSpec& spec);

}  // namespace rollsim::dem::geometry
