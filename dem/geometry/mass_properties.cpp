#include "dem/geometry/mass_properties.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rollsim::dem::geometry {

namespace {

void check_density(double density) {
  if (!(density > 0.0) || !std::isfinite(density)) throw std::invalid_argument("density must be positive and finite");
}

// Inertia of a point mass m at offset r (from the reference point): the parallel-axis term.
Mat3 point_inertia(double m, const Vec3& r) { return m * (r.squaredNorm() * Mat3::Identity() - r * r.transpose()); }

// Eberly's per-coordinate subexpressions of the face integrals.
struct Sub {
  double f1, f2, f3, g0, g1, g2;
};
Sub subexpressions(double w0, double w1, double w2) {
  const double temp0 = w0 + w1, temp1 = w0 * w0, temp2 = temp1 + w1 * temp0;
  Sub s;
  s.f1 = temp0 + w2;
  s.f2 = temp2 + w2 * s.f1;
  s.f3 = w0 * temp1 + w1 * temp2 + w2 * s.f2;
  s.g0 = s.f2 + w0 * (s.f1 + w0);
  s.g1 = s.f2 + w1 * (s.f1 + w1);
  s.g2 = s.f2 + w2 * (s.f1 + w2);
  return s;
}

// Body of revolution about z from its integrals int r^2 dz, int z r^2 dz, int z^2 r^2 dz, int r^4 dz
// (z measured from `z_ref`).
MassProperties revolved(double i_r2, double i_zr2, double i_z2r2, double i_r4, double z_ref, double density) {
  const double pi = std::numbers::pi;
  MassProperties m;
  m.volume_m3 = pi * i_r2;
  m.mass_kg = density * m.volume_m3;
  const double zc = i_zr2 / i_r2;  // from z_ref
  m.centre_of_mass_m = Vec3(0, 0, z_ref + zc);
  const double izz = density * pi * 0.5 * i_r4;
  const double ixx = density * pi * (0.25 * i_r4 + i_z2r2) - m.mass_kg * zc * zc;
  m.inertia_kg_m2 = Vec3(ixx, ixx, izz).asDiagonal();
  return m;
}

}  // namespace

Vec3 MassProperties::principal_moments() const {
  return Eigen::SelfAdjointEigenSolver<Mat3>(inertia_kg_m2).eigenvalues();
}

Mat3 MassProperties::principal_axes() const {
  Mat3 axes = Eigen::SelfAdjointEigenSolver<Mat3>(inertia_kg_m2).eigenvectors();
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
  return axes;
}

