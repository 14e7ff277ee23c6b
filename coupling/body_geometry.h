#pragma once
// One shape, two solvers: a body's geometry (dem/geometry) becomes both the DEM wall the particles touch
// and the rigid body Bullet integrates (mass properties and collision shape), so the two cannot disagree.
#include <string>

#include "dem/geometry/roller_geometry.h"
#include "dem/geometry/shape.h"
#include "mbd/rigid_body.h"

namespace rollsim::coupling {

// A body as both solvers see it, in its shape frame.
struct BodyGeometry {
  dem::geometry::Shape wall_shape;  // the DEM wall: analytic when the body has one, else the mesh
  dem::geometry::TriangleMesh mesh; // the closed surface (lowest point, output)
  mbd::RigidBodySpec rigid;         // mass properties from the geometry; Bullet's collision shape
  double max_radius_m = 0.0;        // largest distance of the surface from the shape frame's z axis
};

// A parametric roller. Bullet collides it as an exact btCylinderShapeZ when it is a plain cylinder, else
// as the convex hull of its mesh grown by the chord tolerance (the mesh is inscribed within it), which is
// exact against a plane for any roller, ribbed or lugged. Mass properties are build_roller's closed forms.
BodyGeometry roller_body(const std::string& name, const dem::geometry::RollerSpec& spec, double density_kg_m3,
                         double bullet_friction = 0.5);

// Any closed triangle mesh (an imported part): mass properties by the divergence theorem, the mesh as the
// DEM wall, its convex hull for Bullet. Throws std::invalid_argument for an open mesh.
BodyGeometry mesh_body(const std::string& name, const dem::geometry::TriangleMesh& mesh, double density_kg_m3,
                       double bullet_friction = 0.5);

}  // namespace rollsim::coupling
