#pragma once
// Reading wall and body meshes (STL ascii or binary, OBJ, PLY, and whatever else assimp reads) into a
// TriangleMesh: scaled to metres, welded, degenerate triangles removed and counted, topology checked.
// Every failure is a MeshLoadError naming the file; malformed input never crashes or hangs the run.
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "dem/geometry/mesh_cleanup.h"
#include "dem/geometry/triangle_mesh.h"

namespace rollsim::dem::geometry {

class MeshLoadError : public std::runtime_error {
 public:
  MeshLoadError(std::filesystem::path file, const std::string& problem)
      : std::runtime_error(file.string() + ": " + problem), file_(std::move(file)) {}
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};
// No file at that path.
class MeshFileMissing : public MeshLoadError { using MeshLoadError::MeshLoadError; };
// Empty, unreadable, truncated, not a mesh, a format assimp does not read, or non-finite coordinates.
class MeshFileUnreadable : public MeshLoadError { using MeshLoadError::MeshLoadError; };
// Read, but nothing left to contact once points, lines and degenerate triangles are gone.
class MeshWithoutTriangles : public MeshLoadError { using MeshLoadError::MeshLoadError; };
// Open, non-manifold or misoriented edges where the caller needs a closed body (mass, a Bullet solid).
class MeshNotClosed : public MeshLoadError { using MeshLoadError::MeshLoadError; };

struct MeshLoadOptions {
  double scale_to_m = 1.0;         // multiplies every coordinate: 1e-3 for a CAD export in mm
  bool require_closed = false;     // MeshNotClosed instead of a warning
  double grid_cell_size_m = 0.0;   // see TriangleGrid; <= 0 chooses
};

struct MeshLoadReport {
  MeshCleanupReport cleanup;                 // welded vertices, removed degenerate and repeated triangles
  std::int32_t non_triangle_faces = 0;       // points and lines in the file, skipped
  std::int32_t open_edges = 0, non_manifold_edges = 0, misoriented_edges = 0;
};

struct LoadedMesh {
  TriangleMesh mesh;
  MeshLoadReport report;
};

// Throws std::invalid_argument for a scale that is not positive and finite, MeshLoadError otherwise.
LoadedMesh load_triangle_mesh(const std::filesystem::path& file, const MeshLoadOptions& options = {});

}  // namespace rollsim::dem::geometry
