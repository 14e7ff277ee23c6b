#pragma once
// Per-pair contact parameters (EDEM's interaction table): restitution, friction and rolling friction
// belong to a pair of materials, never to one material. The table is symmetric.
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "dem/material.h"

namespace rollsim::dem {

enum class NormalPart : int;  // dem/contact/parts/part_list.h

// Parallel bond between two particles of one clod (Potyondy & Cundall 2004 as EDEM's "Hertz-Mindlin with
// Bonding" writes it; dem/contact/bonds.h). All zero: the pair never bonds.
struct BondProperties {
  double normal_stiffness_N_m3 = 0.0;   // S_n, normal stiffness per unit area (N/m^3)
  double shear_stiffness_N_m3 = 0.0;    // S_t, tangential stiffness per unit area (N/m^3)
  double normal_strength_Pa = 0.0;      // sigma_c, normal (tensile) ultimate stress
  double shear_strength_Pa = 0.0;       // tau_c, tangential ultimate stress
  double radius_m = 0.0;                // R_B, bonded disc radius
  // Rate (dem/contact/bond_strength.h): both strengths times 1 + C log10(max(rate / rate_ref, 1)), rate the bond's normal
  // (for sigma_c) or shear (for tau_c) strain rate. C = 0: rate independent.
  double rate_strength_gain_per_decade = 0.0;  // C, relative strength gain per tenfold strain rate
  double reference_strain_rate_1_s = 1.0;      // rate_ref, 1/s: no gain at or below it
  // Confinement (dem/contact/bond_strength.h): both strengths plus k_conf sigma_v, sigma_v = rho_bulk |g| depth the
  // overburden at the bond's depth below the bed's top when it formed. k_conf = 0: depth independent.
  double confinement_strength_ratio = 0.0;     // k_conf, strength gained per unit overburden stress
  double confinement_bulk_density_kg_m3 = 0.0; // rho_bulk, the bed's bulk density (solids and voids)
  // Yield (dem/contact/bonds.h): > 0, a bond over its strength yields instead of breaking (its stresses held at the
  // strengths, elastic-perfectly-plastic) and breaks once its accumulated plastic displacement exceeds this; 0: brittle,
  // it breaks at the strength (EDEM's bond).
  double break_plastic_displacement_m = 0.0;   // d_p, m: plastic stretch plus slip, rotations counted at the rim R_B
  bool ductile() const { return break_plastic_displacement_m > 0.0; }
  bool enabled() const { return normal_stiffness_N_m3 > 0.0 && radius_m > 0.0; }
};

// EEPA normal law parameters of a material pair (normal part 'eepa'; dem/contact/eepa.h). The defaults are the elastic
// Hertz law: no plasticity, no adhesion, n = 1.5.
struct EepaProperties {
  double plasticity_ratio = 0.0;            // lambda_p = 1 - k1/k2, in [0, 1)
  double exponent = 1.5;                    // n of the loading and unloading branches
  double reference_overlap_fraction = 0.01; // delta_ref / R* where k1 delta^n meets Hertz (only used for n != 1.5)
  double pull_off_force_N = 0.0;            // |f0|, constant pull-off force, N
  double adhesive_stiffness_N_m_x = 0.0;    // k_adh, N/m^x, of the adhesive branch -k_adh delta^x
  double adhesive_exponent = 1.5;           // x
};

// Moisture (dem/contact/moisture.h): the pair's calibrated surface energy and bond strengths hold at the reference water
// content and change with the water content w as 1 + a dw + b dw^2, dw = 100 (w - w_ref) percentage points.
struct MoistureProperties {
  bool enabled = false;
  double water_content = 0.0;                   // w, gravimetric (kg water / kg dry soil)
  double reference_water_content = 0.0;         // w_ref, where the calibrated values hold
  double surface_energy_slope_per_pct = 0.0;    // a for the JKR surface energy, 1/percentage point
  double surface_energy_curvature_per_pct2 = 0.0;  // b for the surface energy, 1/percentage point^2
  double bond_strength_slope_per_pct = 0.0;     // a for sigma_c and tau_c
  double bond_strength_curvature_per_pct2 = 0.0;   // b for sigma_c and tau_c
};

struct PairProperties {
  double restitution = 0.5;         // coefficient of restitution e, in (0, 1]
  double friction_static = 0.5;     // Coulomb sliding friction mu_s >= 0
  double friction_rolling = 0.0;    // rolling friction mu_r >= 0 (dimensionless)
  double surface_energy_J_m2 = 0.0; // JKR surface energy gamma >= 0 (0: no cohesion)
  BondProperties bond{};            // bonds inside a clod (enabled only with the law's bond part)
  EepaProperties eepa{};            // the EEPA normal law's parameters (used only with normal part 'eepa')
  MoistureProperties moisture{};    // water content scaling of surface energy and bond strength
  // the values of the pair keys the contact parts declare for the generic reader (PartDescriptor::pair_keys), by key
  std::vector<std::pair<std::string, double>> part_values{};
  // a declared key's value; throws std::invalid_argument when the pair does not give it
  double part_value(const std::string& key) const {
    for (const auto& [k, v] : part_values)
      if (k == key) return v;
    throw std::invalid_argument("interaction: no value for '" + key + "'");
  }
};

// Constants the force loop needs for one material pair, derived once at set-up.
struct PairConstants {
  double E_star = 0.0;            // effective Young's modulus, Pa
  double G_star = 0.0;            // effective shear modulus, Pa
  double beta = 0.0;              // damping ratio from restitution (<= 0)
  double friction_static = 0.0;
  double friction_rolling = 0.0;
  double surface_energy_J_m2 = 0.0;  // at the pair's water content (moisture applied)
  BondProperties bond{};             // strengths at the pair's water content (moisture applied)
  EepaProperties eepa{};
  double eepa_stiffness_ratio = 1.0;  // k2 / k1 = 1 / (1 - lambda_p)
  std::array<double, 2> normal_part{};  // the normal part's own constants, set by its derive() (Hooke: k_n, N/m)
  // precomputed for the force loop
  double damping_factor = 0.0;             // -2 sqrt(5/6) beta >= 0: c = damping_factor sqrt(S m*)
  double tangential_damping_ratio = 0.0;   // sqrt(S_t / S_n) = sqrt(4 G* / E*): c_t = c_n * this
};

class InteractionTable {
 public:
  explicit InteractionTable(int material_count = 0)
      : count_(material_count), table_(static_cast<size_t>(material_count * material_count)) {}

  int material_count() const { return count_; }
  void set(int a, int b, const PairProperties& p) {
    check(a, b);
    table_[index(a, b)] = p;
    table_[index(b, a)] = p;
  }
  const PairProperties& get(int a, int b) const {
    check(a, b);
    const auto& entry = table_[index(a, b)];
    if (!entry) throw std::out_of_range("interaction table: no properties for material pair " +
                                        std::to_string(a) + "-" + std::to_string(b));
    return *entry;
  }
  bool has(int a, int b) const { return a < count_ && b < count_ && table_[index(a, b)].has_value(); }

  // Derives E*, G*, beta, ... for every pair (row-major, count x count), and the normal part's own constants. Pairs
  // never set stay zero and are refused by Model::validate when two such materials can meet.
  std::vector<PairConstants> derive(const std::vector<Material>& materials, NormalPart normal) const;

 private:
  size_t index(int a, int b) const { return static_cast<size_t>(a * count_ + b); }
  void check(int a, int b) const {
    if (a < 0 || b < 0 || a >= count_ || b >= count_) throw std::out_of_range("interaction table: bad material index");
  }
  int count_;
  std::vector<std::optional<PairProperties>> table_;
};

}  // namespace rollsim::dem
