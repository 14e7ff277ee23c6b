#pragma once
// Errors of the DEM's file input and output. Both carry the file (and, for input, the line) so the
// message a user sees says where to look without a debugger.
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace rollsim::dem::io {

// A file that cannot be read as what it claims to be: missing, malformed or inconsistent.
// what() reads "FILE:LINE: REASON" (or "FILE: REASON" when no line applies, line() == 0).
class InputError : public std::runtime_error {
 public:
  InputError(std::filesystem::path file, std::size_t line, const std::string& reason);

  const std::filesystem::path& file() const noexcept { return file_; }
  std::size_t line() const noexcept { return line_; }  // 1-based; 0 when the error is not about one line
  const std::string& reason() const noexcept { return reason_; }

 private:
  std::filesystem::path file_;
  std::size_t line_;
  std::string reason_;
};

// A file that cannot be written (or an output file that cannot be read back).
// what() reads "FILE: REASON".
class OutputError : public std::runtime_error {
 public:
  OutputError(std::filesystem::path file, const std::string& reason);

  const std::filesystem::path& file() const noexcept { return file_; }

 private:
  std::filesystem::path file_;
};

}  // namespace rollsim::dem::io
