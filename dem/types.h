#pragma once
// Basic value types of the DEM. Everything is SI: metres, seconds, kilograms, newtons, radians.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace rollsim::dem {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

using ParticleIndex = std::int32_t;  // index into the particle arrays (changes when particles are sorted)
using ParticleId = std::int64_t;     // stable identity of a particle for output and restart

}  // namespace rollsim::dem
