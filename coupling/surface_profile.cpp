#include "coupling/surface_profile.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace rollsim::coupling {

SurfaceProfile pin_profile(const dem::Particles& p, const dem::Vec3& start, const dem::Vec3& end, double pitch_m,
                           double pin_radius_m) {
  if (!(pitch_m > 0) || !(pin_radius_m > 0)) throw std::invalid_argument("pin profile: pitch and pin radius must be > 0");
  const Eigen::Vector2d a(start.x(), start.y()), b(end.x(), end.y());
  const double length = (b - a).norm();
  const Eigen::Vector2d u = length > 0 ? Eigen::Vector2d((b - a) / length) : Eigen::Vector2d(1, 0);
  const int pins = static_cast<int>(std::floor(length / pitch_m + 1e-9)) + 1;
  SurfaceProfile out;
  const double none = -std::numeric_limits<double>::infinity();
  out.distance_m.resize(static_cast<std::size_t>(pins));
  out.height_m.assign(static_cast<std::size_t>(pins), none);
  for (int k = 0; k < pins; ++k) out.distance_m[static_cast<std::size_t>(k)] = k * pitch_m;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2d c(p.position[i].x(), p.position[i].y());
    const double r = p.radius[i];
    // the pins whose foot this sphere can reach: along the line within r + pin radius
    const double s = (c - a).dot(u);
    const int first = std::max(0, static_cast<int>(std::ceil((s - r - pin_radius_m) / pitch_m)));
    const int last = std::min(pins - 1, static_cast<int>(std::floor((s + r + pin_radius_m) / pitch_m)));
    for (int k = first; k <= last; ++k) {
      const double d = (c - (a + k * pitch_m * u)).norm();  // centre to pin axis
      const double off = std::max(0.0, d - pin_radius_m);   // to the nearest point of the pin's flat end
      if (off >= r) continue;
      double& h = out.height_m[static_cast<std::size_t>(k)];
      h = std::max(h, p.position[i].z() + std::sqrt(r * r - off * off));
    }
  }
  for (double& h : out.height_m)
    if (h == none) h = std::numeric_limits<double>::quiet_NaN();
  return out;
}

double mean_height_m(const SurfaceProfile& profile) {
  double sum = 0.0;
  int m = 0;
  for (double h : profile.height_m)
    if (std::isfinite(h)) sum += h, ++m;
  return m >= 2 ? sum / m : std::numeric_limits<double>::quiet_NaN();
}

double flatness_m(const SurfaceProfile& profile) {
  const double h0 = mean_height_m(profile);
  if (!std::isfinite(h0)) return h0;
  double sum = 0.0;
  int m = 0;
  for (double h : profile.height_m)
    if (std::isfinite(h)) sum += (h - h0) * (h - h0), ++m;
  return std::sqrt(sum / (m - 1));
}

}  // namespace rollsim::coupling
