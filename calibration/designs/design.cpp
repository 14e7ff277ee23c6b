#include "calibration/designs/design.h"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

#include "support/atomic_file.h"
#include "support/csv_table.h"
#include "support/input_error.h"
#include "calibration/designs/reproducible_random.h"

namespace rollsim::calibration {

Eigen::MatrixXd Design::real() const {
  Eigen::MatrixXd values = coded;
  for (Eigen::Index f = 0; f < coded.cols(); ++f) {
    const FactorCoding& c = factors[static_cast<std::size_t>(f)];
    for (Eigen::Index r = 0; r < coded.rows(); ++r) values(r, f) = c.to_real(coded(r, f));  // a level of 0 stays 0
  }
  return values;
}

void set_standard_order(Design& design) {
  design.run_order.resize(static_cast<std::size_t>(design.runs()));
  std::iota(design.run_order.begin(), design.run_order.end(), 0);
}

void randomize_run_order(Design& design, std::uint64_t seed) {
  set_standard_order(design);
  ReproducibleRandom random(seed);
  for (std::size_t i = design.run_order.size(); i > 1; --i) {
    std::swap(design.run_order[i - 1], design.run_order[static_cast<std::size_t>(random.index(i))]);
  }
}

void add_centre_points(Design& design, int count) {
  const Eigen::Index old_runs = design.runs();
  design.coded.conservativeResize(old_runs + count, design.coded.cols());
  design.coded.bottomRows(count).setZero();
  if (design.dummy_coded.cols() > 0) {
    design.dummy_coded.conservativeResize(old_runs + count, design.dummy_coded.cols());
    design.dummy_coded.bottomRows(count).setZero();
  }
  for (int i = 0; i < count; ++i) design.point_type.emplace_back("centre");
  if (!design.block.empty()) design.block.insert(design.block.end(), static_cast<std::size_t>(count), design.block.back());
  set_standard_order(design);
}

void replicate_design(Design& design, int copies) {
  if (copies < 1) throw support::InputError(fmt::format("a design's replicates must be at least 1 (got {})", copies));
  if (copies == 1) return;
  const Eigen::Index runs = design.runs();
  design.coded = design.coded.replicate(copies, 1).eval();
  if (design.dummy_coded.cols() > 0) design.dummy_coded = design.dummy_coded.replicate(copies, 1).eval();
  const std::vector<std::string> types = design.point_type;
  const std::vector<int> blocks = design.block.empty() ? std::vector<int>(static_cast<std::size_t>(runs), 1) : design.block;
  const int blocks_before = *std::max_element(blocks.begin(), blocks.end());
  design.point_type.clear();
  design.block.clear();
  for (int c = 0; c < copies; ++c) {
    design.point_type.insert(design.point_type.end(), types.begin(), types.end());
    for (const int b : blocks) design.block.push_back(c * blocks_before + b);
  }
  set_standard_order(design);
}

std::string design_csv_text(const Design& design) {
  const bool blocked = !design.block.empty();
  std::vector<std::string> header{"run", "std_order", "point_type"};
  if (blocked) header.emplace_back("block");
  for (const auto& f : design.factors) header.push_back(f.name);
  for (const auto& f : design.factors) header.push_back(f.name + "_coded");
  for (const auto& d : design.dummy_names) header.push_back(d + "_coded");
  std::vector<int> order = design.run_order;
  if (order.size() != static_cast<std::size_t>(design.runs())) {
    order.resize(static_cast<std::size_t>(design.runs()));
    std::iota(order.begin(), order.end(), 0);
  }
  const Eigen::MatrixXd real = design.real();
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(order[i]);
    std::vector<std::string> row{std::to_string(i + 1), std::to_string(r + 1),
                                 design.point_type[static_cast<std::size_t>(r)]};
    if (blocked) row.push_back(std::to_string(design.block[static_cast<std::size_t>(r)]));
    // Twelve significant digits: 0.55 - 0.45 is 0.10000000000000003 in doubles, and the scene should get 0.1.
    for (Eigen::Index f = 0; f < design.coded.cols(); ++f) row.push_back(fmt::format("{:.12g}", real(r, f)));
    for (Eigen::Index f = 0; f < design.coded.cols(); ++f) row.push_back(support::format_number(design.coded(r, f)));
    for (Eigen::Index d = 0; d < design.dummy_coded.cols(); ++d) row.push_back(support::format_number(design.dummy_coded(r, d)));
    rows.push_back(std::move(row));
  }
  return support::csv_text(header, rows);
}

void write_design_csv(const Design& design, const std::filesystem::path& path) {
  support::write_file_atomically(path, design_csv_text(design));
}

}  // namespace rollsim::calibration
