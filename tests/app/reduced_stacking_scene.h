#pragma once
// A reduced copy of scenes/stacking_box.yaml for the suite: 900 loose 10 mm spheres (no clods, no cohesion:
// 10 mm spheres with the paper's 5.5 J/m^2 would stand as a wall) settle in a 0.1 x 0.1 m box whose +x side
// is a baffle plate; the plate is lifted at the paper's 0.05 m/s, the spheres run out onto the base plate
// between two side planes (a slot as wide as the box: a pile of a few hundred spheres spreading sideways
// would have no slope left to measure), and the run stops when the pile is at rest. Friction values are
// parameters (the tests vary them).
#include <string>

#include <fmt/format.h>

namespace rollsim::test {

inline std::string reduced_stacking_scene(double mu_s, double mu_r) {
  return fmt::format(R"(name: stacking_reduced
time:
  step_s: auto
  stop_when: {{kinetic_energy_below_J: 2.0e-5, check_every_s: 0.02, min_time_s: 2.9, max_time_s: 5.0}}
domain: {{lo: [-0.02, -0.02, -0.01], hi: [0.6, 0.12, 0.5]}}
contact_law: {{normal: hertz, damping: hertz_restitution, tangential: mindlin_no_slip, rolling: cdt}}
materials:
  soil:  {{density_kg_m3: 2680, shear_modulus_Pa: 1.2e6, poisson_ratio: 0.38}}
  steel: {{density_kg_m3: 7850, shear_modulus_Pa: 7.0e10, poisson_ratio: 0.3}}
interactions:
  - {{pair: [soil, soil], restitution: 0.45, friction_static: {}, friction_rolling: {}}}
  - {{pair: [soil, steel], restitution: 0.40, friction_static: 0.5, friction_rolling: 0.15}}
walls:
  - {{name: base_plate, material: steel, shape: {{type: plane, normal: [0, 0, 1]}}}}
  - {{name: back, material: steel, shape: {{type: plate, size_m: [0.1, 0.3], normal: [1, 0, 0], axis_u: [0, 1, 0]}}, position: [0, 0.05, 0.15]}}
  - {{name: side_right, material: steel, shape: {{type: plane, normal: [0, 1, 0]}}}}
  - {{name: side_left, material: steel, shape: {{type: plane, normal: [0, -1, 0]}}, position: [0, 0.1, 0]}}
  - name: baffle
    material: steel
    shape: {{type: plate, size_m: [0.1, 0.3], normal: [1, 0, 0], axis_u: [0, 1, 0]}}
    position: [0.1, 0.05, 0.15]
    motion: {{velocity_m_s: [0, 0, 0.05], start_s: 0.4}}
particles:
  - fill: {{region: {{type: box, lo: [0, 0, 0], hi: [0.1, 0.1, 0.25]}}, sizes: [{{diameter_m: 0.010}}], count: 900, material: soil, min_gap_m: 0.0001}}
measure:
  stacking_angle: {{column_width_m: 0.01, x_min_m: 0.0}}
output: {{series_interval_s: 0.01}}
)",
                     mu_s, mu_r);
}

}  // namespace rollsim::test
