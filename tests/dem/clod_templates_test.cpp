// Clod templates by particle replacement (dem/beds/clod_templates.h): the clod surfaces, packing a sphere, an ellipsoid
// and a mesh volume by settling, the packings' properties, and the cache (memory and disk).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "dem/beds/clod_templates.h"
#include "dem/geometry/mass_properties.h"

using namespace rollsim::dem;
using std::numbers::pi;

namespace {

struct PackingCheck {
  double worst_pair_overlap = 0;     // m, largest sphere-sphere overlap
  double worst_outside = 0;          // m, largest distance a sphere pokes out of the surface (centre + r)
  bool centres_inside = true;
};

PackingCheck check_packing(const ClodTemplate& t, const rollsim::dem::geometry::TriangleMesh& surface) {
  PackingCheck c;
  std::vector<rollsim::dem::geometry::SurfacePoint> points;
  for (size_t a = 0; a < t.size(); ++a) {
    c.centres_inside = c.centres_inside && inside_closed_mesh(surface, t.centres[a]);
    points.clear();
    rollsim::dem::geometry::collect_surface_points(surface, t.centres[a], t.radii[a], points, false);
    for (const auto& p : points) c.worst_outside = std::max(c.worst_outside, t.radii[a] - p.distance);
    for (size_t b = a + 1; b < t.size(); ++b)
      c.worst_pair_overlap =
          std::max(c.worst_pair_overlap, t.radii[a] + t.radii[b] - (t.centres[a] - t.centres[b]).norm());
  }
  return c;
}

}  // namespace

TEST(ClodTemplates, SurfacesAreClosedWithTheShapesVolume) {
  const auto sphere = clod_surface(ClodShape::sphere(0.09), 0.005 / 40);
  EXPECT_TRUE(sphere.is_closed());
  const double v = rollsim::dem::geometry::mesh_mass_properties(sphere, 1.0).volume_m3;
  EXPECT_NEAR(v / (4.0 / 3.0 * pi * std::pow(0.045, 3)), 1.0, 0.01);  // inscribed: a little smaller
  const auto ell = clod_surface(ClodShape::ellipsoid(Vec3(0.04, 0.03, 0.025)), 0.005 / 40);
  EXPECT_NEAR(rollsim::dem::geometry::mesh_mass_properties(ell, 1.0).volume_m3 / (4.0 / 3.0 * pi * 0.04 * 0.03 * 0.025),
              1.0, 0.01);
  EXPECT_TRUE(inside_closed_mesh(ell, Vec3(0.039, 0, 0)));
  EXPECT_FALSE(inside_closed_mesh(ell, Vec3(0.041, 0, 0)));
  EXPECT_TRUE(inside_closed_mesh(ell, Vec3(0, 0, -0.0245)));
  EXPECT_FALSE(inside_closed_mesh(ell, Vec3(0, 0.02, 0.02)));
}

TEST(ClodTemplates, SphereClodIsPackedDenselyInsideItsVolume) {
  ClodPackingOptions o;
  const ClodTemplate t = pack_clod_template(ClodShape::sphere(0.05), o);
  const auto surface = clod_surface(t.shape, o.sphere_radius_m / 10);
  const PackingCheck c = check_packing(t, surface);
  std::printf("50 mm clod: %zu spheres of 10 mm in %d rounds, solid fraction %.3f, worst overlap %.2e m, out of the "
              "surface by %.2e m\n",
              t.size(), t.rounds, t.solid_fraction(), c.worst_pair_overlap, c.worst_outside);
  EXPECT_TRUE(c.centres_inside);
  EXPECT_LT(c.worst_pair_overlap, 0.02 * o.sphere_radius_m);
  EXPECT_LT(c.worst_outside, 0.02 * o.sphere_radius_m);
  // a random dense packing of 10 mm spheres in a 50 mm sphere: the wall keeps it well below 0.64
  EXPECT_GT(t.solid_fraction(), 0.40);
  EXPECT_LT(t.solid_fraction(), 0.64);
  EXPECT_LE(t.bounding_radius_m, 0.025 * 1.01);
  // the same seed packs the same template, another seed another one
  const ClodTemplate again = pack_clod_template(ClodShape::sphere(0.05), o);
  EXPECT_EQ(again.centres, t.centres);
  o.seed = 2;
  EXPECT_NE(pack_clod_template(ClodShape::sphere(0.05), o).centres, t.centres);
}

