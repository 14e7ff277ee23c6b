#pragma once
// Small machines for the mbd tests: closed-form bodies, no DEM and no dem/geometry.
#include <numbers>

#include "mbd/machine.h"

namespace rollsim::mbd::fixtures {

// Solid steel cylinder about its shape frame's z, centred on the origin, colliding as an exact cylinder.
inline RigidBodySpec steel_cylinder(const std::string& name, double radius_m, double length_m) {
  const double m = 7850.0 * std::numbers::pi * radius_m * radius_m * length_m;
  RigidBodySpec b;
  b.name = name;
  b.mass_kg = m;
  const double ixx = m * (3 * radius_m * radius_m + length_m * length_m) / 12.0;
  b.inertia_kg_m2 = Vec3(ixx, ixx, 0.5 * m * radius_m * radius_m).asDiagonal();
  b.collision.kind = CollisionShape::Kind::cylinder;
  b.collision.radius_m = radius_m;
  b.collision.length_m = length_m;
  b.collision.margin_m = 1e-3;
  b.friction = 0.8;
  return b;
}

// Local z (the roller's axis) along world -y.
inline Quat axis_across_travel() { return Quat(Eigen::AngleAxisd(0.5 * std::numbers::pi, Vec3::UnitX())); }

// A frame hanging from the hitch at (0, 0, 0.3) with one roller of radius 65 mm, 0.2 m long, whose axle is
// 0.5 m behind and 0.2 m below the pivot: the roller's bottom is at z = 0.035.
inline MachineSpec one_roller_machine(RollerDrive drive = {}) {
  MachineSpec m;
  m.name = "test_machine";
  m.hitch.pivot_m = Vec3(0, 0, 0.3);
  m.hitch.slider_mass_kg = 5.0;
  m.hitch.travel_min_m = -0.25;
  m.hitch.travel_max_m = 0.25;
  m.frame.body.name = "frame";
  m.frame.body.mass_kg = 20.0;
  m.frame.body.inertia_kg_m2 = solid_box_inertia(20.0, Vec3(0.6, 0.3, 0.1));
  m.frame.shape_pose.position = Vec3(-0.25, 0, 0.25);
  RollerMount r;
  r.body = steel_cylinder("roller", 0.065, 0.2);
  r.shape_pose = Pose{Vec3(-0.5, 0, 0.1), axis_across_travel()};
  r.drive = drive;
  m.rollers.push_back(r);
  return m;
}

}  // namespace rollsim::mbd::fixtures
