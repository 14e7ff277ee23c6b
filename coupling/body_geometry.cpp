#include "coupling/body_geometry.h"

#include <cmath>
#include <stdexcept>

#include "dem/geometry/mass_properties.h"

namespace rollsim::coupling {

namespace geo = dem::geometry;

namespace {

mbd::RigidBodySpec rigid_from(const std::string& name, const geo::MassProperties& mp, double friction) {
  mbd::RigidBodySpec b;
  b.name = name;
  b.mass_kg = mp.mass_kg;
  b.centre_of_mass_m = mp.centre_of_mass_m;
  b.inertia_kg_m2 = mp.inertia_kg_m2;
  b.friction = friction;
  return b;
}

mbd::CollisionShape hull_of(const geo::TriangleMesh& mesh, double margin_m) {
  mbd::CollisionShape c;
  c.kind = mbd::CollisionShape::Kind::convex_hull;
  c.points_m = mesh.vertices();
  c.margin_m = margin_m;
  return c;
}

double max_axis_distance(const geo::TriangleMesh& mesh) {
  double r = 0.0;
  for (const auto& v : mesh.vertices()) r = std::max(r, std::hypot(v.x(), v.y()));
  return r;
}

}  // namespace

BodyGeometry roller_body(const std::string& name, const geo::RollerSpec& spec, double density_kg_m3,
                         double bullet_friction) {
  const geo::RollerGeometry g = geo::build_roller(spec, density_kg_m3);
  BodyGeometry out{g.wall_shape(), g.surface, rigid_from(name, g.mass, bullet_friction), spec.radius_m};
  const bool plain_cylinder = spec.kind == geo::RollerKind::cylinder && spec.ribs.count == 0 && spec.lugs.count_around == 0;
  if (plain_cylinder) {
    out.rigid.collision.kind = mbd::CollisionShape::Kind::cylinder;
    out.rigid.collision.radius_m = spec.radius_m;
    out.rigid.collision.length_m = geo::roller_length_m(spec);
    out.rigid.collision.margin_m = std::min(1e-3, 0.25 * spec.radius_m);  // inside the cylinder's dimensions
  } else {
    out.rigid.collision = hull_of(g.surface, spec.chord_tolerance_m);
  }
  out.max_radius_m = std::max(spec.radius_m, max_axis_distance(g.surface));
  return out;
}

BodyGeometry mesh_body(const std::string& name, const geo::TriangleMesh& mesh, double density_kg_m3,
                       double bullet_friction) {
  if (!mesh.is_closed()) throw std::invalid_argument("body '" + name + "': the mesh is not closed, so it has no mass");
  const geo::MassProperties mp = geo::mesh_mass_properties(mesh, density_kg_m3);
  BodyGeometry out{geo::Shape(mesh), mesh, rigid_from(name, mp, bullet_friction), max_axis_distance(mesh)};
  out.rigid.collision = hull_of(mesh, 0.0);
  return out;
}

}  // namespace rollsim::coupling
