#include "app/scene_spec.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <stdexcept>
#include <variant>

#include "app/particles_section.h"
#include "app/scene_key_checks.h"
#include "app/wall_section.h"
#include "dem/io/hdf5_run_layout.h"
#include "dem/contact/moisture.h"

namespace rollsim::app {

SceneKey::SceneKey(YamlSection section, std::string key) : section_(std::move(section)), key_(std::move(key)) {}

void SceneKey::fail(const std::string& reason) const {
  if (section_) section_->fail(key_, reason);
  throw SceneError("", 0, 0, key_, reason);
}

std::string SceneKey::path() const { return section_ ? section_->key_path(key_) : key_; }

const std::vector<std::string>& snapshot_field_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& field : dem::io::layout::kParticleFields) out.emplace_back(field.name);
    return out;
  }();
  return names;
}

namespace {

using dem::Vec3;
using Keys = std::initializer_list<std::string_view>;

// The part names of one slot of the contact law, from dem::part_table().
std::vector<std::string_view> part_names(dem::ContactSlot slot) {
  std::vector<std::string_view> names;
  for (const auto& part : dem::part_table())
    if (part.slot == slot) names.push_back(part.name);
  return names;
}

// Reads one slot's part name and returns its enum value.
template <class E>
E read_part(const YamlSection& law, dem::ContactSlot slot, E fallback) {
  const auto names = part_names(slot);
  std::size_t fallback_index = 0;
  for (const auto& part : dem::part_table())
    if (part.slot == slot && part.value == static_cast<int>(fallback))
      fallback_index = static_cast<std::size_t>(std::find(names.begin(), names.end(), part.name) - names.begin());
  const std::size_t index = law.optional_choice(dem::slot_name(slot), names, fallback_index);
  return static_cast<E>(dem::find_part(slot, names[index]).value);
}

dem::ContactLaw read_contact_law(const YamlSection& root) {
  dem::ContactLaw law;
  const auto section = root.optional_section("contact_law");
  if (!section) return law;
  expect_keys(*section, {"normal", "damping", "tangential", "rolling", "cohesion", "bond", "rolling_damping_ratio",
                         "rolling_convention", "rolling_arm", "jkr_convention", "bond_formation_time_s", "bond_contact_radius_factor"});
  law.normal = read_part(*section, dem::ContactSlot::Normal, law.normal);
  law.damping = read_part(*section, dem::ContactSlot::Damping, law.damping);
  law.tangential = read_part(*section, dem::ContactSlot::Tangential, law.tangential);
  law.rolling = read_part(*section, dem::ContactSlot::Rolling, law.rolling);
  law.cohesion = read_part(*section, dem::ContactSlot::Cohesion, law.cohesion);
  law.bond = read_part(*section, dem::ContactSlot::Bond, law.bond);
  dem::ContactSlot declared_by{};
  if (const std::string conflict = dem::part_conflict(law, &declared_by); !conflict.empty())
    section->fail(std::string(dem::slot_name(declared_by)), conflict);
  // which published form of the rolling and JKR parts (dem/contact/contact_law.h); EDEM's by default, as the paper's values are
  auto convention = [&](const char* key, bool used, const char* unused_reason, auto find, auto& value) {
    if (!section->has(key)) return;
    if (!used) section->fail(key, unused_reason);
    try {
      value = find(section->required<std::string>(key));
    } catch (const std::invalid_argument& e) {
      section->fail(key, e.what());
    }
  };
  convention("rolling_convention", law.rolling != dem::RollingPart::None, "has no effect with 'rolling: none'",
             dem::find_rolling_convention, law.rolling_convention);
  convention("rolling_arm", law.rolling != dem::RollingPart::None && law.rolling_convention == dem::RollingConvention::Edem,
             "is the arm of rolling_convention 'edem' only", dem::find_rolling_arm, law.rolling_arm);
  convention("jkr_convention", law.cohesion == dem::CohesionPart::Jkr, "only used by 'cohesion: jkr'",
             dem::find_jkr_convention, law.jkr_convention);
  if (section->has("rolling_damping_ratio")) {
    if (law.rolling != dem::RollingPart::ElasticPlasticSpringDashpot)
      section->fail("rolling_damping_ratio", "only used by 'rolling: epsd'");
    law.rolling_damping_ratio = section->required<double>("rolling_damping_ratio", Range::closed(0.0, 1.0));
  }
  // EDEM's bond formation time and contact radius (as a multiple of the particle radius: the paper's 1.2)
  for (const char* key : {"bond_formation_time_s", "bond_contact_radius_factor"})
    if (section->has(key) && law.bond != dem::BondPart::ParallelBond)
      section->fail(key, "only used by 'bond: parallel_bond'");
  law.bond_formation_time_s =
      section->optional<double>("bond_formation_time_s", law.bond_formation_time_s, Range::non_negative());
  // below 1 not even touching spheres would bond; at 2 equal spheres bond up to two diameters apart, past a
  // neighbour between them
  law.bond_contact_radius_factor =
      section->optional<double>("bond_contact_radius_factor", law.bond_contact_radius_factor, Range::closed(1.0, 2.0));
  return law;
}

TimeSpec read_time(const YamlSection& root) {
  const YamlSection time = root.section("time");
  expect_keys(time, {"step_s", "safety_fraction", "allow_unstable_step", "duration_s", "stop_when"});
  TimeSpec spec;
  spec.step_at = SceneKey(time, "step_s");
  spec.safety_fraction_at = SceneKey(time, "safety_fraction");
  if (time.has("step_s")) {
    // A number of seconds or the word auto.
    const std::string text = time.optional<std::string>("step_s", "auto");
    if (text != "auto") {
      try {
        spec.step_s = time.required<double>("step_s", Range::positive());
      } catch (const SceneError&) {
        time.fail("step_s", "must be a time step in seconds > 0 or 'auto', got '" + text + "'");
      }
    }
  }
  spec.safety_fraction = time.optional<double>("safety_fraction", 0.2, Range::open_closed(0.0, 1.0));
  spec.allow_unstable_step = time.optional<bool>("allow_unstable_step", false);
  if (spec.step_s && time.has("safety_fraction"))
    time.fail("safety_fraction", "only used with 'step_s: auto'");
  if (one_of(time, "duration_s", "stop_when")) {
    spec.duration_s = time.required<double>("duration_s", Range::positive());
  } else {
    const YamlSection stop = time.section("stop_when");
    expect_keys(stop, {"kinetic_energy_below_J", "rms_speed_below_m_s", "bulk_speed_below_m_s", "check_every_s",
                       "min_time_s", "max_time_s", "hold_s", "released_by_wall"});
    StopWhenSpec s;
    const std::string_view key = exactly_one(stop, {"kinetic_energy_below_J", "rms_speed_below_m_s", "bulk_speed_below_m_s"});
    s.measure = key == "kinetic_energy_below_J" ? StopWhenSpec::Measure::KineticEnergy
                : key == "rms_speed_below_m_s"  ? StopWhenSpec::Measure::RmsSpeed
                                                : StopWhenSpec::Measure::BulkSpeed;
    s.below = stop.required<double>(key, Range::positive());
    s.check_every_s = stop.optional<double>("check_every_s", 0.01, Range::positive());
    s.min_time_s = stop.optional<double>("min_time_s", 0.0, Range::non_negative());
    s.max_time_s = stop.required<double>("max_time_s", Range::positive());
    s.hold_s = stop.optional<double>("hold_s", 0.0, Range::non_negative());
    if (!(s.max_time_s > s.min_time_s))
      stop.fail("max_time_s", "must be greater than min_time_s (" + std::to_string(s.min_time_s) + " s)");
    s.released_by_wall = stop.optional<std::string>("released_by_wall", "");
    s.released_by_wall_at = SceneKey(stop, "released_by_wall");
    spec.stop_when = s;
  }
  return spec;
}

OutputSpec read_output(const YamlSection& root) {
  OutputSpec spec;
  spec.fields = snapshot_field_names();
  const auto output = root.optional_section("output");
  if (!output) return spec;
  expect_keys(*output, {"snapshot_interval_s", "series_interval_s", "fields", "walls", "wall_chord_m", "bonds",
                        "state_file", "checkpoint_interval_s", "checkpoint_wall_minutes"});
  spec.bonds = output->optional<bool>("bonds", spec.bonds);
  spec.walls = output->optional<bool>("walls", spec.walls);
  spec.wall_chord_m = output->optional<double>("wall_chord_m", spec.wall_chord_m, Range::positive());
  if (output->has("state_file")) {
    // a file of the output folder, beside run.h5 (a later scene names it relative to its own folder)
    spec.state_file = output->required<std::string>("state_file");
    const std::filesystem::path name(spec.state_file);
    if (!is_plain_name(spec.state_file, "-.") || spec.state_file.front() == '.' || name.extension() != ".h5" ||
        spec.state_file == "run.h5")
      output->fail("state_file", "must be a file name ending in .h5 (letters, digits, '_', '-', '.'), written to the "
                                 "output folder beside run.h5, got '" + spec.state_file + "'");
  }
  if (output->has("checkpoint_interval_s"))
    spec.checkpoint_interval_s = output->required<double>("checkpoint_interval_s", Range::positive());
  if (output->has("checkpoint_wall_minutes"))
    spec.checkpoint_wall_minutes = output->required<double>("checkpoint_wall_minutes", Range::positive());
  if (output->has("snapshot_interval_s"))
    spec.snapshot_interval_s = output->required<double>("snapshot_interval_s", Range::positive());
  spec.series_interval_s = output->optional<double>("series_interval_s", spec.series_interval_s, Range::positive());
  if (output->has("fields")) {
    const auto asked = output->required<std::vector<std::string>>("fields");
    std::set<std::string> wanted{"position", "radius", "id"};  // needed to draw and to restart a bed
    for (const std::string& field : asked) {
      const auto& names = snapshot_field_names();
      if (std::find(names.begin(), names.end(), field) == names.end()) {
        std::string allowed;
        for (const auto& name : names) allowed += (allowed.empty() ? "" : ", ") + name;
        output->fail("fields", "unknown field '" + field + "' (fields: " + allowed + ")");
      }
      wanted.insert(field);
    }
    spec.fields.clear();
    for (const auto& name : snapshot_field_names())
      if (wanted.count(name) > 0) spec.fields.push_back(name);
  }
  return spec;
}

// checks: the blow-up limits (docs/robustness.md), each with its default.
dem::BlowUpLimits read_checks(const YamlSection& root) {
  dem::BlowUpLimits limits;
  const auto checks = root.optional_section("checks");
  if (!checks) return limits;
  expect_keys(*checks, {"max_overlap_fraction", "kinetic_energy_jump_factor", "check_every_steps"});
  limits.max_overlap_fraction =
      checks->optional<double>("max_overlap_fraction", limits.max_overlap_fraction, Range::positive());
  limits.kinetic_energy_jump_factor =
      checks->optional<double>("kinetic_energy_jump_factor", limits.kinetic_energy_jump_factor, Range::greater_than(1.0));
  limits.check_every_steps =
      checks->optional<std::int64_t>("check_every_steps", limits.check_every_steps, Range::positive());
  return limits;
}

// The material names of a scene, checked where they are used.
class MaterialNames {
 public:
  explicit MaterialNames(const std::vector<MaterialSpec>& materials) {
    for (const auto& m : materials) names_.push_back(m.material.name);
  }
  void check(const std::string& name, const SceneKey& at) const {
    if (std::find(names_.begin(), names_.end(), name) != names_.end()) return;
    std::string known;
    for (const auto& n : names_) known += (known.empty() ? "'" : ", '") + n + "'";
    at.fail("unknown material '" + name + "' (materials: " + known + ")");
  }

