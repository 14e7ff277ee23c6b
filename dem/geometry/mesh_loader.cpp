#include "dem/geometry/mesh_loader.h"

#include <spdlog/spdlog.h>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <system_error>

namespace rollsim::dem::geometry {

namespace {

std::string edge_summary(const TriangleMesh& m) {
  return std::to_string(m.open_edge_count()) + " open, " + std::to_string(m.non_manifold_edge_count()) +
         " non-manifold and " + std::to_string(m.misoriented_edge_count()) + " misoriented edges";
}

// An ASCII STL cut short (a copy or a download that stopped) reads as the facets before the cut, with no
// error from assimp: a wall silently missing its end. True for a file that starts with "solid", is not a
// binary STL (whose size is 84 + 50 x its triangle count) and has no "endsolid" in its last 1 KiB.
bool is_cut_ascii_stl(const std::filesystem::path& file, std::uintmax_t size) {
  std::ifstream in(file, std::ios::binary);
  std::string head(84, '\0');
  in.read(head.data(), 84);
  head.resize(static_cast<std::size_t>(in.gcount()));
  const std::size_t first = head.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || head.compare(first, 5, "solid") != 0) return false;
  if (head.size() == 84) {
    std::uint32_t triangles = 0;
    for (int b = 3; b >= 0; --b) triangles = (triangles << 8) | static_cast<unsigned char>(head[80 + static_cast<std::size_t>(b)]);
    if (size == 84 + 50 * static_cast<std::uintmax_t>(triangles)) return false;  // a binary STL named "solid ..."
  }
  const std::uintmax_t tail = std::min<std::uintmax_t>(size, 1024);
  std::string end(static_cast<std::size_t>(tail), '\0');
  in.clear();
  in.seekg(static_cast<std::streamoff>(size - tail));
  in.read(end.data(), static_cast<std::streamsize>(tail));
  return end.find("endsolid") == std::string::npos;
}

}  // namespace

LoadedMesh load_triangle_mesh(const std::filesystem::path& file, const MeshLoadOptions& options) {
  if (!(options.scale_to_m > 0.0) || !std::isfinite(options.scale_to_m))
    throw std::invalid_argument("mesh scale must be positive and finite");
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw MeshFileMissing(file, "no such file");
  if (std::filesystem::is_directory(file, ec)) throw MeshFileUnreadable(file, "is a directory, not a mesh file");
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) throw MeshFileUnreadable(file, "cannot be read (" + ec.message() + ")");
  if (size == 0) throw MeshFileUnreadable(file, "file is empty");
  if (!std::ifstream(file, std::ios::binary)) throw MeshFileUnreadable(file, "cannot be opened for reading");
  std::string extension = file.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".stl" && is_cut_ascii_stl(file, size))
    throw MeshFileUnreadable(file, "ASCII STL cut short: no 'endsolid' at its end");

  // ValidateDataStructure rejects out-of-range indices and the like before we touch the data;
  // PreTransformVertices bakes node transforms (OBJ groups, PLY) into one frame.
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                           aiProcess_PreTransformVertices | aiProcess_ValidateDataStructure);
  if (scene == nullptr) throw MeshFileUnreadable(file, std::string("not a readable mesh: ") + importer.GetErrorString());
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 || scene->mNumMeshes == 0)
    throw MeshWithoutTriangles(file, "contains no mesh");

  LoadedMesh out;
  std::vector<Vec3> vertices;
  std::vector<Triangle> triangles;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (mesh == nullptr || mesh->mVertices == nullptr) continue;
    const std::int32_t base = static_cast<std::int32_t>(vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      vertices.emplace_back(options.scale_to_m * p.x, options.scale_to_m * p.y, options.scale_to_m * p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) {
        ++out.report.non_triangle_faces;
        continue;
      }
      Triangle t{};
      bool in_range = true;
      for (int k = 0; k < 3; ++k) {
        in_range = in_range && face.mIndices[k] < mesh->mNumVertices;
        t[static_cast<std::size_t>(k)] = base + static_cast<std::int32_t>(face.mIndices[k]);
      }
      if (!in_range) throw MeshFileUnreadable(file, "a face refers to a vertex that does not exist");
      triangles.push_back(t);
    }
  }
  const std::size_t read = triangles.size();
  try {
    out.report.cleanup = clean_triangle_soup(vertices, triangles);
  } catch (const std::invalid_argument& e) {
    throw MeshFileUnreadable(file, e.what());
  }
  if (triangles.empty())
    throw MeshWithoutTriangles(file, "no triangles (" + std::to_string(read) + " read, " +
                                         std::to_string(out.report.cleanup.degenerate_triangles) + " degenerate, " +
                                         std::to_string(out.report.non_triangle_faces) + " points or lines)");
  out.mesh = TriangleMesh(std::move(vertices), std::move(triangles), options.grid_cell_size_m);
  out.report.open_edges = out.mesh.open_edge_count();
  out.report.non_manifold_edges = out.mesh.non_manifold_edge_count();
  out.report.misoriented_edges = out.mesh.misoriented_edge_count();

  if (out.report.cleanup.degenerate_triangles > 0 || out.report.cleanup.duplicate_triangles > 0)
    spdlog::warn("{}: removed {} degenerate and {} repeated triangles", file.string(),
                 out.report.cleanup.degenerate_triangles, out.report.cleanup.duplicate_triangles);
  if (!out.mesh.is_closed()) {
    if (options.require_closed) throw MeshNotClosed(file, "the mesh must be closed but has " + edge_summary(out.mesh));
    spdlog::warn("{}: not a closed surface ({}); fine for a wall, not for a body's mass", file.string(),
                 edge_summary(out.mesh));
  }
  return out;
}

}  // namespace rollsim::dem::geometry
