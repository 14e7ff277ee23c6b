#include "mbd/rigid_body.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

namespace rollsim::mbd {

namespace {
[[noreturn]] void refuse(const RigidBodySpec& b, const std::string& what) {
  throw std::invalid_argument("body '" + b.name + "': " + what);
}
bool finite(const Vec3& v) { return v.allFinite(); }
}  // namespace

void validate(const RigidBodySpec& b) {
  if (!(b.mass_kg > 0) || !std::isfinite(b.mass_kg)) refuse(b, "mass must be > 0 and finite");
  if (!finite(b.centre_of_mass_m)) refuse(b, "centre of mass must be finite");
  const Mat3& I = b.inertia_kg_m2;
  if (!I.allFinite()) refuse(b, "inertia must be finite");
  const double scale = I.cwiseAbs().maxCoeff();
  if (!(scale > 0) || (I - I.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) refuse(b, "inertia must be symmetric");
  const Vec3 moments = Eigen::SelfAdjointEigenSolver<Mat3>(I, Eigen::EigenvaluesOnly).eigenvalues();
  if (!(moments.minCoeff() > 0)) refuse(b, "inertia must be positive definite");
  // principal moments of a real body obey the triangle inequality (I1 + I2 >= I3)
  if (moments(0) + moments(1) < moments(2) * (1 - 1e-9)) refuse(b, "inertia violates I1 + I2 >= I3: not a real body");
  if (!(b.friction >= 0)) refuse(b, "friction must be >= 0");
  const CollisionShape& c = b.collision;
  if (!(c.margin_m >= 0) || !std::isfinite(c.margin_m)) refuse(b, "collision margin must be >= 0");
  switch (c.kind) {
    case CollisionShape::Kind::none:
      break;
    case CollisionShape::Kind::cylinder:
      if (!(c.radius_m > 0) || !(c.length_m > 0) || !std::isfinite(c.radius_m) || !std::isfinite(c.length_m))
        refuse(b, "collision cylinder needs radius and length > 0");
      if (!(c.margin_m < c.radius_m) || !(2 * c.margin_m < c.length_m)) refuse(b, "collision margin larger than the cylinder");
      break;
    case CollisionShape::Kind::convex_hull:
      if (c.points_m.size() < 4) refuse(b, "collision hull needs at least 4 points");
      for (const auto& p : c.points_m)
        if (!finite(p)) refuse(b, "collision hull point is not finite");
      break;
  }
}

BodyFrame body_frame(const RigidBodySpec& b) {
  validate(b);
  const Mat3& I = b.inertia_kg_m2;
  const double scale = I.cwiseAbs().maxCoeff();
  Mat3 axes = Mat3::Identity();  // columns: body axes in the shape frame
  Vec3 moments = I.diagonal();
  const double off = std::max({std::abs(I(0, 1)), std::abs(I(0, 2)), std::abs(I(1, 2))});
  if (off > 1e-12 * scale) {
    Eigen::SelfAdjointEigenSolver<Mat3> eig(I);
    axes = eig.eigenvectors();
    moments = eig.eigenvalues();
    if (axes.determinant() < 0) axes.col(2) = -axes.col(2);  // right-handed
  }
  // body -> shape: x_shape = axes * x_body + com; so shape -> body is the inverse
  const Pose body_in_shape{b.centre_of_mass_m, Quat(axes).normalized()};
  return {body_in_shape.inverse(), moments};
}

Mat3 solid_box_inertia(double m, const Vec3& s) {
  const Vec3 q = s.cwiseProduct(s);
  return (m / 12.0 * Vec3(q.y() + q.z(), q.x() + q.z(), q.x() + q.y())).asDiagonal();
}

void add_point_mass(RigidBodySpec& b, double m, const Vec3& x) {
  if (!(m >= 0) || !std::isfinite(m)) refuse(b, "added mass must be >= 0");
  if (m == 0) return;
  const double total = b.mass_kg + m;
  const Vec3 com = (b.mass_kg * b.centre_of_mass_m + m * x) / total;
  auto shift = [](double mass, const Vec3& d) { return Mat3(mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose())); };
  b.inertia_kg_m2 = b.inertia_kg_m2 + shift(b.mass_kg, b.centre_of_mass_m - com) + shift(m, x - com);
  b.centre_of_mass_m = com;
  b.mass_kg = total;
}

}  // namespace rollsim::mbd
