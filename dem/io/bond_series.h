#pragma once
// Broken-bond counts in a run's HDF5 file: the series /series/bonds, one row per call (a run calls it every
// step while it has bonds), columns time_s, step, broken_in_step, broken_total, intact.
// docs/output-format.md describes the series.
#include "dem/io/hdf5_run_writer.h"
#include "dem/state.h"

namespace rollsim::dem::io {

inline constexpr const char* kBondSeries = "bonds";

// Appends the row of the state's last step (the writer buffers rows; see Hdf5RunWriterOptions).
void append_bond_series_row(Hdf5RunWriter& writer, const State& state);

}  // namespace rollsim::dem::io
