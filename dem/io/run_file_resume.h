#pragma once
// Reopening a run file to go on writing it after a resume from a checkpoint: the file is rewritten with its
// first `snapshots` snapshots and the first rows of each series (as many as the checkpoint counted), so
// that what the killed run wrote after its checkpoint is dropped and nothing is written twice or lost.
//
// Crash safety: the old file is first renamed to <file>.before_resume and only removed once the new one
// holds the kept part, flushed. A resume cut short leaves <file>.before_resume, which the next resume
// takes as the source again.
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>

#include "dem/io/hdf5_run_writer.h"

namespace rollsim::dem::io {

// Throws InputError when the file (or <file>.before_resume) holds fewer snapshots or rows than asked:
// then it is not the file the checkpoint was written with.
Hdf5RunWriter resume_run_file(const std::filesystem::path& file, std::size_t snapshots,
                              const std::map<std::string, std::size_t>& series_rows,
                              Hdf5RunWriterOptions options = {});

}  // namespace rollsim::dem::io
