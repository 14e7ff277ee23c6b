#include "app/scene_compiler.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <type_traits>

#include "dem/geometry/mesh_loader.h"
#include "dem/io/lammps_data_reader.h"

namespace rollsim::app {

namespace {

using dem::Vec3;

int material_of(const dem::Model& model, const std::string& name) {
  const int index = model.material_index(name);
  if (index < 0) throw std::logic_error("scene compiler: material '" + name + "' was not checked by read_scene");
  return index;
}

dem::geometry::Shape build_shape(const WallSpec& wall) {
  return std::visit(
      [&](const auto& shape) -> dem::geometry::Shape {
        using T = std::decay_t<decltype(shape)>;
        if constexpr (std::is_same_v<T, MeshFileSpec>) {
          try {
            dem::geometry::MeshLoadOptions options;
            options.scale_to_m = shape.scale_to_m;
            auto loaded = dem::geometry::load_triangle_mesh(shape.file, options);
            spdlog::debug("wall '{}': {} triangles from {}", wall.name, loaded.mesh.triangle_count(), shape.file.string());
            return std::move(loaded.mesh);
          } catch (const dem::geometry::MeshLoadError& e) {
            wall.shape_at.fail(std::string("cannot use the mesh: ") + e.what());
          } catch (const std::invalid_argument& e) {
            wall.shape_at.fail(std::string("cannot use the mesh: ") + e.what());
          }
        } else {
          return shape;
        }
      },
      wall.shape);
}

// Particles of the sources so far, as obstacles for the next fill.
std::vector<dem::PlacedSphere> placed_spheres(const dem::Particles& p) {
  std::vector<dem::PlacedSphere> out;
  out.reserve(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) out.push_back({p.position[i], p.radius[i], 0});
  return out;
}

// Particles [first, end) of one source must start inside the domain, where the cell grid is.
void check_inside_domain(const dem::Model& model, const dem::Particles& p, std::size_t first, const SceneKey& at) {
  for (std::size_t i = first; i < p.size(); ++i) {
    const Vec3& x = p.position[i];
    if ((x.array() < model.domain_lo.array()).any() || (x.array() > model.domain_hi.array()).any())
      at.fail(fmt::format("particle {} starts at ({:.4g}, {:.4g}, {:.4g}) m, outside the domain [{:.4g}, {:.4g}] x "
                          "[{:.4g}, {:.4g}] x [{:.4g}, {:.4g}] m; enlarge domain.lo/hi",
                          p.id[i], x.x(), x.y(), x.z(), model.domain_lo.x(), model.domain_hi.x(), model.domain_lo.y(),
                          model.domain_hi.y(), model.domain_lo.z(), model.domain_hi.z()));
  }
}

class ParticleBuilder {
 public:
  ParticleBuilder(const dem::Model& model, dem::Particles& particles) : model_(model), p_(particles) {}

  void add(const FillSourceSpec& fill) {
    const int material = material_of(model_, fill.material);
    const double density = model_.materials[static_cast<std::size_t>(material)].density_kg_m3;
    std::vector<dem::PlacedSphere> spheres;
    try {
      spheres = dem::fill_region(fill.request, placed_spheres(p_));
    } catch (const dem::RegionFillError& e) {
      fill.amount_at.fail(e.what());
    }
    const std::size_t first = p_.size();
    p_.reserve(first + spheres.size());
    for (const auto& s : spheres) {
      ids_.insert(next_id_);
      p_.add(next_id_++, s.centre, s.radius_m, density, material);
    }
    check_inside_domain(model_, p_, first, fill.region_at);
  }

