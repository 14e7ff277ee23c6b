#pragma once
// A reduced copy of scenes/seedbed_finishing.yaml for the suite: a 0.7 x 0.12 m bed of 4000 JKR spheres
// of the paper's soil settles for 0.25 s, then the machine file's device (its cone halved, an 80 mm slice
// of the pressure roller, a 3 kg frame with 3 kg of ballast) makes a 0.25 s pass. Used through the real
// executable by the machine-scene and design-study tests.
#include <map>
#include <string>
#include <vector>

namespace rollsim::test {

// Line numbers matter: the error cases replace lines by number.
inline std::string reduced_seedbed_scene(const std::map<int, std::string>& replaced = {}) {
  const std::string machine_file = std::string(ROLLSIM_SOURCE_DIR) + "/machines/seedbed_finisher.yaml";
  std::vector<std::string> lines{
      "name: seedbed_reduced",                                                                               // 1
      "time: {step_s: auto, duration_s: 0.25}",                                                              // 2
      "domain: {lo: [-0.01, -0.01, -0.01], hi: [0.71, 0.13, 0.5]}",                                          // 3
      "contact_law: {normal: hertz, damping: hertz_restitution, tangential: mindlin_no_slip, rolling: cdt, cohesion: jkr}",
      "materials:",                                                                                          // 5
      "  soil:  {density_kg_m3: 2680, shear_modulus_Pa: 1.2e6, poisson_ratio: 0.38}",                        // 6
      "  steel: {density_kg_m3: 7850, shear_modulus_Pa: 7.0e10, poisson_ratio: 0.3}",                        // 7
      "interactions:",                                                                                       // 8
      "  - {pair: [soil, soil], restitution: 0.45, friction_static: 0.32, friction_rolling: 0.10, surface_energy_J_m2: 5.5}",
      "  - {pair: [soil, steel], restitution: 0.40, friction_static: 0.51, friction_rolling: 0.15}",         // 10
      "walls:",                                                                                              // 11
      "  - {name: floor, material: steel, shape: {type: plane, normal: [0, 0, 1]}}",                         // 12
      "  - {name: start_wall, material: steel, shape: {type: plane, normal: [1, 0, 0]}}",                    // 13
      "  - {name: end_wall, material: steel, shape: {type: plane, normal: [-1, 0, 0]}, position: [0.7, 0, 0]}",
      "  - {name: side_right, material: steel, shape: {type: plane, normal: [0, 1, 0]}}",                    // 15
      "  - {name: side_left, material: steel, shape: {type: plane, normal: [0, -1, 0]}, position: [0, 0.12, 0]}",
      "particles:",                                                                                          // 17
      "  - fill: {region: {type: box, lo: [0, 0, 0], hi: [0.7, 0.12, 0.11]}, sizes: [{diameter_m: 0.010}], count: 4000, material: soil, min_gap_m: 0.0001}",
      "machine:",                                                                                            // 19
      "  file: " + machine_file,                                                                             // 20
      "  set:",                                                                                              // 21
      "    rollers/0/shape/radius_m: 0.1125",                                                                // 22
      "    rollers/0/shape/wall_thickness_m: 0.004",                                                         // 23
      "    rollers/0/position_m: [-0.35, 0.000625, -0.3375]",                                                // 24
      "    rollers/1/shape/length_m: 0.08",                                                                  // 25
      "    frame/mass_kg: 3.0",                                                                              // 26
      "    frame/ballast/mass_kg: 3.0",                                                                      // 27
      "    hitch/slider_mass_kg: 1.0",                                                                       // 28
      "  pivot_m: [0.86, 0.06, auto]",                                                                       // 29
      "  duration_s: 0.25",                                                                                  // 30
      "  substeps: 10",                                                                                      // 31
      "  steady_from_s: 0.15",                                                                               // 32
      "  series_interval_s: 0.01",                                                                           // 33
      "  profiles:",                                                                                         // 34
      "    - {name: centre_line, start_m: [0.03, 0.06, 0], end_m: [0.67, 0.06, 0]}",                         // 35
      "# measure: line 36, set by a test",                                                                     // 36
      "output: {snapshot_interval_s: 0.1, series_interval_s: 0.01}",                                         // 37
  };
  std::string text;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto it = replaced.find(static_cast<int>(i + 1));
    text += (it != replaced.end() ? it->second : lines[i]) + "\n";
  }
  return text;
}

}  // namespace rollsim::test
