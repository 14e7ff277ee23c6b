#pragma once
// A reduced copy of scenes/penetration.yaml for the suite: one bonded 50 mm clod of 10 mm spheres (the paper's
// soil, JKR between spheres, bonds on the [soil, soil] pair listed first, as the firmness calibration's keys
// expect) settles on a steel plate and the needle goes in from the clod's top. The bonds' stiffness, the
// packing and the test's pace are parameters; the run needs one_clod.csv beside it (one size class, 50 mm).
// The clod lies alone on the plate (no side walls, as the paper's test): a piece the needle breaks off may roll
// away, and one that leaves the domain is removed, as EDEM deletes it.
#include <string>

#include <fmt/format.h>

namespace rollsim::test {

struct OneClodScene {
  double bond_stiffness_N_m3 = 2.2e6;  // S_n = S_t
  double bond_strength_Pa = 0.55e6;    // sigma_c = tau_c (the paper's)
  double bond_disc_radius_m = 0.012;   // R_B (the paper's)
  double bond_break_plastic_displacement_m = 0.0;  // d_p: 0 brittle (the paper's, EDEM's)
  int template_seed = 1;               // the clod's packing
  std::string time = "{step_s: auto, safety_fraction: 0.1, duration_s: 0.15}";
  double needle_speed_m_s = 0.05, needle_depth_m = 0.02;
  std::string template_cache_dir;      // empty: no cache
  // true: the bed is soil_bed.one_clod (its bin sized from the clod, the run labelled with its size), so one key
  // (classes[0].clod.diameter_m) selects the clod, as scenes/penetration.yaml; false: a bin of 80 mm filled to
  // one clod's volume
  bool one_clod = false;
  std::string text() const {
    const std::string bin = one_clod ? "one_clod: true\n      one_clod_face: random"
                                     : "bin_m: [0.08, 0.08, 0.03]\n      bed_solid_fraction: 0.1";
    return fmt::format(R"(name: penetration_reduced
time: {0}
domain: {{lo: [-0.2, -0.2, -0.02], hi: [0.3, 0.3, 0.3], outside: remove}}
contact_law: {{normal: hertz, damping: hertz_restitution, tangential: mindlin_no_slip, rolling: cdt, cohesion: jkr,
               bond: parallel_bond, bond_formation_time_s: 0.0, bond_contact_radius_factor: 1.2}}
materials:
  soil:  {{density_kg_m3: 2680, shear_modulus_Pa: 1.2e6, poisson_ratio: 0.38}}
  steel: {{density_kg_m3: 7850, shear_modulus_Pa: 7.0e10, poisson_ratio: 0.3}}
interactions:
  - pair: [soil, soil]
    restitution: 0.45
    friction_static: 0.32
    friction_rolling: 0.10
    surface_energy_J_m2: 5.5
    bond: {{normal_stiffness_N_m3: {1}, shear_stiffness_N_m3: {1}, normal_strength_Pa: {6}, shear_strength_Pa: {6},
           disc_radius_m: {7}, yield: {{break_plastic_displacement_m: {10}}}}}
  - {{pair: [soil, steel], restitution: 0.40, friction_static: 0.51, friction_rolling: 0.15}}
walls:
  - {{name: plate, material: steel, shape: {{type: plane, normal: [0, 0, 1]}}}}
particles:
  - soil_bed:
      size_table: one_clod.csv
      classes: [{{size_class: "50", clod: {{shape: sphere, diameter_m: 0.05}}}}]
      {8}
      sphere_diameter_m: 0.010
      templates_per_class: 1
      template_seed: {2}{5}
      material: soil
measure:
  penetrometer: {{at_m: highest, material: steel, speed_m_s: {3}, depth_m: {4}}}
{9})",
                       time, bond_stiffness_N_m3, template_seed, needle_speed_m_s, needle_depth_m,
                       template_cache_dir.empty() ? std::string() : "\n      template_cache_dir: " + template_cache_dir,
                       bond_strength_Pa, bond_disc_radius_m, bin, one_clod ? "" : "  block_diameter_mm: 50\n",
                       bond_break_plastic_displacement_m);
  }
};

}  // namespace rollsim::test
