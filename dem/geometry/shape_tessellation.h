#pragma once
// The analytic shapes as triangle meshes: for Bullet collision shapes, for output and visualisation, and
// to check the analytic contact code against the mesh code. Curved surfaces are inscribed polygons
// whose chords stray at most chord_tolerance_m from the true surface.
#include "dem/geometry/box.h"
#include "dem/geometry/cylinder.h"
#include "dem/geometry/frustum.h"
#include "dem/geometry/rectangle_plate.h"
#include "dem/geometry/triangle_mesh.h"

namespace rollsim::dem::geometry {

// Enabled faces only, two triangles each, normals outwards; all six make a closed mesh.
TriangleMesh tessellate(const Box& box);
// Two triangles, normal along the plate's normal.
TriangleMesh tessellate(const RectanglePlate& plate);
// Lateral surface plus the end discs the shape has (a solid's mesh is closed; an open shell's is not).
TriangleMesh tessellate(const Cylinder& cylinder, double chord_tolerance_m);
TriangleMesh tessellate(const Frustum& frustum, double chord_tolerance_m);

}  // namespace rollsim::dem::geometry
