#include "app/scene_compiler.h"

#include "dem/geometry/roller_geometry.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <stdexcept>
#include <type_traits>

#include "dem/geometry/mesh_loader.h"
#include "dem/io/io_error.h"
#include "dem/io/lammps_data_reader.h"
#include "dem/io/state_file.h"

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
        } else if constexpr (std::is_same_v<T, dem::geometry::RollerSpec>) {
          // the analytic body where it has one (no ribs or lugs), else its mesh; the density only weighs it
          return dem::geometry::build_roller(shape, 1000.0).wall_shape();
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
                          "[{:.4g}, {:.4g}] x [{:.4g}, {:.4g}] m; enlarge domain.lo_m/hi_m",
                          p.id[i], x.x(), x.y(), x.z(), model.domain_lo.x(), model.domain_hi.x(), model.domain_lo.y(),
                          model.domain_hi.y(), model.domain_lo.z(), model.domain_hi.z()));
  }
}

class ParticleBuilder {
 public:
  ParticleBuilder(const dem::Model& model, dem::State& state) : model_(model), state_(state), p_(state.particles) {}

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

  void add(const SoilBedSourceSpec& bed) {
    dem::SoilBedRequest q = bed.request;
    q.material = material_of(model_, bed.material);
    q.density_kg_m3 = model_.materials[static_cast<std::size_t>(q.material)].density_kg_m3;
    std::map<std::string, double> diameter_of;  // what the table reader asks: a clod (> 0) or fines (0)
    for (const SoilBedClassSpec& c : bed.classes) diameter_of[c.size_class] = c.clod ? 1.0 : 0.0;
    try {
      q.classes = dem::read_clod_size_distribution(bed.size_table, diameter_of);
    } catch (const std::invalid_argument& e) {
      bed.table_at.fail(std::string(e.what()) + " (every size class of the table needs an entry in 'classes')");
    }
    for (const SoilBedClassSpec& c : bed.classes) {
      const auto row = std::find_if(q.classes.begin(), q.classes.end(),
                                    [&](const dem::ClodSizeClass& k) { return k.label == c.size_class; });
      if (row == q.classes.end())
        c.at.fail("size class '" + c.size_class + "' is not in " + bed.size_table.filename().string());
      row->clod_diameter_m = 0.0;
      row->clod_shape = c.clod;
    }
    // one bed per scene (the first source), so its cache folder is the scene's
    if (!bed.template_cache_dir.empty() || !bed.template_library_dir.empty())
      templates_ = dem::ClodTemplateCache(bed.template_cache_dir, bed.template_library_dir);
    dem::SoilBedPlan plan;
    dem::State loose;
    double height_m = 0.0;
    try {
      plan = dem::plan_soil_bed(q, templates_);
      loose = dem::place_soil_bed(q, plan, templates_, &height_m);
    } catch (const dem::geometry::MeshLoadError& e) {
      bed.classes_at.fail(std::string("cannot use a clod mesh: ") + e.what());
    } catch (const dem::RegionFillError& e) {
      bed.loose_at.fail(e.what());
    } catch (const std::invalid_argument& e) {
      bed.classes_at.fail(e.what());
    }
    std::string classes;
    std::int64_t clods = 0;
    for (const auto& c : plan.classes) {
      classes += fmt::format("{}{} {} clods / {} spheres ({:.3f} of the volume)", classes.empty() ? "" : ", ",
                             c.size_class.label, c.clods, c.spheres, c.achieved_fraction);
      clods += c.clods;
    }
    spdlog::info("soil bed: {} spheres, {} clods, loose {:.3f} m tall; {}", loose.particles.size(), clods, height_m,
                 classes);
    if (!bed.template_library_dir.empty())
      spdlog::info("clod templates: {} from the library {}", templates_.from_library(),
                   bed.template_library_dir.string());
    if (!bed.template_cache_dir.empty())
      spdlog::info("clod templates: {} packed, {} read from {}", templates_.packed(), templates_.loaded(),
                   bed.template_cache_dir.string());
    start_from(std::move(loose), bed.loose_at);
  }

  void add(const StateFileSourceSpec& source) {
    const int material = material_of(model_, source.material);
    const dem::Material& m = model_.materials[static_cast<std::size_t>(material)];
    dem::State saved;
    try {
      saved = dem::io::read_state_file(source.file);
    } catch (const dem::io::InputError& e) {
      source.file_at.fail(e.what());
    } catch (const std::exception& e) {  // an HDF5 file of another kind
      source.file_at.fail(std::string("not a state file: ") + e.what());
    }
    dem::Particles& p = saved.particles;
    for (std::size_t i = 0; i < p.size(); ++i) {
      // the mass must follow the material the contact law and the time step are computed from
      const double density = p.mass[i] / (4.0 / 3.0 * std::numbers::pi * p.radius[i] * p.radius[i] * p.radius[i]);
      if (std::abs(density - m.density_kg_m3) > 1e-9 * m.density_kg_m3)
        source.material_at.fail(fmt::format("particle {} of {} has density {:.6g} kg/m^3 but material '{}' has {} kg/m^3",
                                            p.id[i], source.file.filename().string(), density, m.name, m.density_kg_m3));
      p.material[i] = material;
    }
    // bonds of the file hold only through this scene's bond part and its values for the pair
    if (!saved.bonds.empty() && (model_.law.bond != dem::BondPart::ParallelBond ||
                                 !model_.interactions.get(material, material).bond.enabled()))
      source.file_at.fail(fmt::format("the state holds {} bonds: the scene needs contact_law.bond 'parallel_bond' "
                                      "and a 'bond' in the [{}, {}] interaction",
                                      saved.bonds.size(), m.name, m.name));
    // The bed starts this run at t = 0 in this scene's walls: the saved wall states and wall-contact histories
    // belong to the saved run's walls; the particle pairs keep theirs. Forces are computed afresh (the walls
    // may differ), and the bonds stay formed as they were.
    saved.time_s = 0.0;
    saved.step = 0;
    saved.walls.clear();
    saved.wall_contacts = dem::WallContactList{};
    saved.forces_from_last_step = false;
    spdlog::info("state file {}: {} spheres, {} bonds, {} rigid clumps", source.file.filename().string(), p.size(),
                 saved.bonds.size(), saved.clumps.size());
    start_from(std::move(saved), source.file_at);
  }

