// Hostile mesh files (tests/hostile/meshes/, also the fuzzer's seed corpus, tools/fuzz.sh): empty, a header
// only, truncated binary and ASCII STL, a triangle count beyond the data, garbage, NaN and huge coordinates,
// only degenerate triangles, a non-manifold fan. Each ends in a MeshLoadError of its class that names the
// file, never a crash or a hang (a cut ASCII STL too: assimp alone reads the facets before the cut). The
// non-manifold fan and the single triangle of 3e38 mm load as open walls (with their edges counted) and are
// refused where a closed body is needed.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "dem/geometry/mesh_loader.h"

using namespace rollsim::dem::geometry;
namespace fs = std::filesystem;

namespace {

const fs::path kMeshes = fs::path(ROLLSIM_SOURCE_DIR) / "tests" / "hostile" / "meshes";

enum class Expect { Unreadable, NoTriangles, NotClosed };

const std::map<std::string, Expect> kExpected = {
    {"empty.stl", Expect::Unreadable},           {"header_only.stl", Expect::Unreadable},
    {"truncated_binary.stl", Expect::Unreadable}, {"count_beyond_data.stl", Expect::Unreadable},
    {"truncated_ascii.stl", Expect::Unreadable},  {"garbage.stl", Expect::Unreadable},
    {"nan_vertex.stl", Expect::Unreadable},       {"huge_coordinates.stl", Expect::NotClosed},
    {"all_degenerate.stl", Expect::NoTriangles},  {"non_manifold.stl", Expect::NotClosed},
};

}  // namespace

TEST(HostileMesh, EveryHostileMeshEndsInAnErrorOfItsClassNamingTheFile) {
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(kMeshes)) {
    const std::string name = entry.path().filename().string();
    ++files;
    const auto it = kExpected.find(name);
    ASSERT_NE(it, kExpected.end()) << name << ": a corpus file without an expected outcome";
    MeshLoadOptions closed;
    closed.require_closed = true;
    try {
      (void)load_triangle_mesh(entry.path(), closed);
      ADD_FAILURE() << name << ": loaded";
    } catch (const MeshLoadError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
      switch (it->second) {
        case Expect::Unreadable: EXPECT_NE(dynamic_cast<const MeshFileUnreadable*>(&e), nullptr) << e.what(); break;
        case Expect::NoTriangles: EXPECT_NE(dynamic_cast<const MeshWithoutTriangles*>(&e), nullptr) << e.what(); break;
        case Expect::NotClosed: EXPECT_NE(dynamic_cast<const MeshNotClosed*>(&e), nullptr) << e.what(); break;
      }
    }
  }
  EXPECT_EQ(files, kExpected.size());
}

TEST(HostileMesh, NonManifoldFanAndHugeTriangleLoadAsOpenWallsWithTheirEdgesCounted) {
  const LoadedMesh fan = load_triangle_mesh(kMeshes / "non_manifold.stl");
  EXPECT_EQ(fan.mesh.triangle_count(), 3);
  EXPECT_EQ(fan.report.non_manifold_edges, 1);
  const LoadedMesh huge = load_triangle_mesh(kMeshes / "huge_coordinates.stl", {.scale_to_m = 1e-3});
  EXPECT_EQ(huge.mesh.triangle_count(), 1);
  EXPECT_EQ(huge.report.open_edges, 3);
}
