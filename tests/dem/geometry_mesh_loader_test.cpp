// Loading meshes through assimp: STL (binary and ascii), OBJ and PLY scaled to metres, and a clear
// MeshLoadError naming the file for every kind of bad input (truncated, empty, not a mesh, open).
#include <gtest/gtest.h>
#include <spdlog/spdlog.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "dem/geometry/mass_properties.h"
#include "dem/geometry/mesh_loader.h"
#include "dem/geometry/shape_tessellation.h"

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>
#endif

namespace rollsim::dem::geometry {
namespace {

namespace fs = std::filesystem;

// A scratch folder per test, removed afterwards.
class GeometryMeshLoader : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("rollsim_mesh_loader_" + std::string(info->name()) + "_" +
                                        std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& bytes) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  fs::path dir_;
};

// A 20 mm cube centred on (100, 0, 0) mm as triangle soup, outward, as a CAD export in mm would be.
std::vector<std::array<Vec3, 3>> cube_soup_mm() {
  const TriangleMesh cube = tessellate(Box(Vec3::Constant(10.0)));
  std::vector<std::array<Vec3, 3>> soup;
  for (const Triangle& t : cube.triangles()) {
    std::array<Vec3, 3> tri;
    for (int k = 0; k < 3; ++k) tri[static_cast<size_t>(k)] = cube.vertices()[static_cast<size_t>(t[static_cast<size_t>(k)])] + Vec3(100, 0, 0);
    soup.push_back(tri);
  }
  return soup;
}

std::string binary_stl(const std::vector<std::array<Vec3, 3>>& soup, std::uint32_t claimed_count) {
  std::string s(80, ' ');
  s.replace(0, 12, "rollsim test");
  const auto put = [&s](const void* p, size_t n) { s.append(static_cast<const char*>(p), n); };
  put(&claimed_count, 4);
  for (const auto& tri : soup) {
    const Vec3 n = (tri[1] - tri[0]).cross(tri[2] - tri[0]).normalized();
    for (int k = 0; k < 3; ++k) {
      const float f = static_cast<float>(n[k]);
      put(&f, 4);
    }
    for (const Vec3& v : tri)
      for (int k = 0; k < 3; ++k) {
        const float f = static_cast<float>(v[k]);
        put(&f, 4);
      }
    const std::uint16_t attribute = 0;
    put(&attribute, 2);
  }
  return s;
}

std::string ascii_stl(const std::vector<std::array<Vec3, 3>>& soup) {
  std::string s = "solid cube\n";
  for (const auto& tri : soup) {
    s += "facet normal 0 0 0\n outer loop\n";
    for (const Vec3& v : tri) s += "  vertex " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + "\n";
    s += " endloop\nendfacet\n";
  }
  return s + "endsolid cube\n";
}

// The same cube as OBJ with quads (assimp triangulates them); drop_face leaves the top open.
std::string cube_obj(bool drop_top) {
  std::string s = "# cube\n";
  for (int i = 0; i < 8; ++i)
    s += "v " + std::to_string((i & 1) ? 10 : -10) + " " + std::to_string((i & 2) ? 10 : -10) + " " +
         std::to_string((i & 4) ? 10 : -10) + "\n";
  s += "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";  // -z, +z, -y, +y, -x, +x
  if (drop_top) s.erase(s.find("f 5 6 8 7\n"), 10);
  return s;
}

template <class Error>
void expect_error_naming(const fs::path& file, const MeshLoadOptions& options = {}) {
  try {
    load_triangle_mesh(file, options);
    ADD_FAILURE() << "no error for " << file;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    EXPECT_EQ(e.file(), file);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong error type for " << file << ": " << e.what();
  }
}

void expect_unit_cube_of_20_mm(const LoadedMesh& m) {
  EXPECT_TRUE(m.mesh.is_closed());
  EXPECT_EQ(m.mesh.vertices().size(), 8u);
  EXPECT_EQ(m.mesh.triangle_count(), 12);
  const MassProperties mass = mesh_mass_properties(m.mesh, 1000.0);
  EXPECT_NEAR(mass.volume_m3, 8e-6, 1e-12);
  EXPECT_NEAR(mass.centre_of_mass_m.x(), 0.1, 1e-9);
}

TEST_F(GeometryMeshLoader, BinaryAndAsciiStlInMillimetres) {
  const auto soup = cube_soup_mm();
  const MeshLoadOptions mm{.scale_to_m = 1e-3, .require_closed = true};
  expect_unit_cube_of_20_mm(load_triangle_mesh(write("cube.stl", binary_stl(soup, 12)), mm));
  expect_unit_cube_of_20_mm(load_triangle_mesh(write("cube_ascii.stl", ascii_stl(soup)), mm));
}

TEST_F(GeometryMeshLoader, ObjQuadsAndPly) {
  const MeshLoadOptions mm{.scale_to_m = 1e-3};
  const LoadedMesh obj = load_triangle_mesh(write("cube.obj", cube_obj(false)), mm);
  EXPECT_TRUE(obj.mesh.is_closed());
  EXPECT_EQ(obj.mesh.triangle_count(), 12);
  EXPECT_NEAR(mesh_mass_properties(obj.mesh, 1.0).volume_m3, 8e-6, 1e-12);
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";
  const LoadedMesh tet = load_triangle_mesh(write("tet.ply", ply));
  EXPECT_TRUE(tet.mesh.is_closed());
  EXPECT_NEAR(mesh_mass_properties(tet.mesh, 1.0).volume_m3, 1.0 / 6.0, 1e-7);
}

TEST_F(GeometryMeshLoader, OpenEdgesAreReportedOrRefused) {
  const fs::path open = write("open_box.obj", cube_obj(true));
  const LoadedMesh m = load_triangle_mesh(open);  // a warning only: fine as a wall
  EXPECT_EQ(m.report.open_edges, 4);
  EXPECT_FALSE(m.mesh.is_closed());
  expect_error_naming<MeshNotClosed>(open, {.require_closed = true});
}

TEST_F(GeometryMeshLoader, DegenerateTrianglesAreRemovedAndCounted) {
  auto soup = cube_soup_mm();
  soup.push_back({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)});      // collinear
  soup.push_back({Vec3(5, 5, 5), Vec3(5, 5, 5), Vec3(6, 5, 5)});      // repeated corner
  const LoadedMesh m = load_triangle_mesh(write("sliver.stl", binary_stl(soup, 14)), {.scale_to_m = 1e-3});
  EXPECT_EQ(m.report.cleanup.degenerate_triangles, 2);
  EXPECT_TRUE(m.mesh.is_closed());
  // Nothing but degenerate triangles: no triangles left at all.
  const fs::path flat = write("flat.stl", binary_stl({{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)}}, 1));
  expect_error_naming<MeshWithoutTriangles>(flat);
}

