#include "coupling/floor_load.h"

namespace rollsim::coupling {

double FloorLoad::within(double lo_x, double hi_x, double lo_y, double hi_y) const {
  double sum = 0.0;
  for (std::size_t k = 0; k < load_N.size(); ++k)
    if (x_m[k] >= lo_x && x_m[k] <= hi_x && y_m[k] >= lo_y && y_m[k] <= hi_y) sum += load_N[k];
  return sum;
}

FloorLoad floor_load(const dem::State& state, std::size_t scene_walls) {
  FloorLoad out;
  const auto& wc = state.wall_contacts;
  for (std::size_t k = 0; k < wc.size(); ++k) {
    if (!wc.touching[k] || static_cast<std::size_t>(wc.wall[k]) >= scene_walls) continue;
    out.x_m.push_back(wc.contact_point[k].x());
    out.y_m.push_back(wc.contact_point[k].y());
    out.load_N.push_back(-wc.force_on_wall[k].z());
  }
  return out;
}

}  // namespace rollsim::coupling
