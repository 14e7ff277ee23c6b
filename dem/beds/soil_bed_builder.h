#pragma once
// The tilled-soil bed: a soil bin filled from a clod size distribution (Table 1 of the paper: volume fractions per
// size class), each class either clods of one diameter (templates by particle replacement, dem/beds/clod_templates.h)
// or loose elementary spheres (fines), placed loose at random positions and orientations (seeded), then settled
// under gravity. The clods' own sizes make the top surface rough, as on a tilled field. The bed is saved and
// read back with dem/io/state_file.h, so later runs start from it instead of building it again.
//
// Volume fractions are of the soil's solid volume, i.e. of its mass: a clod counts the volume of its spheres.
// Each clod class gets the whole number of clods that comes closest to its share; the fines take their share as
// a number of spheres. With the soil's solid volume set to L W D phi_bed, the settled bed is about D deep.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dem/beds/clod_templates.h"
#include "dem/model.h"
#include "dem/simulation.h"
#include "dem/state.h"

namespace rollsim::dem {

struct ClodSizeClass {
  std::string label;           // as in the table, e.g. "70-109" (mm)
  double volume_fraction = 0;  // share of the soil's solid volume, 0..1
  double clod_diameter_m = 0;  // the clods that stand for the class; 0: loose elementary spheres (fines)
  // the clod volume when it is not a sphere of clod_diameter_m (an ellipsoid or a mesh, from a scene)
  std::optional<ClodShape> clod_shape;

  bool is_clod() const { return clod_shape.has_value() || clod_diameter_m > 0; }
  ClodShape shape() const { return clod_shape ? *clod_shape : ClodShape::sphere(clod_diameter_m); }
};

// Reads a size-distribution table with the columns size_class_mm, count, volume_fraction_pct (Table 1 of the
// paper); diameter_of gives each class's clod diameter (m, 0 for fines) by its label. Throws
// std::invalid_argument for a missing column, a fraction that is not a number >= 0, a label diameter_of lacks,
// or fractions that do not sum to 100 % within 1 % (they are used normalised); the message names file and line.
std::vector<ClodSizeClass> read_clod_size_distribution(const std::filesystem::path& csv,
                                                       const std::map<std::string, double>& diameter_of);

// The paper's choice: "<=10" and "10-29" as loose 10 mm spheres; "30-69", "70-109", "110-150" as clods of 50, 90
// and 130 mm (their median diameters).
std::map<std::string, double> paper_clod_diameters();

struct SoilBedRequest {
  Vec3 bin_m = Vec3(0.6, 0.4, 0.15);  // length x, width y, depth z: the bin [0, L] x [0, W], floor at z = 0
  std::vector<ClodSizeClass> classes;
  double bed_solid_fraction = 0.5;    // of the settled bed; the soil's solid volume is L W D times this
  ClodKind clod_kind = ClodKind::Bonded;
  ClodPackingOptions packing;         // the elementary sphere and how templates are packed
  int templates_per_class = 2;        // distinct packings per clod size (seeds packing.seed, packing.seed + 1, ...)
  std::int32_t material = 0;          // the soil's material index
  double density_kg_m3 = 2680.0;      // the soil's density (the material's)
  std::uint64_t seed = 12345;         // positions, orientations and template choice
  double loose_solid_fraction = 0.2;  // of the loose arrangement the bed settles from (sets its height)
  // A "bed" of exactly one clod (the penetrometer's and the compression test's sample): the table's only class
  // gets one clod whatever bin_m and bed_solid_fraction say, so that one key (the clod's size) selects the test.
  bool one_clod = false;
  // How the one clod is set down: turned at random (the seed's rotation), or on its flattest face, as the lab's
  // clods were "placed horizontally" (the paper's section 2.2.4): of kFlattestFaceCandidates rotations drawn from
  // the seed, the one that brings the clod's centre of mass lowest over its lowest sphere. A round clod of spheres
  // turned at random may rest on one sphere and roll out from under the needle.
  bool one_clod_on_flattest_face = false;
  static constexpr int kFlattestFaceCandidates = 64;
};

struct SoilBedClass {
  ClodSizeClass size_class;
  std::int64_t clods = 0;         // clods placed (0 for fines)
  std::int64_t spheres = 0;       // elementary spheres of the class
  double solid_volume_m3 = 0;     // their volume
  double achieved_fraction = 0;   // of the bed's solid volume
};

struct SoilBedPlan {
  std::vector<SoilBedClass> classes;
  double solid_volume_m3 = 0;  // the bed's, as planned (whole clods)
  double target_solid_volume_m3 = 0;
};

// How many clods and fines each class gets.
SoilBedPlan plan_soil_bed(const SoilBedRequest& request, ClodTemplateCache& cache);

// The loose bed: clods (random template of their size, random orientation) and fines placed without overlap in
// [0, L] x [0, W] x [0, H] (H from loose_solid_fraction), largest first. Clods get body ids 0, 1, ...; fines -1.
// Returns the height H used (m) through loose_height_m when given.
State place_soil_bed(const SoilBedRequest& request, const SoilBedPlan& plan, ClodTemplateCache& cache,
                     double* loose_height_m = nullptr);

// The model a bed settles in: `base` (materials, interaction table, contact law) with the bin's floor and four
// side walls (planes of wall_material), gravity -9.81 z, a domain around the bin up to `height_m`, and
// base.time_step_s or else 0.1 of the Rayleigh time.
Model soil_bed_model(Model base, const SoilBedRequest& request, const State& loose, double height_m,
                     std::int32_t wall_material);

struct SettleReport {
  double time_s = 0;             // simulated
  double kinetic_energy_J = 0;   // at the end
  std::int64_t bonds = 0;        // intact at the end
  std::int64_t broken_bonds = 0;
};

// Runs the simulation until max_time_s, or earlier once the kinetic energy is below
// kinetic_fraction x (the bed's weight x its depth).
SettleReport settle_soil_bed(Simulation& sim, double depth_m, double max_time_s, double kinetic_fraction = 1e-6);

// The top surface as a pin board sees it (docs/lab.md, seedbed flatness): on a grid of `pitch_m` over the bin, the
// height of the highest sphere point above each grid point; S_d = sqrt(sum (H_i - H_0)^2 / (m_0 - 1)), H_0 the
// mean.
struct SurfaceProfile {
  double pitch_m = 0;
  int nx = 0, ny = 0;
  std::vector<double> height_m;  // nx x ny, x fastest
  double mean_height_m = 0;
  double flatness_Sd_m = 0;
};
SurfaceProfile surface_profile(const Particles& particles, const Vec3& bin_m, double pitch_m = 0.01);

}  // namespace rollsim::dem
