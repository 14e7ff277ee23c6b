#include "dem/beds/clod_templates.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <stdexcept>

#include "dem/neighbors/cell_grid.h"
#include "dem/contact/contact_kernels.h"
#include "dem/geometry/mass_properties.h"
#include "dem/geometry/mesh_loader.h"
#include "dem/io/hdf5_run_reader.h"
#include "dem/io/hdf5_run_writer.h"
#include "dem/simulation.h"
#include "support/atomic_file.h"

namespace rollsim::dem {

ClodShape ClodShape::sphere(double diameter_m) {
  ClodShape s;
  s.kind = Kind::Sphere;
  s.semi_axes_m = Vec3::Constant(0.5 * diameter_m);
  return s;
}

ClodShape ClodShape::ellipsoid(const Vec3& semi_axes_m) {
  ClodShape s;
  s.kind = Kind::Ellipsoid;
  s.semi_axes_m = semi_axes_m;
  return s;
}

ClodShape ClodShape::mesh(const std::filesystem::path& file, double scale_to_m) {
  ClodShape s;
  s.kind = Kind::Mesh;
  s.mesh_file = file;
  s.mesh_scale_to_m = scale_to_m;
  return s;
}

std::string ClodShape::describe() const {
  switch (kind) {
    case Kind::Sphere: return fmt::format("sphere d={:.17g}", 2 * semi_axes_m.x());
    case Kind::Ellipsoid:
      return fmt::format("ellipsoid a={:.17g} b={:.17g} c={:.17g}", semi_axes_m.x(), semi_axes_m.y(), semi_axes_m.z());
    case Kind::Mesh: return fmt::format("mesh {} scale={:.17g}", mesh_file.string(), mesh_scale_to_m);
  }
  return "?";
}

double ClodTemplate::solid_volume_m3() const {
  double v = 0.0;
  for (double r : radii) v += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  return v;
}

namespace {

// A unit icosphere: the icosahedron with each triangle split into four `level` times, pushed onto the sphere.
void unit_icosphere(int level, std::vector<Vec3>& v, std::vector<geometry::Triangle>& t) {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  v = {Vec3(-1, phi, 0), Vec3(1, phi, 0), Vec3(-1, -phi, 0), Vec3(1, -phi, 0), Vec3(0, -1, phi), Vec3(0, 1, phi),
       Vec3(0, -1, -phi), Vec3(0, 1, -phi), Vec3(phi, 0, -1), Vec3(phi, 0, 1), Vec3(-phi, 0, -1), Vec3(-phi, 0, 1)};
  for (auto& x : v) x.normalize();
  t = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6},
       {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10},
       {8, 6, 7}, {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> midpoint;
    auto mid = [&](std::int32_t a, std::int32_t b) {
      const auto key = std::minmax(a, b);
      const auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      v.push_back((v[static_cast<size_t>(a)] + v[static_cast<size_t>(b)]).normalized());
      const auto index = static_cast<std::int32_t>(v.size() - 1);
      midpoint.emplace(key, index);
      return index;
    };
    std::vector<geometry::Triangle> finer;
    finer.reserve(4 * t.size());
    for (const auto& tri : t) {
      const std::int32_t a = mid(tri[0], tri[1]), b = mid(tri[1], tri[2]), c = mid(tri[2], tri[0]);
      finer.push_back({tri[0], a, c});
      finer.push_back({tri[1], b, a});
      finer.push_back({tri[2], c, b});
      finer.push_back({a, b, c});
    }
    t.swap(finer);
  }
}

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

}  // namespace