  void add(const LammpsSourceSpec& source) {
    const int material = material_of(model_, source.material);
    const dem::Material& m = model_.materials[static_cast<std::size_t>(material)];
    dem::io::LammpsSphereData data;
    try {
      data = dem::io::read_lammps_sphere_data(source.file);
    } catch (const dem::io::InputError& e) {
      source.file_at.fail(e.what());
    }
    const std::size_t first = p_.size();
    p_.reserve(first + data.size());
    for (std::size_t i = 0; i < data.size(); ++i) {
      // The mass must follow the material the contact law and the time step are computed from.
      if (std::abs(data.density_kg_m3[i] - m.density_kg_m3) > 1e-9 * m.density_kg_m3)
        source.material_at.fail(fmt::format("atom {} of {} has density {} kg/m^3 but material '{}' has {} kg/m^3",
                                            data.id[i], source.file.filename().string(), data.density_kg_m3[i],
                                            m.name, m.density_kg_m3));
      if (!ids_.insert(data.id[i]).second)
        source.file_at.fail(fmt::format("atom id {} is already used by an earlier particle source", data.id[i]));
      p_.add(data.id[i], data.position_m[i], 0.5 * data.diameter_m[i], m.density_kg_m3, material);
      p_.velocity.back() = data.velocity_m_s[i];
      p_.angular_velocity.back() = data.angular_velocity_rad_s[i];
      next_id_ = std::max(next_id_, data.id[i] + 1);
    }
    check_inside_domain(model_, p_, first, source.file_at);
  }

 private:
  const dem::Model& model_;
  dem::Particles& p_;
  dem::ParticleId next_id_ = 1;  // as LAMMPS: ids from 1
  std::set<dem::ParticleId> ids_;
};

// Chooses dt ("auto") or checks the one given against the stable bound.
void choose_time_step(const SceneSpec& spec, CompiledScene& out) {
  const TimeSpec& time = spec.time;
  out.limits = dem::time_step_limits(out.model, out.state.particles, time.safety_fraction, 0.4);
  const dem::TimeStepLimits& l = out.limits;
  const double dt = time.step_s ? *time.step_s : l.recommended_s;
  out.model.time_step_s = dt;
  if (dt <= l.stable_bound_s) return;
  const std::string why = fmt::format(
      "time step {:.4g} s is above the stable bound 0.4 T_R = {:.4g} s (Rayleigh time T_R = {:.4g} s of the "
      "'{}' spheres of radius {:.4g} m)",
      dt, l.stable_bound_s, l.rayleigh_time_s, l.limiting_material, l.limiting_radius_m);
  if (time.allow_unstable_step) {
    spdlog::warn("{}; running anyway (time.allow_unstable_step)", why);
    out.unstable_step_allowed = true;
    return;
  }
  const std::string override_hint = "or set time.allow_unstable_step: true to run anyway";
  if (time.step_s)
    time.step_at.fail(why + fmt::format("; use step_s <= {:.4g}, 'auto' (0.2 T_R = {:.4g} s), ", l.stable_bound_s,
                                        0.2 * l.rayleigh_time_s) + override_hint);
  time.safety_fraction_at.fail(why + "; use safety_fraction <= 0.4, " + override_hint);
}

}  // namespace

CompiledScene compile(const SceneSpec& spec) {
  CompiledScene out;
  dem::Model& model = out.model;
  for (const auto& m : spec.materials) model.materials.push_back(m.material);
  model.interactions = dem::InteractionTable(static_cast<int>(model.materials.size()));
  for (const auto& i : spec.interactions)
    model.interactions.set(material_of(model, i.pair[0]), material_of(model, i.pair[1]), i.properties);
  model.law = spec.law;
  model.gravity = spec.gravity;
  model.domain_lo = spec.domain_lo;
  model.domain_hi = spec.domain_hi;
  model.skin_m = spec.skin_m.value_or(0.0);

  for (const auto& w : spec.walls) {
    dem::Wall wall;
    wall.name = w.name;
    wall.shape = build_shape(w);
    wall.material = material_of(model, w.material);
    wall.position = w.position;
    wall.orientation = w.orientation;
    wall.motion = w.motion;
    wall.torque_reference = w.torque_reference;
    model.walls.push_back(std::move(wall));
  }

  ParticleBuilder builder(model, out.state.particles);
  for (const auto& source : spec.particles) std::visit([&](const auto& s) { builder.add(s); }, source);

  choose_time_step(spec, out);
  try {
    model.finalize();
  } catch (const std::invalid_argument& e) {
    throw SceneError(spec.source_name, 0, 0, "", e.what());
  }
  return out;
}

}  // namespace rollsim::app