 private:
  std::vector<std::string> names_;
};

std::vector<MaterialSpec> read_materials(const YamlSection& root) {
  std::vector<MaterialSpec> out;
  for (const auto& [name, section] : root.named_sections("materials")) {
    expect_keys(section, {"density_kg_m3", "shear_modulus_Pa", "poisson_ratio"});
    MaterialSpec m;
    m.material.name = name;
    m.material.density_kg_m3 = section.required<double>("density_kg_m3", Range::positive());
    m.material.shear_modulus_Pa = section.required<double>("shear_modulus_Pa", Range::positive());
    m.material.poisson_ratio = section.required<double>("poisson_ratio", Range::open(-1.0, 0.5));
    m.at = SceneKey(section, "density_kg_m3");
    out.push_back(m);
  }
  if (out.empty()) root.fail("materials", "needs at least one material");
  return out;
}

// EDEM's "Hertz-Mindlin with Bonding" values of a material pair (dem/contact/bonds.h).
dem::BondProperties read_bond(const YamlSection& bond, const Vec3& gravity) {
  expect_keys(bond, {"normal_stiffness_N_m3", "shear_stiffness_N_m3", "normal_strength_Pa", "shear_strength_Pa",
                     "disc_radius_m", "rate", "confinement", "yield"});
  dem::BondProperties b;
  b.normal_stiffness_N_m3 = bond.required<double>("normal_stiffness_N_m3", Range::positive());
  b.shear_stiffness_N_m3 = bond.required<double>("shear_stiffness_N_m3", Range::positive());
  b.normal_strength_Pa = bond.required<double>("normal_strength_Pa", Range::positive());
  b.shear_strength_Pa = bond.required<double>("shear_strength_Pa", Range::positive());
  b.radius_m = bond.required<double>("disc_radius_m", Range::positive());
  // rate: strength x (1 + C log10(max(rate / rate_ref, 1))), dem/contact/bond_strength.h
  if (const auto rate = bond.optional_section("rate")) {
    expect_keys(*rate, {"gain_per_decade", "reference_strain_rate_1_s"});
    b.rate_strength_gain_per_decade = rate->required<double>("gain_per_decade", Range::non_negative());
    b.reference_strain_rate_1_s = rate->required<double>("reference_strain_rate_1_s", Range::positive());
  }
  // confinement: strength + k_conf rho_bulk |g| depth at formation, dem/contact/bond_strength.h
  if (const auto confinement = bond.optional_section("confinement")) {
    expect_keys(*confinement, {"strength_per_overburden_stress", "bulk_density_kg_m3"});
    if (!(gravity.norm() > 0.0))
      confinement->fail("strength_per_overburden_stress", "needs gravity: without it there is no overburden");
    b.confinement_strength_ratio =
        confinement->required<double>("strength_per_overburden_stress", Range::non_negative());
    b.confinement_bulk_density_kg_m3 = confinement->required<double>("bulk_density_kg_m3", Range::positive());
  }
  // yield: a bond over its strength is held at it and breaks after this plastic displacement (dem/contact/bonds.h);
  // 0, or without the section, the bond is EDEM's brittle one (a file may write the 0, so that a calibration can vary it)
  if (const auto yield = bond.optional_section("yield")) {
    expect_keys(*yield, {"break_plastic_displacement_m"});
    b.break_plastic_displacement_m = yield->required<double>("break_plastic_displacement_m", Range::non_negative());
  }
  return b;
}

// EEPA normal law values of a material pair (dem/contact/eepa.h); the defaults are the elastic Hertz law.
dem::EepaProperties read_eepa(const YamlSection& section) {
  expect_keys(section, {"plasticity_ratio", "exponent", "reference_overlap_fraction", "pull_off_force_N",
                        "adhesive_stiffness_N_m_x", "adhesive_exponent"});
  dem::EepaProperties e;
  e.plasticity_ratio = section.required<double>("plasticity_ratio", Range::closed_open(0.0, 1.0));
  e.exponent = section.optional<double>("exponent", e.exponent, Range::open_closed(0.0, 3.0));
  if (section.has("reference_overlap_fraction") && e.exponent == 1.5)
    section.fail("reference_overlap_fraction", "only used with an exponent other than 1.5 (at 1.5 k1 is Hertz's)");
  e.reference_overlap_fraction =
      section.optional<double>("reference_overlap_fraction", e.reference_overlap_fraction, Range::open_closed(0.0, 1.0));
  e.pull_off_force_N = section.optional<double>("pull_off_force_N", 0.0, Range::non_negative());
  e.adhesive_stiffness_N_m_x = section.optional<double>("adhesive_stiffness_N_m_x", 0.0, Range::non_negative());
  if (section.has("adhesive_exponent") && e.adhesive_stiffness_N_m_x == 0.0)
    section.fail("adhesive_exponent", "only used with adhesive_stiffness_N_m_x > 0");
  e.adhesive_exponent = section.optional<double>("adhesive_exponent", e.adhesive_exponent, Range::open_closed(0.0, 3.0));
  return e;
}

// Water content scaling of a pair's surface energy and bond strengths (dem/contact/moisture.h).
dem::MoistureProperties read_moisture(const YamlSection& section, const dem::PairProperties& pair) {
  expect_keys(section, {"water_content", "reference_water_content", "surface_energy_slope_per_pct",
                        "surface_energy_curvature_per_pct2", "bond_strength_slope_per_pct",
                        "bond_strength_curvature_per_pct2"});
  dem::MoistureProperties w;
  w.enabled = true;
  w.water_content = section.required<double>("water_content", Range::non_negative());
  w.reference_water_content = section.required<double>("reference_water_content", Range::non_negative());
  for (const char* key : {"surface_energy_slope_per_pct", "surface_energy_curvature_per_pct2"})
    if (section.has(key) && !(pair.surface_energy_J_m2 > 0.0))
      section.fail(key, "has no effect: the pair has no surface_energy_J_m2");
  for (const char* key : {"bond_strength_slope_per_pct", "bond_strength_curvature_per_pct2"})
    if (section.has(key) && !pair.bond.enabled()) section.fail(key, "has no effect: the pair has no bond");
  w.surface_energy_slope_per_pct = section.optional<double>("surface_energy_slope_per_pct", 0.0);
  w.surface_energy_curvature_per_pct2 = section.optional<double>("surface_energy_curvature_per_pct2", 0.0);
  w.bond_strength_slope_per_pct = section.optional<double>("bond_strength_slope_per_pct", 0.0);
  w.bond_strength_curvature_per_pct2 = section.optional<double>("bond_strength_curvature_per_pct2", 0.0);
  auto check_factor = [&](const char* what, double slope, double curvature) {
    const double f = dem::moisture_factor(w.water_content, w.reference_water_content, slope, curvature);
    if (!(f >= 0.0))
      section.fail("water_content", fmt::format("the {} factor 1 + a dw + b dw^2 is {:.4g} at this water content "
                                                "(dw = {:.4g} percentage points): it must be >= 0",
                                                what, f, 100.0 * (w.water_content - w.reference_water_content)));
  };
  check_factor("surface energy", w.surface_energy_slope_per_pct, w.surface_energy_curvature_per_pct2);
  check_factor("bond strength", w.bond_strength_slope_per_pct, w.bond_strength_curvature_per_pct2);
  return w;
}

std::vector<InteractionSpec> read_interactions(const YamlSection& root, const MaterialNames& names,
                                               const dem::ContactLaw& law, const Vec3& gravity) {
  std::vector<InteractionSpec> out;
  std::map<std::pair<std::string, std::string>, std::string> seen;  // sorted pair -> its key path
  for (const YamlSection& item : root.section_list("interactions")) {
    for (const auto& part : dem::part_table())  // the keys the contact parts declare (surface_energy_J_m2, eepa, ...)
      for (const auto& k : part.pair_keys) item.has(k.key);
    expect_keys(item, {"pair", "restitution", "friction_static", "friction_rolling", "moisture"});
    InteractionSpec spec;
    spec.at = SceneKey(item, "pair");
    const auto pair = item.required<std::vector<std::string>>("pair");
    if (pair.size() != 2) item.fail("pair", "must name two materials: [a, b]");
    spec.pair = {pair[0], pair[1]};
    names.check(pair[0], spec.at);
    names.check(pair[1], spec.at);
    const auto sorted = std::minmax(pair[0], pair[1]);
    const auto [previous, inserted] = seen.emplace(std::pair(sorted.first, sorted.second), spec.at.path());
    if (!inserted) item.fail("pair", "the pair " + pair[0] + "-" + pair[1] + " is already given at " + previous->second);
    dem::PairProperties& p = spec.properties;
    p.restitution = item.required<double>("restitution", Range::open_closed(0.0, 1.0));
    p.friction_static = item.required<double>("friction_static", Range::non_negative());
    p.friction_rolling = item.required<double>("friction_rolling", Range::non_negative());
    // A value the scene's law does not use is an error in the scene itself, but a materials file holds a
    // material's whole calibration (friction, JKR, bonds) for every scene that reads it: there such a value
    // is read and checked as usual, then left out, and the scene's summary names it.
    const bool from_library = item.from_materials_file();
    auto unused = [&](const char* key, const std::string& why, const std::string& advice) {
      if (!from_library) item.fail(key, "has no effect " + why + "; " + advice);
      spec.unused_from_materials_file.push_back(item.key_path(key) + " (" + why + ")");
    };
    p.surface_energy_J_m2 = item.optional<double>("surface_energy_J_m2", 0.0, Range::non_negative());
    if (p.surface_energy_J_m2 > 0 && law.cohesion == dem::CohesionPart::None) {
      unused("surface_energy_J_m2", "with contact_law.cohesion 'none'", "remove it or choose a cohesion part");
      p.surface_energy_J_m2 = 0.0;
    }
    if (const auto bond = item.optional_section("bond")) {
      const dem::BondProperties bond_properties = read_bond(*bond, gravity);
      if (law.bond != dem::BondPart::ParallelBond)
        unused("bond", "without contact_law.bond 'parallel_bond'", "remove it or choose the bond part");
      else
        p.bond = bond_properties;
    }
    if (const auto eepa = item.optional_section("eepa")) {
      const auto eepa_properties = read_eepa(*eepa);
      if (law.normal != dem::NormalPart::Eepa)
        unused("eepa", "without contact_law.normal 'eepa'", "remove it or choose the eepa normal part");
      else
        p.eepa = eepa_properties;
    }
    // the plain numbers the parts declare (parts/part_list.h): read for the part in use, refused (or left out, from
    // a materials file) for a part the law does not use
    for (const auto& part : dem::part_table())
      for (const auto& k : part.pair_keys) {
        if (!k.generic) continue;
        const std::string key(k.key);
        const std::string use = std::string("contact_law.") + std::string(dem::slot_name(part.slot)) + " '" +
                                std::string(part.name) + "'";
        if (!dem::uses_part(law, part)) {
          if (item.has(key)) unused(key.c_str(), "without " + use, "remove it or choose that part");
          continue;
        }
        if (!item.has(key)) {
          if (k.required) item.fail(key, "is required by " + use + " (" + std::string(k.description) + ")");
          continue;
        }
        p.part_values.emplace_back(key, item.required<double>(key, k.required ? Range::positive() : Range::non_negative()));
      }
    if (const auto moisture = item.optional_section("moisture")) p.moisture = read_moisture(*moisture, p);
    out.push_back(spec);
  }
  return out;
}

// Every pair of materials that can meet needs an interaction: particles with particles, particles
// with walls (walls never touch each other).
void check_pairs_complete(const SceneSpec& spec, const YamlSection& root) {
  auto has_pair = [&](const std::string& a, const std::string& b) {
    return std::any_of(spec.interactions.begin(), spec.interactions.end(), [&](const InteractionSpec& i) {
      return (i.pair[0] == a && i.pair[1] == b) || (i.pair[0] == b && i.pair[1] == a);
    });
  };
  std::vector<std::string> particle_materials;
  for (const auto& source : spec.particles) {
    const std::string& m = std::visit([](const auto& s) -> const std::string& { return s.material; }, source);
    if (std::find(particle_materials.begin(), particle_materials.end(), m) == particle_materials.end())
      particle_materials.push_back(m);
  }
  auto missing = [&](const std::string& a, const std::string& b, const std::string& why) {
    root.fail("interactions", "no interaction for the pair [" + a + ", " + b + "] (" + why +
                                  "); every pair of materials that can meet needs restitution and friction");
  };
  for (std::size_t i = 0; i < particle_materials.size(); ++i)
    for (std::size_t j = i; j < particle_materials.size(); ++j) {
      const auto& a = particle_materials[i];
      const auto& b = particle_materials[j];
      if (!has_pair(a, b))
        missing(a, b, a == b ? "particles of '" + a + "' meet each other" : "particles of '" + a + "' meet particles of '" + b + "'");
    }
  for (const auto& wall : spec.walls)
    for (const auto& p : particle_materials)
      if (!has_pair(p, wall.material))
        missing(p, wall.material, "particles of '" + p + "' meet wall '" + wall.name + "' of '" + wall.material + "'");
}

// Bonded clods hold together only through bonds: the law's bond part and bond values for the soil's own pair.
void check_bonded_clods(const SceneSpec& spec) {
  for (const auto& source : spec.particles) {
    const auto* bed = std::get_if<SoilBedSourceSpec>(&source);
    if (bed == nullptr || bed->request.clod_kind != dem::ClodKind::Bonded) continue;
    if (spec.law.bond != dem::BondPart::ParallelBond)
      bed->kind_at.fail("bonded clods need contact_law.bond 'parallel_bond' (or use 'clod_kind: rigid')");
    const auto pair = std::find_if(spec.interactions.begin(), spec.interactions.end(), [&](const InteractionSpec& i) {
      return i.pair[0] == bed->material && i.pair[1] == bed->material;
    });
    if (pair != spec.interactions.end() && !pair->properties.bond.enabled())
      bed->kind_at.fail("bonded clods of '" + bed->material + "' need a 'bond' in the [" + bed->material + ", " +
                        bed->material + "] interaction (at " + pair->at.path() + ")");
  }
}

}  // namespace