geometry::TriangleMesh clod_surface(const ClodShape& shape, double chord) {
  if (shape.kind == ClodShape::Kind::Mesh) {
    geometry::MeshLoadOptions o;
    o.scale_to_m = shape.mesh_scale_to_m;
    o.require_closed = true;
    geometry::TriangleMesh loaded = geometry::load_triangle_mesh(shape.mesh_file, o).mesh;
    const Vec3 centroid = geometry::mesh_mass_properties(loaded, 1.0).centre_of_mass_m;
    std::vector<Vec3> vertices = loaded.vertices();
    for (auto& x : vertices) x -= centroid;
    return geometry::TriangleMesh(std::move(vertices), loaded.triangles());
  }
  const Vec3 axes = shape.semi_axes_m;
  if (!(axes.minCoeff() > 0)) throw std::invalid_argument("clod shape: semi-axes must be > 0");
  const double R = axes.maxCoeff();
  // an icosahedron's edge is 1.05 R and halves with each level; a face's centre lies e^2 / (6 R) inside the sphere
  int level = 0;
  for (double e = 1.0515 * R; level < 6 && e * e / (6 * R) > chord; e *= 0.5) ++level;
  std::vector<Vec3> v;
  std::vector<geometry::Triangle> t;
  unit_icosphere(level, v, t);
  for (auto& x : v) x = x.cwiseProduct(axes);
  return geometry::TriangleMesh(std::move(v), std::move(t));
}

namespace {

// Ray parity: Moller-Trumbore along a fixed direction chosen not to line up with the axes (edge hits are
// improbable), over the triangles `candidates` gives (all, or those a grid says the ray can meet).
template <class Candidates>
bool ray_parity(const geometry::TriangleMesh& mesh, const Vec3& x, const Vec3& d, Candidates&& candidates) {
  int hits = 0;
  candidates([&](std::int32_t k) {
    const auto& c = mesh.corners(k);
    const Vec3 e1 = c.b - c.a, e2 = c.c - c.a;
    const Vec3 pv = d.cross(e2);
    const double det = e1.dot(pv);
    if (std::abs(det) < 1e-300) return;
    const double inv = 1.0 / det;
    const Vec3 tv = x - c.a;
    const double u = tv.dot(pv) * inv;
    if (u < 0.0 || u > 1.0) return;
    const Vec3 qv = tv.cross(e1);
    const double w = d.dot(qv) * inv;
    if (w < 0.0 || u + w > 1.0) return;
    if (e2.dot(qv) * inv > 0.0) ++hits;
  });
  return hits % 2 == 1;
}

const Vec3 kRayDirection = Vec3(0.5731, 0.6143, 0.5423).normalized();

// The triangles binned by their shadow on the plane across the ray direction: a query tests only the triangles of
// its cell (those the ray can meet).
class InsideTest {
 public:
  explicit InsideTest(const geometry::TriangleMesh& mesh) : mesh_(mesh) {
    u_ = kRayDirection.unitOrthogonal();
    v_ = kRayDirection.cross(u_);
    lo_ = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector2d hi = -lo_;
    for (const Vec3& p : mesh.vertices()) {
      lo_ = lo_.cwiseMin(project(p));
      hi = hi.cwiseMax(project(p));
    }
    n_ = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(mesh.triangle_count()))));
    size_ = (hi - lo_) / n_ * (1.0 + 1e-9);
    cells_.resize(static_cast<size_t>(n_ * n_));
    for (std::int32_t k = 0; k < mesh.triangle_count(); ++k) {
      const auto& c = mesh.corners(k);
      Eigen::Vector2d a = project(c.a), b = a;
      for (const Vec3* q : {&c.b, &c.c}) {
        a = a.cwiseMin(project(*q));
        b = b.cwiseMax(project(*q));
      }
      const auto [i0, j0] = cell(a);
      const auto [i1, j1] = cell(b);
      for (int i = i0; i <= i1; ++i)
        for (int j = j0; j <= j1; ++j) cells_[static_cast<size_t>(i * n_ + j)].push_back(k);
    }
  }
  bool inside(const Vec3& x) const {
    const auto [i, j] = cell(project(x));
    const auto& list = cells_[static_cast<size_t>(i * n_ + j)];
    return ray_parity(mesh_, x, kRayDirection, [&](auto&& visit) {
      for (std::int32_t k : list) visit(k);
    });
  }

 private:
  Eigen::Vector2d project(const Vec3& p) const { return {u_.dot(p), v_.dot(p)}; }
  std::pair<int, int> cell(const Eigen::Vector2d& q) const {
    const Eigen::Vector2d f = (q - lo_).cwiseQuotient(size_);
    return {std::clamp(static_cast<int>(std::floor(f.x())), 0, n_ - 1),
            std::clamp(static_cast<int>(std::floor(f.y())), 0, n_ - 1)};
  }
  const geometry::TriangleMesh& mesh_;
  Vec3 u_, v_;
  Eigen::Vector2d lo_, size_;
  int n_ = 1;
  std::vector<std::vector<std::int32_t>> cells_;
};

}  // namespace

