#pragma once
// A virtual unconfined compression test of a specimen (a bonded clod, or any bed) standing on the floor: a
// flat rigid platen comes down at a constant speed, compresses the specimen to a set strain of its height and
// goes back up at the same speed until it leaves the soil. The test the strength of bonded soil is calibrated
// on (unconfined compressive strength, ASTM D2166), and the one that tells a plastic specimen from an elastic
// one: after unloading an elastic specimen springs back to its height, a plastic one keeps a permanent strain.
//
// Strain is the platen's travel since it first touched the specimen over the specimen's height then
// (floor to top); stress is the platen's force over the specimen's initial cross-section pi D^2 / 4, D its
// larger horizontal extent. Bonds form afresh at the contact law's formation time of this run (as in the
// penetrometer), so a bonded clod's bonds carry the state of the bed the run left, not its history.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dem/model.h"
#include "dem/state.h"

namespace rollsim::lab {

struct CompressionSettings {
  std::string platen_material;            // a material of the model (steel)
  double speed_m_s = 0.01;                // of the platen, down and up
  double max_strain = 0.2;                // loading stops at this strain
  bool unload = true;                     // then the platen goes back up
  double start_above_m = 0.002;           // the platen starts this far above the specimen's top
  double rest_s = 0.01;                   // the specimen rests before the platen moves
  double sample_interval_s = 1e-3;
  std::vector<double> report_strains{0.02, 0.05, 0.1, 0.15, 0.2};  // stress_at_strain is asked at these
  double average_strain_window = 0.02;    // the stress at a strain is the mean of the loading samples within
                                          // +-half of this: one sample of a few failing bonds is noise
};

struct CompressionResult {
  std::vector<double> time_s, platen_z_m, force_N, strain;  // the record, one row per sample
  std::vector<std::uint8_t> loading;                         // 1 on the way down, 0 on the way back
  double contact_z_m = 0.0;         // the platen's height at first contact
  double height_m = 0.0;            // the specimen's height then (floor to contact)
  double diameter_m = 0.0;          // its larger horizontal extent
  double area_m2 = 0.0;             // pi D^2 / 4
  double peak_stress_Pa = 0.0;      // unconfined compressive strength within max_strain
  double strain_at_peak = 0.0;
  double max_strain_reached = 0.0;  // the strain where loading ended (max_strain, to within one sample)
  std::vector<std::pair<double, double>> stress_at_strain_Pa;  // (strain, mean stress) for each report strain reached
  std::optional<double> permanent_strain;  // unloading: the strain where the force first falls to 1 % of the
                                           // peak (or 1 mN); nullopt without unloading or if it never does
  std::int64_t bonds_formed = 0;
  std::int64_t bonds_broken = 0;    // by the end of loading
  std::size_t particles = 0;
  std::int64_t steps = 0;
  double wall_s = 0.0;

  double broken_bond_fraction() const { return bonds_formed > 0 ? double(bonds_broken) / double(bonds_formed) : 0.0; }
};

// progress(fraction in [0, 1]). Throws std::invalid_argument for a platen material that is not in the model,
// an empty specimen, non-positive settings, or a platen that never meets the specimen.
// The specimen is taken by value: the test runs on it (a caller done with its bed moves it in).
CompressionResult run_compression_test(const dem::Model& bed_model, dem::State specimen, const CompressionSettings& settings,
                                       const std::function<void(double)>& progress = {});

}  // namespace rollsim::lab
