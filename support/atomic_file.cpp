#include "support/atomic_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

#include "support/input_error.h"

namespace rollsim::support {

namespace {

std::string errno_text(int error) { return std::strerror(error); }

}  // namespace

// through a descriptor of its own
std::string try_sync_file(const std::filesystem::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return "cannot open " + file.filename().string() + " to sync it: " + errno_text(errno);
  const bool synced = ::fsync(fd) == 0;
  const int error = errno;
  ::close(fd);
  return synced ? "" : "cannot sync " + file.filename().string() + ": " + errno_text(error);
}

std::string try_write_file_atomically(const std::filesystem::path& path, std::string_view contents) {
  std::filesystem::path partial = path;
  partial += ".partial";
  const int fd = ::open(partial.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return "cannot create " + partial.filename().string() + ": " + errno_text(errno);
  std::size_t written = 0;
  std::string why;
  while (written < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      why = "write failed: " + errno_text(errno);
      break;
    }
    written += static_cast<std::size_t>(n);
  }
  if (why.empty() && ::fsync(fd) != 0) why = "cannot sync " + partial.filename().string() + ": " + errno_text(errno);
  if (::close(fd) != 0 && why.empty()) why = "write failed: " + errno_text(errno);
  if (why.empty() && std::rename(partial.c_str(), path.c_str()) != 0)
    why = "cannot rename " + partial.filename().string() + " into place: " + errno_text(errno);
  if (!why.empty()) ::unlink(partial.c_str());
  return why;
}

void write_file_atomically(const std::filesystem::path& path, std::string_view contents) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  if (const std::string why = try_write_file_atomically(path, contents); !why.empty())
    throw InputError(fmt::format("{}: {}", path.string(), why));
}

std::string try_replace_file(const std::filesystem::path& partial, const std::filesystem::path& path) {
  if (std::string why = try_sync_file(partial); !why.empty()) return why;
  if (std::rename(partial.c_str(), path.c_str()) != 0)
    return "cannot rename " + partial.filename().string() + " into place: " + errno_text(errno);
  return "";
}

std::string read_text_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open for reading", path.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace rollsim::support
