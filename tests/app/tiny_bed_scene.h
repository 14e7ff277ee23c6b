#pragma once
// A tiny soil-bed scene for the tests of the clod and bond keys: a 10 x 10 cm steel bin filled for a bed 4 cm
// deep from a two-class size table (40 % fines, 60 % bonded 30 mm clods of 10 mm spheres), the paper's bond
// values, settling for 5 ms. The tests change it line by line, so the line numbers in their expected messages
// are the ones below.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "tests/app/refused_scene.h"
#include "tests/app/rollsim_cli.h"

namespace rollsim::test {

inline const std::vector<std::string>& tiny_bed_scene_lines() {
  static const std::vector<std::string> lines = {
      "name: tiny_bed",                                                                   // 1
      "time: {step_s: auto, safety_fraction: 0.1, duration_s: 0.005}",                    // 2
      "domain: {lo: [-0.02, -0.02, -0.02], hi: [0.12, 0.12, 0.4]}",                       // 3
      "contact_law:",                                                                     // 4
      "  cohesion: jkr",                                                                  // 5
      "  bond: parallel_bond",                                                            // 6
      "  bond_contact_radius_factor: 1.2",                                                // 7
      "materials:",                                                                       // 8
      "  soil: {density_kg_m3: 2680, shear_modulus_Pa: 1.2e6, poisson_ratio: 0.38}",      // 9
      "  steel: {density_kg_m3: 7850, shear_modulus_Pa: 7.0e10, poisson_ratio: 0.3}",     // 10
      "interactions:",                                                                    // 11
      "  - pair: [soil, soil]",                                                           // 12
      "    restitution: 0.45",                                                            // 13
      "    friction_static: 0.32",                                                        // 14
      "    friction_rolling: 0.10",                                                       // 15
      "    surface_energy_J_m2: 5.5",                                                     // 16
      "    bond:",                                                                        // 17
      "      normal_stiffness_N_m3: 2.1e6",                                               // 18
      "      shear_stiffness_N_m3: 2.2e6",                                                // 19
      "      normal_strength_Pa: 0.55e6",                                                 // 20
      "      shear_strength_Pa: 0.55e6",                                                  // 21
      "      disc_radius_m: 0.012",                                                       // 22
      "  - {pair: [soil, steel], restitution: 0.40, friction_static: 0.51, friction_rolling: 0.15}",  // 23
      "walls:",                                                                           // 24
      "  - {name: floor, material: steel, shape: {type: plane, normal: [0, 0, 1]}}",      // 25
      "  - {name: x0, material: steel, shape: {type: plane, normal: [1, 0, 0]}}",         // 26
      "  - {name: x1, material: steel, shape: {type: plane, normal: [-1, 0, 0]}, position: [0.1, 0, 0]}",  // 27
      "  - {name: y0, material: steel, shape: {type: plane, normal: [0, 1, 0]}}",         // 28
      "  - {name: y1, material: steel, shape: {type: plane, normal: [0, -1, 0]}, position: [0, 0.1, 0]}",  // 29
      "particles:",                                                                       // 30
      "  - soil_bed:",                                                                    // 31
      "      size_table: sizes.csv",                                                      // 32
      "      classes:",                                                                   // 33
      "        - {size_class: fine, fines: true}",                                        // 34
      "        - size_class: clod",                                                       // 35
      "          clod: {shape: sphere, diameter_m: 0.03}",                                // 36
      "      bin_m: [0.1, 0.1, 0.04]",                                                    // 37
      "      clod_kind: bonded",                                                          // 38
      "      templates_per_class: 1",                                                     // 39
      "      material: soil",                                                             // 40
      "output:",                                                                          // 41
      "  state_file: bed.h5",                                                             // 42
  };
  return lines;
}

// The scene with some lines (1-based) replaced; a replacement may hold several lines, or none ("").
inline std::string tiny_bed_scene(const std::map<int, std::string>& replaced = {}) {
  return with_lines_replaced(tiny_bed_scene_lines(), replaced);
}

// The scene's size table, as Table 1 of the paper writes one.
inline std::string tiny_bed_size_table() {
  return "size_class_mm,count,volume_fraction_pct\n"
         "fine,100,40.0\n"
         "clod,5,60.0\n";
}

}  // namespace rollsim::test
