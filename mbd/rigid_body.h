#pragma once
// A rigid body as Bullet needs it: mass, centre of mass and inertia, and the collision shape, all given in
// the body's own shape frame (the frame its geometry was built in, e.g. a roller's axis along local z).
// Bullet integrates a body in its centre-of-mass frame with a diagonal inertia; body_frame() finds that
// frame and how the shape sits in it.
#include <string>
#include <vector>

#include "mbd/types.h"

namespace rollsim::mbd {

// What Bullet collides, in the shape frame. Only rigid contacts Bullet itself handles (a rigid ground
// plane) use it: soil contacts go through the DEM with the exact shape. Against a plane any body acts
// as its convex hull, which is why a hull is enough for ribbed or lugged rollers and imported meshes.
struct CollisionShape {
  enum class Kind { none, cylinder, convex_hull } kind = Kind::none;
  double radius_m = 0.0;        // cylinder: about the shape frame's z, centred on its origin
  double length_m = 0.0;
  std::vector<Vec3> points_m;   // convex hull: points in the shape frame (a mesh's vertices)
  // Bullet's collision margin. A cylinder keeps it inside its dimensions; a hull is grown by it, so a
  // mesh inscribed within a chord tolerance t of the true surface, grown by t, is as near as it gets.
  double margin_m = 0.0;
};

struct RigidBodySpec {
  std::string name;
  double mass_kg = 0.0;
  Vec3 centre_of_mass_m = Vec3::Zero();  // shape frame
  Mat3 inertia_kg_m2 = Mat3::Zero();     // about the centre of mass, shape axes, I = int rho (r.r 1 - r r^T) dV
  CollisionShape collision;
  double friction = 0.5;                 // Coulomb friction of Bullet's rigid contacts
};

// The frame Bullet integrates the body in: origin at the centre of mass, axes along principal axes of
// inertia. When the inertia is already diagonal in the shape axes (to 1e-12 of its largest entry: every
// parametric roller) the shape axes are kept, so a roller's spin axis stays the body's z.
struct BodyFrame {
  Pose shape_in_body;                    // the shape frame expressed in the body frame
  Vec3 principal_moments = Vec3::Zero(); // kg m^2, about the body axes
};

// Throws std::invalid_argument for a non-positive or non-finite mass, an inertia that is not symmetric
// positive definite, or a collision shape with bad dimensions.
void validate(const RigidBodySpec& body);
BodyFrame body_frame(const RigidBodySpec& body);

// Inertia of a solid box of the given full edge lengths about its centre, box axes.
Mat3 solid_box_inertia(double mass_kg, const Vec3& size_m);
// The body made of two lumps (parallel-axis theorem); centres and inertias in one common frame.
void add_point_mass(RigidBodySpec& body, double mass_kg, const Vec3& position_m);

}  // namespace rollsim::mbd