bool inside_closed_mesh(const geometry::TriangleMesh& mesh, const Vec3& x) {
  return ray_parity(mesh, x, kRayDirection, [&](auto&& visit) {
    for (std::int32_t k = 0; k < mesh.triangle_count(); ++k) visit(k);
  });
}

// Bumped whenever the packing itself changes (its steps, the DEM it settles with), so that templates a cache
// folder kept from an older build are packed again rather than read.
constexpr int kPackingVersion = 1;

std::string clod_template_key(const ClodShape& shape, const ClodPackingOptions& o) {
  std::string key = fmt::format("packing {}: {}", kPackingVersion, shape.describe());
  if (shape.kind == ClodShape::Kind::Mesh) {
    std::ifstream in(shape.mesh_file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    key += fmt::format(" content={:016x}", fnv1a(bytes));
  }
  key += fmt::format(" | r={:.17g} seed={} g={:.17g} e={:.17g} G={:.17g} nu={:.17g} rho={:.17g} t={:.17g} rounds={} "
                     "chord={:.17g}",
                     o.sphere_radius_m, o.seed, o.gravity_m_s2, o.restitution, o.shear_modulus_Pa, o.poisson_ratio,
                     o.density_kg_m3, o.settle_time_s, o.max_rounds, o.surface_chord_m);
  return key;
}

ClodTemplate pack_clod_template(const ClodShape& shape, const ClodPackingOptions& o) {
  const double r = o.sphere_radius_m;
  if (!(r > 0)) throw std::invalid_argument("clod packing: sphere radius must be > 0");
  const geometry::TriangleMesh surface = clod_surface(shape, o.surface_chord_m > 0 ? o.surface_chord_m : r / 10);
  ClodTemplate out;
  out.shape = shape;
  out.key = clod_template_key(shape, o);
  // the clod's volume: the shape's own for a sphere or ellipsoid (its inscribed surface mesh is a little smaller),
  // the mesh's for a mesh
  out.volume_m3 = shape.kind == ClodShape::Kind::Mesh
                      ? geometry::mesh_mass_properties(surface, 1.0).volume_m3
                      : 4.0 / 3.0 * std::numbers::pi * shape.semi_axes_m.prod();
  const geometry::Aabb box = surface.bounds();
  if ((box.upper - box.lower).minCoeff() < 2 * r)
    throw std::invalid_argument("clod packing: the clod volume is thinner than one sphere (" + shape.describe() + ")");

  // the packing run: stiff, frictionless, strongly damped spheres, the surface as a fixed wall
  Model model;
  model.materials = {Material{"packing", o.density_kg_m3, o.shear_modulus_Pa, o.poisson_ratio}};
  model.interactions = InteractionTable(1);
  model.interactions.set(0, 0, PairProperties{o.restitution, 0.0, 0.0, 0.0});
  model.law.damping = DampingPart::HertzRestitution;
  model.law.tangential = TangentialPart::None;
  model.law.rolling = RollingPart::None;
  model.gravity = Vec3(0, 0, -o.gravity_m_s2);
  model.time_step_s = 0.2 * kernels::rayleigh_time(r, o.density_kg_m3, o.shear_modulus_Pa, o.poisson_ratio);
  model.domain_lo = box.lower - Vec3::Constant(4 * r);
  model.domain_hi = box.upper + Vec3::Constant(4 * r);
  Wall wall;
  wall.name = "clod surface";
  wall.shape = surface;
  wall.material = 0;
  model.walls.push_back(wall);
  model.finalize();

  const InsideTest inside(surface);
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Vec3> placed;
  std::vector<geometry::SurfacePoint> points;
  const double gap = 1e-3 * r;  // RSA clearance
  for (int round = 0; round < o.max_rounds; ++round) {
    // random sequential addition into the free space left by the spheres so far
    CellGrid grid(box.lower, box.upper, 2 * r + gap);
    std::vector<std::vector<std::int32_t>> cells(static_cast<size_t>(grid.cell_count()));
    for (size_t k = 0; k < placed.size(); ++k)
      cells[static_cast<size_t>(grid.index_of(placed[k]))].push_back(static_cast<std::int32_t>(k));
    const size_t before = placed.size();
    int misses = 0;
    while (misses < 4000) {
      Vec3 x;
      for (int a = 0; a < 3; ++a) x[a] = box.lower[a] + r + unit(rng) * (box.upper[a] - box.lower[a] - 2 * r);
      bool ok = inside.inside(x);
      if (ok) {
        points.clear();
        geometry::collect_surface_points(surface, x, r + gap, points, /*deduplicate=*/false);
        ok = points.empty();
      }
      if (ok) {
        const auto c = grid.coords(x);
        const auto& dims = grid.dims();
        for (int dz = -1; dz <= 1 && ok; ++dz)
          for (int dy = -1; dy <= 1 && ok; ++dy)
            for (int dx = -1; dx <= 1 && ok; ++dx) {
              const int cx = c[0] + dx, cy = c[1] + dy, cz = c[2] + dz;
              if (cx < 0 || cy < 0 || cz < 0 || cx >= dims[0] || cy >= dims[1] || cz >= dims[2]) continue;
              for (std::int32_t k : cells[static_cast<size_t>(grid.index({cx, cy, cz}))])
                if ((x - placed[static_cast<size_t>(k)]).squaredNorm() < (2 * r + gap) * (2 * r + gap)) {
                  ok = false;
                  break;
                }
            }
      }
      if (!ok) {
        ++misses;
        continue;
      }
      misses = 0;
      cells[static_cast<size_t>(grid.index_of(x))].push_back(static_cast<std::int32_t>(placed.size()));
      placed.push_back(x);
    }
    const size_t added = placed.size() - before;
    out.rounds = round + 1;
    if (round > 0 && static_cast<double>(added) < 0.02 * static_cast<double>(before)) break;
    // settle them under gravity
    State state;
    state.particles.reserve(placed.size());
    for (size_t k = 0; k < placed.size(); ++k)
      state.particles.add(static_cast<ParticleId>(k), placed[k], r, o.density_kg_m3, 0);
    Simulation sim(model, std::move(state));
    // at least the time to fall across the volume, then on until nothing moves faster than 1 cm/s, at most
    // settle_time_s
    const double fall_s = std::sqrt(2.0 * (box.upper.z() - box.lower.z()) / o.gravity_m_s2);
    const auto chunk = static_cast<std::int64_t>(std::ceil(0.25 * fall_s / model.time_step_s));
    while (sim.state().time_s < o.settle_time_s) {
      sim.advance(chunk);
      if (sim.state().time_s < fall_s) continue;
      double v_max = 0.0;
      for (const Vec3& v : sim.state().particles.velocity) v_max = std::max(v_max, v.norm());
      if (v_max < 0.01) break;
    }
    placed.clear();
    for (const Vec3& x : sim.state().particles.position)
      if (inside.inside(x)) placed.push_back(x);
  }
  // in a fixed order (by position), so that the template does not depend on the settling's internal sort
  std::sort(placed.begin(), placed.end(), [](const Vec3& a, const Vec3& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  out.centres = placed;
  out.radii.assign(placed.size(), r);
  for (const Vec3& x : placed) out.bounding_radius_m = std::max(out.bounding_radius_m, x.norm() + r);
  return out;
}

namespace {

std::string template_file_name(const std::string& key) { return fmt::format("clod_{:016x}.h5", fnv1a(key)); }

// The template kept as `file` if it is there, reads and holds `key`; else nothing. A file that does not read
// (another program's, a disk that filled) or holds another key is passed over with a warning.
std::optional<ClodTemplate> read_if_there(const std::filesystem::path& file, const std::string& key,
                                          const ClodShape& shape) {
  if (!std::filesystem::exists(file)) return std::nullopt;
  try {
    ClodTemplate t = read_clod_template(file);
    t.shape = shape;
    if (t.key == key) return t;
    spdlog::warn("clod template {} holds another template (key '{}'); passed over", file.string(), t.key);
  } catch (const std::exception& e) {
    spdlog::warn("clod template {} does not read ({}); passed over", file.string(), e.what());
  } catch (...) {  // the HDF5 C++ API's exceptions are not std::exception
    spdlog::warn("clod template {} does not read (HDF5 error); passed over", file.string());
  }
  return std::nullopt;
}

}  // namespace

std::filesystem::path ClodTemplateCache::file_for(const std::string& key) const {
  return directory_ / template_file_name(key);
}

const ClodTemplate& ClodTemplateCache::get(const ClodShape& shape, const ClodPackingOptions& options) {
  const std::string key = clod_template_key(shape, options);
  if (auto it = templates_.find(key); it != templates_.end()) return it->second;
  if (!library_.empty())
    if (auto t = read_if_there(library_ / template_file_name(key), key, shape)) {
      ++from_library_;
      return templates_.emplace(key, std::move(*t)).first->second;
    }
  // a file of the directory that does not read is packed again and replaced
  if (!directory_.empty())
    if (auto t = read_if_there(file_for(key), key, shape)) {
      ++loaded_;
      return templates_.emplace(key, std::move(*t)).first->second;
    }
  ClodTemplate t = pack_clod_template(shape, options);
  ++packed_;
  if (!directory_.empty()) {
    // Written under a name of this process and renamed: runs of a sweep share the folder, and a reader
    // never sees a half-written template (rename is atomic within a folder; the last writer wins, and
    // every writer writes the same bits).
    std::filesystem::create_directories(directory_);
    const auto file = file_for(key);
    const auto part = std::filesystem::path(file).concat(fmt::format(".part{}", ::getpid()));
    write_clod_template(part, t);
    if (const std::string why = support::try_replace_file(part, file); !why.empty()) {
      std::error_code ignored;
      std::filesystem::remove(part, ignored);
      throw io::OutputError(file, why);
    }
  }
  return templates_.emplace(key, std::move(t)).first->second;
}

void write_clod_template(const std::filesystem::path& file, const ClodTemplate& t) {
  io::RunMetadata meta;
  meta.scene_text = "clod template: " + t.key;
  meta.version = "clod-template 1";
  meta.extra = {{"template_key", t.key},
                {"volume_m3", fmt::format("{:.17g}", t.volume_m3)},
                {"bounding_radius_m", fmt::format("{:.17g}", t.bounding_radius_m)},
                {"rounds", std::to_string(t.rounds)}};
  io::Hdf5RunWriterOptions wo;
  wo.write_xdmf = false;
  io::Hdf5RunWriter writer(file, meta, wo);
  std::vector<std::int64_t> ids(t.size());
  for (size_t k = 0; k < ids.size(); ++k) ids[k] = static_cast<std::int64_t>(k);
  io::ParticleSnapshotView view;
  view.count = t.size();
  view.position_m = io::flat_xyz(t.centres);
  view.radius_m = t.radii;
  view.id = ids;
  writer.append_particle_snapshot(view);
  writer.close();
}

ClodTemplate read_clod_template(const std::filesystem::path& file) {
  const io::RunMetadata meta = io::read_run_metadata(file);
  ClodTemplate t;
  for (const auto& [k, v] : meta.extra) {
    if (k == "template_key") t.key = v;
    if (k == "volume_m3") t.volume_m3 = std::stod(v);
    if (k == "bounding_radius_m") t.bounding_radius_m = std::stod(v);
    if (k == "rounds") t.rounds = std::stoi(v);
  }
  const io::ParticleSnapshot s = io::read_particle_snapshot(file, 0);
  for (size_t k = 0; k < s.count; ++k) t.centres.push_back(s.position(k));
  t.radii = s.radius_m;
  return t;
}

std::int32_t add_clod(State& state, const ClodTemplate& t, const Vec3& position, const Quat& orientation,
                      std::int32_t material, double density_kg_m3, std::int32_t body, ParticleId first_id,
                      ClodKind kind) {
  std::vector<ParticleIndex> members;
  members.reserve(t.size());
  for (size_t k = 0; k < t.size(); ++k)
    members.push_back(state.particles.add(first_id + static_cast<ParticleId>(k), position + orientation * t.centres[k],
                                          t.radii[k], density_kg_m3, material, body));
  if (kind == ClodKind::Rigid) return state.clumps.make(state.particles, members);
  return -1;
}

}  // namespace rollsim::dem
