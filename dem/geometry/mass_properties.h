#pragma once
// Mass, centre of mass and inertia of uniform-density bodies, for the rigid-body side (Bullet) and for
// the wrench the DEM hands it. Inertia tensors use the positive-definite convention
// I = integral rho ((r.r) 1 - r r^T) dV, about the centre of mass, in the shape's local axes.
#include "dem/geometry/triangle_mesh.h"

namespace rollsim::dem::geometry {

struct MassProperties {
  double volume_m3 = 0.0;
  double mass_kg = 0.0;
  Vec3 centre_of_mass_m = Vec3::Zero();   // local frame
  Mat3 inertia_kg_m2 = Mat3::Zero();      // about the centre of mass, local axes

  // Principal moments (ascending, kg m^2) and the axes as columns of a rotation matrix.
  Vec3 principal_moments() const;
  Mat3 principal_axes() const;
};

// A closed, consistently oriented triangle mesh (the divergence theorem over signed tetrahedra, after
// Eberly, "Polyhedral Mass Properties (Revisited)", 2002). An inward-facing mesh (negative volume) is
// taken as the same body. Throws std::invalid_argument if the mesh is not closed or density <= 0.
MassProperties mesh_mass_properties(const TriangleMesh& mesh, double density_kg_per_m3);

// Closed forms, axis along local z.
// Solid cylinder centred on the origin, z in [-length/2, length/2].
MassProperties solid_cylinder_mass_properties(double radius_m, double length_m, double density_kg_per_m3);
// Tube (open-ended hollow cylinder) centred on the origin.
MassProperties hollow_cylinder_mass_properties(double outer_radius_m, double inner_radius_m, double length_m,
                                               double density_kg_per_m3);
// Solid frustum (or cone when a radius is zero): radius r0 at z0, r1 at z1.
MassProperties solid_frustum_mass_properties(double r0_m, double z0_m, double r1_m, double z1_m,
                                             double density_kg_per_m3);

// The body made of a and b (parallel-axis theorem), and a with the part removed (a cavity, a bore).
MassProperties combine(const MassProperties& a, const MassProperties& b);
MassProperties remove(const MassProperties& whole, const MassProperties& part);

}  // namespace rollsim::dem::geometry
