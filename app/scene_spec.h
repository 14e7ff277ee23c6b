#pragma once
// A scene as plain data (MuJoCo's mjSpec): what the YAML file says, checked key by key, before any
// solver state exists. read_scene() fills it from a YamlDocument; compile() (scene_compiler.h) turns
// it into a dem::Model and dem::State. Every value that a later check can refuse keeps a SceneKey, so
// an error found while compiling (a mesh that does not load, a dt above the stable bound, a region too
// small for its spheres) still names the file, the line and the key.
//
// The keys, their units, defaults and ranges are documented in docs/scene-format.md.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "app/machine_section.h"
#include "app/measure_section.h"
#include "app/yaml_document.h"
#include "dem/blowup_monitor.h"
#include "dem/contact/contact_law.h"
#include "dem/geometry/roller_spec.h"
#include "dem/geometry/shape.h"
#include "dem/interaction_table.h"
#include "dem/material.h"
#include "dem/beds/region_fill.h"
#include "dem/beds/soil_bed_builder.h"
#include "dem/types.h"
#include "dem/wall.h"

namespace rollsim::app {

// Where a value came from: a key of a map in the scene file. Default-constructed (a spec built in
// code) it has no place, and its errors carry only the key path.
class SceneKey {
 public:
  SceneKey() = default;
  SceneKey(YamlSection section, std::string key);
  explicit SceneKey(std::string key_path) : key_(std::move(key_path)) {}

  // Throws SceneError at this key (file:line:column: key 'a.b': reason).
  [[noreturn]] void fail(const std::string& reason) const;
  std::string path() const;  // "walls[1].shape.file"