 private:
  // A bed is the first source (read_scene checks it): it becomes the whole state, bonds and clumps included.
  void start_from(dem::State bed, const SceneKey& at) {
    state_ = std::move(bed);  // p_ refers to state_.particles, still
    for (std::size_t i = 0; i < p_.size(); ++i) {
      if (!ids_.insert(p_.id[i]).second) at.fail(fmt::format("particle id {} appears twice", p_.id[i]));
      next_id_ = std::max(next_id_, p_.id[i] + 1);
    }
    check_inside_domain(model_, p_, 0, at);
  }

  const dem::Model& model_;
  dem::State& state_;
  dem::Particles& p_;
  dem::ClodTemplateCache templates_;  // packed once per scene, shared by its beds
  dem::ParticleId next_id_ = 1;  // as LAMMPS: ids from 1
  std::set<dem::ParticleId> ids_;
};

// Chooses dt ("auto") or checks the one given against the stable bound: the Rayleigh time, the bonds (those
// the state has, or those that will form from it) and the wall contacts at the largest overlap the blow-up
// check lets through (dem/time_step.h).
void choose_time_step(const SceneSpec& spec, CompiledScene& out) {
  const TimeSpec& time = spec.time;
  dem::BondList would_form;
  const dem::BondList* bonds = nullptr;
  if (out.state.bonds.formed || out.model.law.bond == dem::BondPart::ParallelBond) {
    // the bond terms read the pairs' bond values from the derived constants, which finalize() (after the step
    // is chosen) derives again: the materials are already checked by the scene reader
    out.model.pair_constants = out.model.interactions.derive(out.model.materials, out.model.law.normal);
    if (out.state.bonds.formed) {
      bonds = &out.state.bonds;
    } else {
      dem::form_bonds(out.model, out.state.particles, would_form);
      bonds = &would_form;
    }
  }
  out.limits = dem::time_step_limits(out.model, out.state.particles, time.safety_fraction, 0.4, bonds,
                                     spec.checks.max_overlap_fraction);
  const dem::TimeStepLimits& l = out.limits;
  const double dt = time.step_s ? *time.step_s : l.recommended_s;
  out.model.time_step_s = dt;
  if (l.recommended_s < time.safety_fraction * l.rayleigh_time_s && !time.step_s)
    spdlog::info("time step: {:.4g} s ({:.3f} T_R), half the critical step of the stiffest spring, the {}",
                 l.recommended_s, l.recommended_s / l.rayleigh_time_s, l.bound_set_by);
  // The Rayleigh bound is checked on what was asked (an explicit step, or safety_fraction x T_R: a stiffer spring
  // lowers `auto`, it does not make a fraction above 0.4 acceptable); the springs' bound on the step taken.
  const double rayleigh_bound_s = 0.4 * l.rayleigh_time_s;
  const double asked = time.step_s ? *time.step_s : time.safety_fraction * l.rayleigh_time_s;
  std::string why;
  if (asked > rayleigh_bound_s) {
    why = fmt::format("time step {:.4g} s is above the stable bound 0.4 T_R = {:.4g} s (Rayleigh time T_R = {:.4g} s of "
                      "the '{}' spheres of radius {:.4g} m)",
                      asked, rayleigh_bound_s, l.rayleigh_time_s, l.limiting_material, l.limiting_radius_m);
    if (l.stable_bound_s < rayleigh_bound_s)
      why += fmt::format("; the {} bounds it further, to {:.4g} s ({:.3f} T_R)", l.bound_set_by, l.stable_bound_s,
                         l.stable_bound_s / l.rayleigh_time_s);
  } else if (dt > l.stable_bound_s) {
    why = fmt::format("time step {:.4g} s ({:.3f} T_R) is above the stable bound {:.4g} s ({:.3f} T_R) set by the {}: "
                      "0.8 of its critical step 2/omega_max (docs/scene-format.md, time)",
                      dt, dt / l.rayleigh_time_s, l.stable_bound_s, l.stable_bound_s / l.rayleigh_time_s, l.bound_set_by);
  } else {
    return;
  }
  if (time.allow_unstable_step) {
    spdlog::warn("{}; running anyway (time.allow_unstable_step)", why);
    out.unstable_step_allowed = true;
    return;
  }
  const std::string override_hint = "or set time.allow_unstable_step: true to run anyway";
  if (time.step_s)
    time.step_at.fail(why + fmt::format("; use step_s <= {:.4g}, 'auto' ({:.4g} s), ", l.stable_bound_s, l.recommended_s) +
                      override_hint);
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
  model.remove_outside = spec.remove_outside;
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

  ParticleBuilder builder(model, out.state);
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
