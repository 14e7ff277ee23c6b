// libFuzzer target: the mesh loader (dem/geometry/mesh_loader.h: assimp, then weld, clean-up and topology) on
// arbitrary bytes, written to a temporary file with an .stl name (assimp picks ASCII or binary STL by the
// content). Every input must load or end in a MeshLoadError: no crash, no sanitizer report, no hang. Fuzzed by
// tools/fuzz.sh; the normal build replays its corpus through it (replay_main.cpp).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "dem/geometry/mesh_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("rollsim_mesh_fuzz." + std::to_string(::getpid()) + ".stl");
  if (std::FILE* f = std::fopen(file.c_str(), "wb")) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  } else {
    return 0;
  }
  try {
    rollsim::dem::geometry::MeshLoadOptions options;
    options.require_closed = size % 2 == 1;  // both paths: walls (open allowed) and closed bodies
    (void)rollsim::dem::geometry::load_triangle_mesh(file, options);
  } catch (const rollsim::dem::geometry::MeshLoadError&) {
    // the expected end of a bad mesh
  }
  return 0;
}
