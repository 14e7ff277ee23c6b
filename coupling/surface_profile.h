#pragma once
// The soil surface as a pin board reads it (the source paper's contour instrument: round pins 10 mm in
// diameter at a 10 mm pitch, lowered onto the soil): a pin at a point stops where its flat end first
// touches a particle. Flatness is the paper's S_d = sqrt(sum (H_i - H_0)^2 / (m - 1)), H_0 the mean.
#include <vector>

#include "dem/particles.h"

namespace rollsim::coupling {

struct SurfaceProfile {
  std::vector<double> distance_m;  // along the line from its start
  std::vector<double> height_m;    // z where the pin stopped; NaN where it met no particle
};

// Pins at start, start + pitch * u, ... up to end (u the unit vector from start to end, horizontal: only
// x and y of start and end are used). Throws std::invalid_argument for a pitch or pin radius <= 0.
SurfaceProfile pin_profile(const dem::Particles& particles, const dem::Vec3& start, const dem::Vec3& end,
                           double pitch_m = 0.01, double pin_radius_m = 0.005);

// Mean height and S_d over the pins that met soil (NaN with fewer than two).
double mean_height_m(const SurfaceProfile& profile);
double flatness_m(const SurfaceProfile& profile);

}  // namespace rollsim::coupling