TEST_F(GeometryMeshLoader, MalformedFilesGiveClearErrors) {
  expect_error_naming<MeshFileMissing>(dir_ / "no_such_roller.stl");
  expect_error_naming<MeshFileUnreadable>(write("empty.stl", ""));
  expect_error_naming<MeshFileUnreadable>(write("notes.stl", "This is a text file about rollers, not a mesh.\n"));
  expect_error_naming<MeshFileUnreadable>(write("notes.txt", "v 1 2 3\nnot a mesh at all\n"));
  expect_error_naming<MeshFileUnreadable>(dir_);
  // Binary STL whose header promises 12 facets but holds 5.
  const auto soup = cube_soup_mm();
  expect_error_naming<MeshFileUnreadable>(
      write("truncated.stl", binary_stl(std::vector<std::array<Vec3, 3>>(soup.begin(), soup.begin() + 5), 12)));
  EXPECT_THROW(load_triangle_mesh(write("ok.stl", binary_stl(soup, 12)), {.scale_to_m = 0.0}), std::invalid_argument);
}

TEST_F(GeometryMeshLoader, EveryTruncationFailsCleanlyOrLoads) {
  // Cut a binary and an ascii STL and an OBJ at many lengths: each cut either loads or throws a
  // MeshLoadError; nothing crashes, hangs or throws anything else. (The open-edge warnings of the cuts
  // that load are expected: keep them out of the log.)
  const auto level = spdlog::get_level();
  spdlog::set_level(spdlog::level::err);
  const auto soup = cube_soup_mm();
  const std::string files[] = {binary_stl(soup, 12), ascii_stl(soup), cube_obj(false)};
  const char* names[] = {"cut.stl", "cut_ascii.stl", "cut.obj"};
  int loaded = 0, refused = 0;
  for (int f = 0; f < 3; ++f) {
    const std::string& full = files[f];
    for (size_t n = 0; n < full.size(); n += 1 + full.size() / 60) {
      const fs::path p = write(names[f], full.substr(0, n));
#if defined(__SANITIZE_ADDRESS__)
      // assimp 5.2's ascii STL reader leaks the mesh it was building when it rejects a cut file
      // (assimp/assimp#5946): theirs, about 1 kB once per failed scene load, so not reported here.
      std::optional<__lsan::ScopedDisabler> assimp_leak;
      if (f == 1) assimp_leak.emplace();
#endif
      try {
        load_triangle_mesh(p);
        ++loaded;
      } catch (const MeshLoadError& e) {
        EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos);
        ++refused;
      }
    }
  }
  spdlog::set_level(level);
  EXPECT_GT(refused, 60);
  EXPECT_GT(loaded, 0);  // a cut OBJ still holds whole faces (a cut ascii STL is refused: no endsolid)
}

}  // namespace
}  // namespace rollsim::dem::geometry