SceneSpec read_scene(const YamlDocument& document) {
  const YamlSection root = document.root();
  expect_keys(root, {"name", "description", "seed", "time", "gravity_m_s2", "domain", "neighbor", "contact_law",
                     "materials", "interactions", "walls", "particles", "output", "checks", "machine", "measure", "files_relative_to"});
  SceneSpec spec;
  root.optional<std::string>("files_relative_to", "");  // applied when the document was read (yaml_document.cpp)
  spec.source_name = document.source_name();
  spec.materials_file = document.materials_file();
  spec.name = std::filesystem::path(document.source_name()).stem().string();
  spec.name = root.optional<std::string>("name", spec.name);
  if (!is_plain_name(spec.name, "-.") || spec.name.front() == '.')
    root.fail("name", "a scene name is letters, digits, '_', '-' and '.' (it names the output folder), got '" +
                          spec.name + "'");
  spec.description = root.optional<std::string>("description", "");
  spec.seed = static_cast<std::uint64_t>(root.optional<std::int64_t>("seed", 12345, Range::non_negative()));
  spec.time = read_time(root);
  spec.gravity = root.optional<Vec3>("gravity_m_s2", spec.gravity);

  const YamlSection domain = root.section("domain");
  expect_keys(domain, {"lo_m", "lo", "hi_m", "hi", "outside"});
  const std::string_view domain_hi = domain.spelling("hi_m", "hi");
  spec.domain_lo = domain.required<Vec3>(domain.spelling("lo_m", "lo"));
  spec.domain_hi = domain.required<Vec3>(domain_hi);
  spec.remove_outside = domain.optional_enum<bool>("outside", false, {{"stop", false}, {"remove", true}});
  if ((spec.domain_hi.array() <= spec.domain_lo.array()).any()) domain.fail(domain_hi, "must be above lo_m in x, y and z");
  spec.domain_at = SceneKey(root, "domain");

  if (const auto neighbor = root.optional_section("neighbor")) {
    expect_keys(*neighbor, {"skin_m"});
    if (neighbor->has("skin_m")) spec.skin_m = neighbor->required<double>("skin_m", Range::positive());
  }
  spec.law = read_contact_law(root);
  spec.materials = read_materials(root);
  const MaterialNames names(spec.materials);
  spec.interactions = read_interactions(root, names, spec.law, spec.gravity);

  std::set<std::string> wall_names;
  for (const YamlSection& wall : root.optional_section_list("walls")) {
    WallSpec w = read_wall(wall);
    names.check(w.material, w.material_at);
    if (!wall_names.insert(w.name).second) w.name_at.fail("another wall is named '" + w.name + "'");
    spec.walls.push_back(std::move(w));
  }
  if (spec.time.stop_when && !spec.time.stop_when->released_by_wall.empty() &&
      wall_names.count(spec.time.stop_when->released_by_wall) == 0)
    spec.time.stop_when->released_by_wall_at.fail("no wall is named '" + spec.time.stop_when->released_by_wall +
                                                  "' (walls: " + fmt::format("{}", fmt::join(wall_names, ", ")) + ")");
  spec.particles = read_particles(root, spec.seed);
  for (const auto& source : spec.particles)
    std::visit([&](const auto& s) { names.check(s.material, s.material_at); }, source);
  spec.output = read_output(root);
  spec.checks = read_checks(root);
  spec.machine = read_machine_section(root);
  std::optional<double> one_clod_diameter_m;  // a one-clod bed's sphere clod labels a penetration run
  if (!spec.particles.empty())
    if (const auto* bed = std::get_if<SoilBedSourceSpec>(&spec.particles.front());
        bed != nullptr && bed->request.one_clod && bed->classes.front().clod->kind == dem::ClodShape::Kind::Sphere)
      one_clod_diameter_m = 2 * bed->classes.front().clod->semi_axes_m.x();
  spec.measure = read_measure_section(root, one_clod_diameter_m);

  document.reject_unknown_keys();
  check_pairs_complete(spec, root);
  check_bonded_clods(spec);
  spec.scene_text = document.text();
  return spec;
}

}  // namespace rollsim::app
