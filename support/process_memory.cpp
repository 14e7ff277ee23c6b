#include "support/process_memory.h"

#include <fstream>
#include <sstream>
#include <string>

namespace rollsim::support {

namespace {

// A "Name:   1234 kB" line of /proc/self/status, in bytes.
std::optional<std::size_t> status_kB(const std::string& name) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.compare(0, name.size() + 1, name + ":") != 0) continue;
    std::istringstream fields(line.substr(name.size() + 1));
    std::size_t kB = 0;
    if (fields >> kB) return kB * 1024;
    return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::size_t> resident_bytes() { return status_kB("VmRSS"); }
std::optional<std::size_t> peak_resident_bytes() { return status_kB("VmHWM"); }

bool reset_peak_resident() {
  std::ofstream out("/proc/self/clear_refs");
  if (!out) return false;
  out << "5";  // 5: reset the peak resident set size (proc(5))
  out.flush();
  return static_cast<bool>(out);
}

}  // namespace rollsim::support
