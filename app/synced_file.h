#pragma once
// Small files written so that a kill or a crash never leaves half of one: the text is written, flushed and
// synced to disk before the call returns (and, atomically, under a temporary name renamed into place).
#include <filesystem>
#include <string>

namespace rollsim::app {

// Creates or truncates `file`, writes `text`, syncs. Throws dem::io::OutputError (the file may be partial).
void write_file_synced(const std::filesystem::path& file, const std::string& text);

// Writes `text` to <file>.partial (synced), then renames it to `file`: readers see the old file or the new
// one, never a part. Throws dem::io::OutputError (and leaves no .partial behind).
void write_file_atomically(const std::filesystem::path& file, const std::string& text);

}  // namespace rollsim::app