TEST(ClodTemplates, EllipsoidAndMeshVolumesArePacked) {
  ClodPackingOptions o;
  const ClodTemplate e = pack_clod_template(ClodShape::ellipsoid(Vec3(0.04, 0.03, 0.025)), o);
  const PackingCheck ce = check_packing(e, clod_surface(e.shape, o.sphere_radius_m / 10));
  std::printf("ellipsoid clod 80 x 60 x 50 mm: %zu spheres, solid fraction %.3f\n", e.size(), e.solid_fraction());
  EXPECT_TRUE(ce.centres_inside);
  EXPECT_LT(ce.worst_outside, 0.02 * o.sphere_radius_m);
  EXPECT_GT(e.solid_fraction(), 0.40);
  // an irregular clod: a closed STL in mm (a tetrahedron-like wedge), read with assimp
  const auto file = std::filesystem::temp_directory_path() / "rollsim_clod_wedge.stl";
  {
    std::ofstream out(file);
    const double v[5][3] = {{0, 0, 0}, {70, 0, 0}, {0, 60, 0}, {10, 10, 50}, {35, 30, -20}};
    const int f[6][3] = {{0, 1, 3}, {1, 2, 3}, {2, 0, 3}, {0, 4, 1}, {1, 4, 2}, {2, 4, 0}};
    out << "solid wedge\n";
    for (const auto& tri : f) {
      out << " facet normal 0 0 0\n  outer loop\n";
      for (int k : tri) out << "   vertex " << v[k][0] << " " << v[k][1] << " " << v[k][2] << "\n";
      out << "  endloop\n endfacet\n";
    }
    out << "endsolid wedge\n";
  }
  const ClodTemplate m = pack_clod_template(ClodShape::mesh(file, 1e-3), o);
  const PackingCheck cm = check_packing(m, clod_surface(m.shape, 0));
  std::printf("mesh clod: %zu spheres in %.3e m^3, solid fraction %.3f\n", m.size(), m.volume_m3, m.solid_fraction());
  EXPECT_TRUE(cm.centres_inside);
  EXPECT_LT(cm.worst_outside, 0.02 * o.sphere_radius_m);
  EXPECT_GT(m.size(), 20u);
  std::filesystem::remove(file);
}

TEST(ClodTemplates, CacheReusesTemplatesInMemoryAndOnDisk) {
  const auto dir = std::filesystem::temp_directory_path() / "rollsim_clod_cache_test";
  std::filesystem::remove_all(dir);
  ClodPackingOptions o;
  const ClodShape shape = ClodShape::sphere(0.05);
  std::vector<Vec3> first;
  {
    ClodTemplateCache cache(dir);
    const ClodTemplate& a = cache.get(shape, o);
    const ClodTemplate& b = cache.get(shape, o);
    EXPECT_EQ(&a, &b);
    EXPECT_EQ(cache.packed(), 1);
    first = a.centres;
    EXPECT_TRUE(std::filesystem::exists(cache.file_for(a.key)));
  }
  ClodTemplateCache later(dir);
  const ClodTemplate& c = later.get(shape, o);
  EXPECT_EQ(later.packed(), 0);
  EXPECT_EQ(later.loaded(), 1);
  EXPECT_EQ(c.centres, first);  // bit for bit
  // other options are another template
  o.sphere_radius_m = 0.006;
  later.get(shape, o);
  EXPECT_EQ(later.packed(), 1);
  std::filesystem::remove_all(dir);
}