MassProperties mesh_mass_properties(const TriangleMesh& mesh, double density) {
  check_density(density);
  if (mesh.triangle_count() == 0 || !mesh.is_closed())
    throw std::invalid_argument("mass properties need a closed, consistently oriented mesh (" +
                                std::to_string(mesh.open_edge_count()) + " open, " +
                                std::to_string(mesh.non_manifold_edge_count()) + " non-manifold, " +
                                std::to_string(mesh.misoriented_edge_count()) + " misoriented edges)");
  // Integrate about the box centre: far from the origin the raw integrals would cancel badly.
  const Vec3 ref = 0.5 * (mesh.bounds().lower + mesh.bounds().upper);
  // 1, x, y, z, x^2, y^2, z^2, xy, yz, zx
  double in[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  for (const Triangle& t : mesh.triangles()) {
    const Vec3 p0 = mesh.vertices()[static_cast<std::size_t>(t[0])] - ref;
    const Vec3 p1 = mesh.vertices()[static_cast<std::size_t>(t[1])] - ref;
    const Vec3 p2 = mesh.vertices()[static_cast<std::size_t>(t[2])] - ref;
    const Vec3 d = (p1 - p0).cross(p2 - p0);
    const Sub x = subexpressions(p0.x(), p1.x(), p2.x());
    const Sub y = subexpressions(p0.y(), p1.y(), p2.y());
    const Sub z = subexpressions(p0.z(), p1.z(), p2.z());
    in[0] += d.x() * x.f1;
    in[1] += d.x() * x.f2;
    in[2] += d.y() * y.f2;
    in[3] += d.z() * z.f2;
    in[4] += d.x() * x.f3;
    in[5] += d.y() * y.f3;
    in[6] += d.z() * z.f3;
    in[7] += d.x() * (p0.y() * x.g0 + p1.y() * x.g1 + p2.y() * x.g2);
    in[8] += d.y() * (p0.z() * y.g0 + p1.z() * y.g1 + p2.z() * y.g2);
    in[9] += d.z() * (p0.x() * z.g0 + p1.x() * z.g1 + p2.x() * z.g2);
  }
  const double mult[10] = {1.0 / 6, 1.0 / 24, 1.0 / 24, 1.0 / 24, 1.0 / 60, 1.0 / 60, 1.0 / 60, 1.0 / 120, 1.0 / 120, 1.0 / 120};
  for (int i = 0; i < 10; ++i) in[i] *= mult[i];
  // An inward-facing mesh gives every integral with the opposite sign.
  if (in[0] < 0.0)
    for (double& v : in) v = -v;
  if (!(in[0] > 0.0)) throw std::invalid_argument("mass properties: the mesh encloses no volume");

  MassProperties m;
  m.volume_m3 = in[0];
  m.mass_kg = density * in[0];
  const Vec3 c(in[1] / in[0], in[2] / in[0], in[3] / in[0]);  // from ref
  m.centre_of_mass_m = ref + c;
  // Second moments about ref, then moved to the centre of mass.
  Mat3 about_ref;
  about_ref << in[5] + in[6], -in[7], -in[9],  //
      -in[7], in[4] + in[6], -in[8],           //
      -in[9], -in[8], in[4] + in[5];
  m.inertia_kg_m2 = density * about_ref - point_inertia(m.mass_kg, c);
  return m;
}

MassProperties solid_cylinder_mass_properties(double radius, double length, double density) {
  if (!(radius > 0.0) || !(length > 0.0)) throw std::invalid_argument("cylinder radius and length must be positive");
  return solid_frustum_mass_properties(radius, -0.5 * length, radius, 0.5 * length, density);
}

MassProperties hollow_cylinder_mass_properties(double outer, double inner, double length, double density) {
  if (!(inner >= 0.0) || !(outer > inner) || !(length > 0.0))
    throw std::invalid_argument("hollow cylinder needs 0 <= inner radius < outer radius and a positive length");
  check_density(density);
  MassProperties m;
  m.volume_m3 = std::numbers::pi * (outer * outer - inner * inner) * length;
  m.mass_kg = density * m.volume_m3;
  const double r2 = outer * outer + inner * inner;
  const double ixx = m.mass_kg * (3.0 * r2 + length * length) / 12.0;
  m.inertia_kg_m2 = Vec3(ixx, ixx, 0.5 * m.mass_kg * r2).asDiagonal();
  return m;
}

MassProperties solid_frustum_mass_properties(double r0, double z0, double r1, double z1, double density) {
  if (!(r0 >= 0.0) || !(r1 >= 0.0) || !(r0 + r1 > 0.0) || !(z1 > z0))
    throw std::invalid_argument("frustum needs radii >= 0 (not both zero) and z1 > z0");
  check_density(density);
  // r(z) = r0 + k z with z from z0; integrals of the polynomial in closed form (no division by r1 - r0).
  const double h = z1 - z0, dr = r1 - r0;
  const double i_r2 = h * (r0 * r0 + r0 * dr + dr * dr / 3.0);
  const double i_zr2 = h * h * (r0 * r0 / 2.0 + 2.0 * r0 * dr / 3.0 + dr * dr / 4.0);
  const double i_z2r2 = h * h * h * (r0 * r0 / 3.0 + r0 * dr / 2.0 + dr * dr / 5.0);
  const double i_r4 = h * (r0 * r0 * r0 * r0 + r0 * r0 * r0 * r1 + r0 * r0 * r1 * r1 + r0 * r1 * r1 * r1 + r1 * r1 * r1 * r1) / 5.0;
  return revolved(i_r2, i_zr2, i_z2r2, i_r4, z0, density);
}

MassProperties combine(const MassProperties& a, const MassProperties& b) {
  MassProperties m;
  m.volume_m3 = a.volume_m3 + b.volume_m3;
  m.mass_kg = a.mass_kg + b.mass_kg;
  if (!(m.mass_kg > 0.0)) throw std::invalid_argument("combine: total mass must be positive");
  m.centre_of_mass_m = (a.mass_kg * a.centre_of_mass_m + b.mass_kg * b.centre_of_mass_m) / m.mass_kg;
  m.inertia_kg_m2 = a.inertia_kg_m2 + point_inertia(a.mass_kg, a.centre_of_mass_m - m.centre_of_mass_m) +
                    b.inertia_kg_m2 + point_inertia(b.mass_kg, b.centre_of_mass_m - m.centre_of_mass_m);
  return m;
}

MassProperties remove(const MassProperties& whole, const MassProperties& part) {
  MassProperties negative = part;
  negative.volume_m3 = -part.volume_m3;
  negative.mass_kg = -part.mass_kg;
  negative.inertia_kg_m2 = -part.inertia_kg_m2;
  if (!(whole.mass_kg > part.mass_kg)) throw std::invalid_argument("remove: the part is not smaller than the whole");
  return combine(whole, negative);
}

}  // namespace rollsim::dem::geometry
