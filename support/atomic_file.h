#pragma once
// Whole-file writes that a concurrent reader, or a run interrupted half way, never sees half done.
#include <filesystem>
#include <string>
#include <string_view>

namespace rollsim::support {

// The one whole-file write of the project, for callers with an error type of their own (the DEM's and the run's
// OutputError): writes `contents` to "<path>.partial" in the same directory, flushes and fsyncs it (so that after
// a power cut the new name never points at no data), then renames it over `path` (atomic on POSIX). On failure it
// removes the partial file and returns why; "" when the file is in place.
std::string try_write_file_atomically(const std::filesystem::path& path, std::string_view contents);

// The same, creating the parent directory; throws InputError "<file>: <why>" on failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

// A file written whole under the temporary name `partial` (by a library that writes files itself: HDF5) moved over
// `path`, after an fsync of its data; "" when done, else why (the partial file is left for the caller to remove).
std::string try_replace_file(const std::filesystem::path& partial, const std::filesystem::path& path);

// fsync of a file's data (a file a library wrote and closed itself: HDF5's H5Fclose does not sync); "" when done,
// else why.
std::string try_sync_file(const std::filesystem::path& file);

// The whole file as a string; throws InputError naming the file when it cannot be read.
std::string read_text_file(const std::filesystem::path& path);

}  // namespace rollsim::support
