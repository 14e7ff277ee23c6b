#pragma once
// Clod templates by particle replacement, as the paper builds its clods: the clod volume (a sphere, an
// ellipsoid or a closed mesh read with assimp) is packed with elementary spheres by settling them into it, and
// the packing is kept as a template in the clod's own frame (origin at the volume's centroid). A template is
// then placed, turned, as many times as a bed needs, and its spheres are bonded (a breakable clod) or made a
// rigid clump. Templates are cached by everything that defines them, in memory and optionally on disk (one HDF5
// file each), so a large bed packs each clod size once, and a later run not at all.
//
// Packing (EDEM's "particle factory above the volume, low restitution, higher gravity"): rounds of random
// sequential addition into the free space of the volume, each followed by settling under `gravity_m_s2` with
// stiff, frictionless, strongly damped spheres confined by the volume's surface as a wall; rounds stop when one
// adds fewer than 2 % more spheres. Deterministic for a seed.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "dem/state.h"
#include "dem/types.h"

namespace rollsim::dem {

struct ClodShape {
  enum class Kind { Sphere, Ellipsoid, Mesh } kind = Kind::Sphere;
  Vec3 semi_axes_m = Vec3::Constant(0.045);  // Sphere: the radius three times; Ellipsoid: a, b, c
  std::filesystem::path mesh_file;            // Mesh: a closed mesh (STL, OBJ, PLY, ...)
  double mesh_scale_to_m = 1.0;               // Mesh: 1e-3 for a file in mm

  static ClodShape sphere(double diameter_m);
  static ClodShape ellipsoid(const Vec3& semi_axes_m);
  static ClodShape mesh(const std::filesystem::path& file, double scale_to_m = 1.0);
  std::string describe() const;
};

struct ClodPackingOptions {
  double sphere_radius_m = 0.005;   // the elementary sphere (10 mm in the paper)
  std::uint64_t seed = 1;
  // the packing run only (the clod's own material is set when it is placed)
  double gravity_m_s2 = 98.1;       // 10 g: a denser packing, as in the paper
  double restitution = 0.2;
  double shear_modulus_Pa = 2e7;    // stiffer than soil: overlaps of about 1 % of a radius at 10 g
  double poisson_ratio = 0.3;
  double density_kg_m3 = 2680.0;
  double settle_time_s = 0.3;       // per round at most (it ends once nothing moves faster than 1 cm/s)
  int max_rounds = 8;
  double surface_chord_m = 0.0;     // Sphere/Ellipsoid: how far the surface mesh may lie inside; 0: radius / 10
};

struct ClodTemplate {
  ClodShape shape;
  std::vector<Vec3> centres;    // m, clod frame (origin at the volume's centroid)
  std::vector<double> radii;    // m
  double volume_m3 = 0.0;       // of the clod volume (a sphere's or ellipsoid's own, or the mesh's)
  double bounding_radius_m = 0.0;  // farthest sphere surface from the origin
  int rounds = 0;               // packing rounds run
  std::string key;              // what the cache knows it by

  size_t size() const { return centres.size(); }
  double solid_volume_m3() const;  // sum of the sphere volumes
  double solid_fraction() const { return solid_volume_m3() / volume_m3; }
};

// The closed surface of a clod shape in the clod frame (centroid at the origin): an icosphere, scaled for an
// ellipsoid, or the loaded mesh shifted to its centroid. Throws geometry::MeshLoadError for a bad mesh file.
geometry::TriangleMesh clod_surface(const ClodShape& shape, double chord_tolerance_m);

// Whether x lies inside a closed mesh (ray parity).
bool inside_closed_mesh(const geometry::TriangleMesh& mesh, const Vec3& x);

// Packs a template (this runs a small DEM simulation; see above).
ClodTemplate pack_clod_template(const ClodShape& shape, const ClodPackingOptions& options);

class ClodTemplateCache {
 public:
  // directory: where templates are kept between runs (created if missing); empty: in memory only.
  // library: a folder of templates made once and shipped (data/clod_templates/), read and never written; a
  // template found there is used before the directory's, so every build and machine places the same spheres
  // (a packing's bits depend on the build's floating-point options) and none packs what the library holds.
  explicit ClodTemplateCache(std::filesystem::path directory = {}, std::filesystem::path library = {})
      : directory_(std::move(directory)), library_(std::move(library)) {}
  // The template for shape and options: from memory, else from the library, else from the directory, else
  // packed (and stored in the directory).
  const ClodTemplate& get(const ClodShape& shape, const ClodPackingOptions& options);
  int packed() const { return packed_; }                  // templates packed by this cache
  int loaded() const { return loaded_; }                  // templates read from the directory
  int from_library() const { return from_library_; }      // templates read from the library
  // The file a template is kept in (directory / "clod_<hash>.h5"); the library names its files the same way.
  std::filesystem::path file_for(const std::string& key) const;

 private:
  std::filesystem::path directory_, library_;
  std::map<std::string, ClodTemplate> templates_;
  int packed_ = 0, loaded_ = 0, from_library_ = 0;
};

std::string clod_template_key(const ClodShape& shape, const ClodPackingOptions& options);

// Writes / reads one template as a run file (one snapshot; the key in the metadata).
void write_clod_template(const std::filesystem::path& file, const ClodTemplate& t);
ClodTemplate read_clod_template(const std::filesystem::path& file);

enum class ClodKind { Bonded, Rigid };

// Adds a template's spheres at a pose (x_world = position + orientation x_clod) as one clod: body id `body`,
// material `material` of density `density_kg_m3`, particle ids from first_id. Bonded: the spheres are free and
// the law's bond part bonds them at its formation time; Rigid: they become one clump. Returns the clump index
// (Rigid) or -1.
std::int32_t add_clod(State& state, const ClodTemplate& t, const Vec3& position, const Quat& orientation,
                      std::int32_t material, double density_kg_m3, std::int32_t body, ParticleId first_id,
                      ClodKind kind);

}  // namespace rollsim::dem