 private:
  std::optional<YamlSection> section_;
  std::string key_;
};

struct MaterialSpec {
  dem::Material material;
  SceneKey at;  // materials.<name>
};

struct InteractionSpec {
  std::array<std::string, 2> pair;  // material names, in file order
  dem::PairProperties properties;
  SceneKey at;  // interactions[i].pair
  // Values the materials file gives that this scene's contact law does not use (key path and why): read,
  // checked and left out (scene_spec.cpp read_interactions); the run's log names them.
  std::vector<std::string> unused_from_materials_file;
};

// A mesh wall before its file is read: compile() loads it (dem/geometry/mesh_loader.h).
struct MeshFileSpec {
  std::filesystem::path file;  // absolute, resolved against the scene file's folder; exists
  double scale_to_m = 1.0;     // multiplies every coordinate (1e-3 for a CAD export in mm)
};

// The analytic shapes are built (and checked by their constructors) while reading.
// A roller body in the machine file's words (type cylinder, cone or frustum; dem/geometry/roller_spec.h) is built
// as the machine's rollers are (dem/geometry/roller_geometry.h).
using ShapeSpec = std::variant<dem::geometry::InfinitePlane, dem::geometry::RectanglePlate, dem::geometry::Box,
                               dem::geometry::Cylinder, dem::geometry::Frustum, MeshFileSpec, dem::geometry::RollerSpec>;

struct WallSpec {
  std::string name;      // [A-Za-z0-9_]+, unique: it names the wall's series in run.h5
  std::string material;  // a key of materials
  ShapeSpec shape;
  dem::Vec3 position = dem::Vec3::Zero();  // m, world frame origin of the shape's local frame
  dem::Quat orientation = dem::Quat::Identity();
  dem::WallMotion motion;                  // Fixed unless a motion section is given
  dem::Vec3 torque_reference = dem::Vec3::Zero();  // m, world frame at t = 0
  SceneKey name_at, material_at, shape_at;
};

struct FillSourceSpec {
  dem::FillRequest request;  // region, sizes, fractions, count or solid fraction, gap, seed
  std::string material;
  SceneKey region_at, amount_at, material_at;  // amount: count or solid_fraction
};

struct LammpsSourceSpec {
  std::filesystem::path file;  // absolute; exists
  std::string material;
  SceneKey file_at, material_at;
};

// One size class of a soil bed's table: its clods' volume (a template is packed for it), or fines.
struct SoilBedClassSpec {
  std::string size_class;              // a size_class_mm label of the table, e.g. "70-109"
  std::optional<dem::ClodShape> clod;  // nullopt: loose elementary spheres (fines); a mesh file exists
  SceneKey at;                         // classes[i].size_class
};

// A tilled-soil bed (dem/beds/soil_bed_builder.h) built from a clod size table: clods by particle replacement and
// fines, placed loose in the bin [0, L] x [0, W] x [0, H] (floor at z = 0), to settle in the scene's walls.
struct SoilBedSourceSpec {
  dem::SoilBedRequest request;  // bin, solid fractions, clod kind, packing, templates per class, seed (classes,
                                // material and density are set by compile())
  std::filesystem::path size_table;  // absolute; exists (read by compile())
  std::vector<SoilBedClassSpec> classes;
  std::string material;
  // template_cache_dir: packed clod templates are kept here (dem::ClodTemplateCache) and read back bit for
  // bit by later runs, so a sweep of many runs packs each clod once; empty: packed in memory every run.
  std::filesystem::path template_cache_dir;
  // template_library_dir: a folder of templates shipped with the project (data/clod_templates/), read first
  // and never written; empty: none.
  std::filesystem::path template_library_dir;
  SceneKey table_at, classes_at, bin_at, kind_at, loose_at, material_at;
};

// A whole saved state (dem/io/state_file.h), e.g. a bed a run wrote with output.state_file: its particles,
// bonds, clumps and contact histories, started at t = 0 in this scene's walls.
struct StateFileSourceSpec {
  std::filesystem::path file;  // absolute; exists
  std::string material;        // of every particle; the file's masses must follow its density
  SceneKey file_at, material_at;
};

using ParticleSourceSpec = std::variant<FillSourceSpec, LammpsSourceSpec, SoilBedSourceSpec, StateFileSourceSpec>;

// Stop once the kinetic energy has fallen below a threshold (a bed at rest).
struct StopWhenSpec {
  // What is at rest below `below`: the total translational + rotational kinetic energy (J); the particles'
  // root-mean-square speed sqrt(sum m v^2 / sum m) (m/s), which does not depend on how much soil there is (one
  // key, a clod's size, then selects a test whose sample must come to rest); or the speed of the free particles'
  // centre of mass |sum m v| / sum m (m/s), for one sample (a clod on its plate): blind to a few spheres ringing on
  // their bonds inside it (a bonded clod's sphere held by a bond where no contact damps it rings on undamped, as
  // EDEM's undamped bonds let it), which keep the RMS speed up while the sample itself is at rest.
  enum class Measure { KineticEnergy, RmsSpeed, BulkSpeed };
  Measure measure = Measure::KineticEnergy;
  double below = 0.0;  // J or m/s, the measure's
  // the stop_reason a stop by this measure writes
  const char* stop_reason() const {
    return measure == Measure::KineticEnergy ? "kinetic_energy_below"
                                             : (measure == Measure::RmsSpeed ? "rms_speed_below" : "bulk_speed_below");
  }
  double check_every_s = 0.01;          // simulated seconds between checks
  double min_time_s = 0.0;              // never stop before this
  double max_time_s = 0.0;              // stop here even if still moving
  // the criterion must hold at every check for this long (0: the first check below stops): a clod ringing on its
  // plate passes through slow moments, at its turning points, without being at rest
  double hold_s = 0.0;
  // Never stop while this wall (by name) touches a particle: a lifted baffle has released the soil only once
  // nothing rests on it, whatever height the fill stands at. Empty: no such condition.
  std::string released_by_wall;
  SceneKey released_by_wall_at;
};

struct TimeSpec {
  std::optional<double> step_s;        // s; nullopt: "auto" = safety_fraction x Rayleigh time
  double safety_fraction = 0.2;        // of the Rayleigh time, for "auto"
  bool allow_unstable_step = false;    // accept a dt above the stable bound (0.4 T_R), with a warning
  std::optional<double> duration_s;    // exactly one of duration_s and stop_when
  std::optional<StopWhenSpec> stop_when;
  SceneKey step_at, safety_fraction_at;
};

struct OutputSpec {
  std::optional<double> snapshot_interval_s;  // s; nullopt: only the first and the last snapshot
  double series_interval_s = 1e-3;            // s, wall and energy series rows
  std::vector<std::string> fields;            // snapshot fields; always holds position, radius and id
  // every wall and roller as a triangle mesh in each snapshot (run.h5 walls/, run.xdmf wall_<name>), so ParaView
  // shows the machine in the soil; chords within wall_chord_m of curved surfaces
  bool walls = true;
  double wall_chord_m = 0.0005;
  bool bonds = false;  // the bonds as line segments with their forces in each snapshot (run.h5 bonds/, run.xdmf bonds)
  std::string state_file;  // a file name in the output folder: the final state, for later runs; "" for none
  // Checkpoints for `rollsim run --resume` (docs/robustness.md): every so much simulated time and/or
  // every so many wall-clock minutes; neither: none (except on SIGINT/SIGTERM).
  std::optional<double> checkpoint_interval_s;     // s, simulated
  std::optional<double> checkpoint_wall_minutes;   // min, wall clock
};

struct SceneSpec {
  std::string name;               // the scene's name (default: the file's stem): out/<name>, summary.json
  std::string description;
  std::string source_name;        // the scene file as named in messages
  std::string materials_file;     // the materials file it reads (`materials_file:`), as named in messages; or empty
  std::string scene_text;         // the scene as run: the file, or the tree after --set overrides
  std::uint64_t seed = 12345;
  TimeSpec time;
  dem::Vec3 gravity = dem::Vec3(0, 0, -9.81);  // m/s^2
  dem::Vec3 domain_lo = dem::Vec3::Zero(), domain_hi = dem::Vec3::Ones();  // m
  bool remove_outside = false;  // domain.outside: remove (EDEM's way) or stop (the default)
  SceneKey domain_at;
  std::optional<double> skin_m;   // Verlet skin, m; nullopt: the solver's default
  dem::ContactLaw law;
  std::vector<MaterialSpec> materials;
  std::vector<InteractionSpec> interactions;
  std::vector<WallSpec> walls;
  std::vector<ParticleSourceSpec> particles;
  OutputSpec output;
  dem::BlowUpLimits checks;  // the `checks:` section: blow-up detection (docs/robustness.md)
  std::optional<MachineSectionSpec> machine;  // a pass of a machine over the settled bed (app/machine_section.h)
  std::optional<MeasureSectionSpec> measure;  // the paper's measurements at the end (app/measure_section.h)
};

// The snapshot fields a run can write, in file order (dem/io/hdf5_run_layout.h).
const std::vector<std::string>& snapshot_field_names();

// Reads and checks every key of the scene; throws SceneError at the first problem. Checks that need
// no file beyond the scene (names, ranges, cross references, missing interaction pairs) are made here;
// meshes and LAMMPS files are only checked to exist.
SceneSpec read_scene(const YamlDocument& document);

}  // namespace rollsim::app
