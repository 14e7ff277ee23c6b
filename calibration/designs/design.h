#pragma once
// A design of experiments: runs in coded units with their factors' codings, in standard order (the order
// a textbook or Design-Expert lists them), plus an optional randomised run order.
#include <Eigen/Dense>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "calibration/designs/factor_coding.h"

namespace rollsim::calibration {

struct Design {
  std::string kind;                    // "full_factorial", "central_composite", ... (for the file and report)
  std::vector<FactorCoding> factors;
  Eigen::MatrixXd coded;               // runs x factors, standard order
  std::vector<std::string> point_type; // per run: "factorial", "axial", "centre", "edge", "path", ...
  std::vector<std::string> dummy_names;  // Plackett-Burman columns left unassigned (their effects estimate error)
  Eigen::MatrixXd dummy_coded;           // runs x dummies
  std::vector<int> run_order;          // run_order[i]: standard-order index (0-based) of the i-th run to make
  std::vector<int> block;              // per run: its replicate of the design (1-based); empty: one replicate

  Eigen::Index runs() const { return coded.rows(); }
  Eigen::MatrixXd real() const;        // runs x factors in real units, standard order
};

// Fills run_order with the identity (standard order).
void set_standard_order(Design& design);
// Random run order, reproducible from the seed on every platform (own Fisher-Yates over mt19937_64; the
// standard library's shuffle is implementation-defined).
void randomize_run_order(Design& design, std::uint64_t seed);

// Columns: run, std_order, point_type, then each factor in real units, then "<factor>_coded", then
// "<dummy>_coded". Rows in run order. `rollsim fit` recognises the _coded columns and takes the coding
// from them, which is what makes a CCD's axial runs code to +-alpha rather than +-1.
std::string design_csv_text(const Design& design);
void write_design_csv(const Design& design, const std::filesystem::path& path);

// The whole design repeated `copies` times (each run of it at `copies` seeds, as a replicated design is in
// Design-Expert): the copies follow each other in standard order, so that the first `runs()` rows are one whole
// design and a calibration stopped part-way has whole replicates; `block` numbers them. The replicates give the fit
// its pure error at every point, which a chaotic response (one packing of a pile) needs at more than the centre.
// copies 1 leaves the design as it is.
void replicate_design(Design& design, int copies);
// Appends n centre runs.
void add_centre_points(Design& design, int count);

}  // namespace rollsim::calibration
