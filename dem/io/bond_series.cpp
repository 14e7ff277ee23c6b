#include "dem/io/bond_series.h"

#include <array>
#include <string>

namespace rollsim::dem::io {

void append_bond_series_row(Hdf5RunWriter& writer, const State& state) {
  static const std::array<std::string, 5> columns = {"time_s", "step", "broken_in_step", "broken_total", "intact"};
  const BondList& b = state.bonds;
  const std::array<double, 5> row = {state.time_s, static_cast<double>(state.step), static_cast<double>(b.broken_last),
                                     static_cast<double>(b.broken_total), static_cast<double>(b.size())};
  writer.append_series_row(kBondSeries, columns, row);
}

}  // namespace rollsim::dem::io