// A library (data/clod_templates/) is read before the cache's own folder and never written: a template it holds is
// not packed, not copied into the cache, and wins over the cache's file of the same key; one it lacks is packed
// into the cache as without a library; a library file that holds another template is passed over.
TEST(ClodTemplates, ALibraryIsReadFirstAndNeverWritten) {
  const auto root = std::filesystem::temp_directory_path() / "rollsim_clod_library_test";
  std::filesystem::remove_all(root);
  const auto library = root / "library", cache_dir = root / "cache";
  ClodPackingOptions o;
  const ClodShape shape = ClodShape::sphere(0.05);
  std::vector<Vec3> shipped;
  {
    ClodTemplateCache maker(library);  // the library is made as a cache is filled
    shipped = maker.get(shape, o).centres;
  }
  ClodTemplateCache cache(cache_dir, library);
  const ClodTemplate& t = cache.get(shape, o);
  EXPECT_EQ(cache.from_library(), 1);
  EXPECT_EQ(cache.packed(), 0);
  EXPECT_EQ(cache.loaded(), 0);
  EXPECT_EQ(t.centres, shipped);
  EXPECT_FALSE(std::filesystem::exists(cache_dir));  // nothing written where nothing was packed
  // a template the library lacks is packed into the cache, not the library
  ClodPackingOptions other = o;
  other.seed = 2;
  const ClodTemplate& u = cache.get(shape, other);
  EXPECT_EQ(cache.packed(), 1);
  EXPECT_TRUE(std::filesystem::exists(cache.file_for(u.key)));
  std::size_t library_files = 0;
  for (const auto& e : std::filesystem::directory_iterator(library)) library_files += e.path().extension() == ".h5";
  EXPECT_EQ(library_files, 1u);
  // the library's file wins over the cache's file of the same key: here the cache's holds the seed-2 spheres
  std::filesystem::copy_file(cache.file_for(u.key), cache.file_for(t.key));
  ClodTemplateCache both(cache_dir, library);
  EXPECT_EQ(both.get(shape, o).centres, shipped);
  EXPECT_EQ(both.from_library(), 1);
  // a library file under the name of another key (stale, or renamed by hand) is passed over: the cache's file is
  // read instead, and it too holds the wrong key, so the template is packed again
  std::filesystem::copy_file(cache.file_for(u.key), library / cache.file_for(t.key).filename(),
                             std::filesystem::copy_options::overwrite_existing);
  ClodTemplateCache stale(cache_dir, library);
  EXPECT_EQ(stale.get(shape, o).centres, shipped);  // packing is deterministic for a seed on one build
  EXPECT_EQ(stale.from_library(), 0);
  EXPECT_EQ(stale.loaded(), 0);
  EXPECT_EQ(stale.packed(), 1);
  std::filesystem::remove_all(root);
}

TEST(ClodTemplates, PlacedClodsAreBondedOrRigid) {
  ClodPackingOptions o;
  ClodTemplateCache cache;
  const ClodTemplate& t = cache.get(ClodShape::sphere(0.05), o);
  State s;
  const Quat q(Eigen::AngleAxisd(1.0, Vec3(0, 1, 1).normalized()));
  EXPECT_EQ(add_clod(s, t, Vec3(0.1, 0.1, 0.1), q, 0, 2680.0, 0, 0, ClodKind::Bonded), -1);
  const auto c = add_clod(s, t, Vec3(0.3, 0.1, 0.1), q, 0, 2680.0, 1, static_cast<ParticleId>(t.size()),
                          ClodKind::Rigid);
  EXPECT_EQ(c, 0);
  ASSERT_EQ(s.particles.size(), 2 * t.size());
  for (size_t k = 0; k < t.size(); ++k) {
    EXPECT_LT((s.particles.position[k] - (Vec3(0.1, 0.1, 0.1) + q * t.centres[k])).norm(), 1e-15);
    EXPECT_EQ(s.particles.body[k], 0);
    EXPECT_EQ(s.particles.clump[k], -1);
    EXPECT_EQ(s.particles.clump[t.size() + k], 0);
  }
  EXPECT_NEAR(s.clumps.mass[0], t.solid_volume_m3() * 2680.0, 1e-12);
}
