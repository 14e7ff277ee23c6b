#pragma once
// A tiny scene for the scene-reader and `rollsim run` tests: 40 soil spheres falling freely for 4 ms in
// a steel box under a mesh lid. The tests change it line by line, so the line numbers in their expected
// messages are the ones below.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "tests/app/refused_scene.h"
#include "tests/app/rollsim_cli.h"

namespace rollsim::test {

inline const std::vector<std::string>& tiny_scene_lines() {
  static const std::vector<std::string> lines = {
      "name: tiny",                                                                       // 1
      "seed: 5",                                                                          // 2
      "time:",                                                                            // 3
      "  step_s: 1.0e-4",                                                                 // 4
      "  duration_s: 0.004",                                                              // 5
      "domain: {lo: [-0.01, -0.01, -0.01], hi: [0.06, 0.06, 0.08]}",                      // 6
      "materials:",                                                                       // 7
      "  soil: {density_kg_m3: 2680, shear_modulus_Pa: 1.2e6, poisson_ratio: 0.38}",      // 8
      "  steel: {density_kg_m3: 7850, shear_modulus_Pa: 7.0e10, poisson_ratio: 0.3}",     // 9
      "interactions:",                                                                    // 10
      "  - pair: [soil, soil]",                                                           // 11
      "    restitution: 0.45",                                                            // 12
      "    friction_static: 0.32",                                                        // 13
      "    friction_rolling: 0.10",                                                       // 14
      "  - pair: [soil, steel]",                                                          // 15
      "    restitution: 0.40",                                                            // 16
      "    friction_static: 0.51",                                                        // 17
      "    friction_rolling: 0.15",                                                       // 18
      "walls:",                                                                           // 19
      "  - name: box",                                                                    // 20
      "    material: steel",                                                              // 21
      "    shape: {type: box, size_m: [0.05, 0.05, 0.07], open_faces: [+z]}",             // 22
      "    position: [0.025, 0.025, 0.035]",                                              // 23
      "  - name: lid",                                                                    // 24
      "    material: steel",                                                              // 25
      "    shape: {type: mesh, file: lid.stl, scale: 0.001}",                             // 26
      "    position: [0, 0, 0.07]",                                                       // 27
      "particles:",                                                                       // 28
      "  - fill:",                                                                        // 29
      "      region: {type: box, lo: [0, 0, 0.01], hi: [0.05, 0.05, 0.065]}",             // 30
      "      sizes:",                                                                     // 31
      "        - radius_m: 0.005",                                                        // 32
      "      count: 40",                                                                  // 33
      "      material: soil",                                                             // 34
      "output:",                                                                          // 35
      "  snapshot_interval_s: 0.001",                                                     // 36
      "  series_interval_s: 0.0005",                                                      // 37
  };
  return lines;
}

// The scene with some lines (1-based) replaced; a replacement may hold several lines, or none ("").
inline std::string tiny_scene(const std::map<int, std::string>& replaced = {}) {
  return with_lines_replaced(tiny_scene_lines(), replaced);
}

// A 50 x 50 mm square of two triangles in the plane z = 0, in mm (the scene's lid, scale 0.001).
inline void write_lid_stl(const std::filesystem::path& file) {
  write_text(file,
             "solid lid\n"
             "facet normal 0 0 -1\n outer loop\n  vertex 0 0 0\n  vertex 50 50 0\n  vertex 50 0 0\n endloop\nendfacet\n"
             "facet normal 0 0 -1\n outer loop\n  vertex 0 0 0\n  vertex 0 50 0\n  vertex 50 50 0\n endloop\nendfacet\n"
             "endsolid lid\n");
}

}  // namespace rollsim::test
