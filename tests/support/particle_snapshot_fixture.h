#pragma once
// Owning particle arrays with values that depend on (count, tag), so a test can write a snapshot and
// later check every value it reads back, even from another process.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem/io/hdf5_run_writer.h"

namespace rollsim::test {

struct SnapshotArrays {
  std::size_t count = 0;
  int tag = 0;
  std::vector<double> position, velocity, angular_velocity, force, radius, stress;
  std::vector<std::int64_t> id;
  std::vector<std::int32_t> material, body;
  std::vector<dem::io::ExtraParticleFieldView> extra;

  SnapshotArrays(std::size_t n, int tag_value) : count(n), tag(tag_value) {
    for (std::size_t i = 0; i < n; ++i) {
      const double k = static_cast<double>(i) + 1000.0 * tag_value;
      for (int c = 0; c < 3; ++c) {
        position.push_back(0.001 * k + 0.1 * c);
        velocity.push_back(-0.5 * k + c);
        angular_velocity.push_back(3.0 * k - c);
        force.push_back(1e-3 * k * (c + 1));
        stress.push_back(1e4 * k + c);
      }
      radius.push_back(0.004 + 1e-6 * k);
      id.push_back(static_cast<std::int64_t>(i) * 7 + 1 + (std::int64_t{1} << 40));
      material.push_back(static_cast<std::int32_t>(i % 3));
      body.push_back(i % 4 == 0 ? -1 : static_cast<std::int32_t>(i / 4));
    }
    extra.push_back({"coordination", 1, radius, ""});  // any doubles of the right length
    extra.push_back({"stress", 3, stress, "Pa"});
  }

  dem::io::ParticleSnapshotView view(double time_s, std::int64_t step) const {
    dem::io::ParticleSnapshotView v;
    v.time_s = time_s;
    v.step = step;
    v.count = count;
    v.position_m = position;
    v.velocity_m_s = velocity;
    v.angular_velocity_rad_s = angular_velocity;
    v.force_N = force;
    v.radius_m = radius;
    v.id = id;
    v.material = material;
    v.body = body;
    v.extra = extra;
    return v;
  }
};

}  // namespace rollsim::test
