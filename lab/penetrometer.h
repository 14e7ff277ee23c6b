#pragma once
// A virtual cone penetrometer pushed into a bed, as the source paper's firmness test does: a conical steel
// needle of radius 6 mm (a 30 degree cone, ASABE S313's, the paper gives no angle) on a shaft of the same
// radius, driven straight down at a constant speed from just above the surface; the soil's force on cone
// and shaft against the tip's depth gives the firmness curve (lab/firmness_curve.h).
//
// In a large bed only a column around the probe point is kept (crop_half_width_m each side, rigid side
// walls at its faces; a clod reaching into the column is kept whole, with its bonds or as its rigid clump):
// the needle's 6 mm disturbs a few radii around it, and a column of 3000 spheres runs a 60 mm push in
// seconds where the whole bed would take minutes. Contact histories are not carried into the column; it
// rests for rest_s before the needle arrives.
#include <algorithm>
#include <functional>
#include <optional>

#include "dem/model.h"
#include "dem/state.h"
#include "lab/firmness_curve.h"

namespace rollsim::lab {

struct PenetrometerSettings {
  double x_m = 0.0, y_m = 0.0;        // the probe point
  // Where the needle goes in: at (x_m, y_m); under the highest sphere of the bed (a single clod's top); or on the
  // vertical through the bed's centre of mass (a single clod pushed as a hand tester pushes it, at its middle, so
  // that the needle's load has no lever arm about the clod's support)
  enum class Placement { point, highest_sphere, centre_of_mass };
  Placement placement = Placement::point;
  double needle_radius_m = 0.006;
  double cone_half_angle_deg = 15.0;  // a 30 degree cone
  // The cone's length from tip to base, r / tan(half angle): 22.4 mm for the paper's 6 mm, 30 degree cone. A hand
  // penetrometer's depth is the cone base's below the surface (read at 0 when the base is flush with the ground),
  // so its reading at depth d is the tip's at d + cone_length_m() (docs/lab.md, "Which depth, which S").
  double cone_length_m() const;
  double speed_m_s = 0.01;            // the paper's
  double depth_m = 0.06;              // the push stops this far below where the tip first met soil, or below the surface
  // Where depth_m counts from: first contact (the tip may slip into a gap first, so the push then goes deeper in a
  // rough bed), or the soil's surface under the needle, so that the tip ends at a known height: a reading at the
  // cone base's depth d needs the tip d + cone_length_m() below the surface, and no deeper where a floor or plate
  // lies below.
  enum class DepthFrom { first_contact, surface };
  DepthFrom depth_from = DepthFrom::first_contact;
  double max_extra_travel_m = 0.05;   // how much further than start_above_m + depth_m the tip may go to find it
  double start_above_m = 0.005;       // the tip starts this far above the highest sphere under it
  std::optional<double> crop_half_width_m = 0.05;  // nullopt: the whole bed
  // Rigid side walls 1 mm outside the kept column. They stand in for the soil the crop cut away, so a bed's
  // column needs them; the paper's clod lies alone on its plate (it names no walls), so a column that is one
  // clod has none. auto: walls unless every kept sphere belongs to one clod.
  enum class SideWalls { automatic, on, off };
  SideWalls side_walls = SideWalls::automatic;
  // Instead of side walls, a shell this wide around the crop square of spheres held fixed where the bed had them
  // (nullopt: none). A bed of large clods cut to the crop with its clods kept whole has voids between the crop
  // square and walls outside those clods, into which the column's loose edge slumps (its centre of mass at 0.1 to
  // 0.4 m/s when the push started, on the field bed); a shell of the bed's own spheres confines the column as the
  // soil around it did, with no void and no wall. The column is then exactly the crop square: a clod reaching into
  // it is held by its spheres in the shell (their bonds kept), not kept whole.
  std::optional<double> frozen_shell_m;
  double rest_s = 0.01;
  std::string needle_material;        // a material of the model (steel)
  double sample_interval_s = 1e-3;
};

struct PenetrometerResult {
  FirmnessCurve curve;
  std::vector<double> tip_z_m, force_N;  // the raw record, one row per sample
  double x_m = 0.0, y_m = 0.0;           // where it went in
  double surface_z_m = 0.0;              // the highest sphere top within the needle's radius of the axis, of the
                                         // spheres not in flight (a loose sphere faster than 0.1 m/s is one a
                                         // roller threw; a clod's spheres always count)
  double start_z_m = 0.0;                // the tip's height when the push starts (start_above_m over the surface)
  std::size_t particles = 0;             // in the column
  bool side_walls = false;               // whether the column had side walls
  std::size_t fixed_particles = 0;       // of them, the frozen shell's (PenetrometerSettings::frozen_shell_m)
  std::int64_t steps = 0;
  double wall_s = 0.0;
  // The bonds of the column when the push starts, and those the push broke: where each was in the soil as the
  // needle found it (the mean of its two spheres' centres when the push started), how far from the needle's
  // axis and how deep below the soil's surface at the probe point.
  struct BrokenBond {
    dem::Vec3 centre_m;
    double from_axis_m = 0.0, below_surface_m = 0.0;
    bool by_30mm = false;  // already broken when the tip was 30 mm below first contact (the calibration's depth)
  };
  std::size_t bonds_at_push = 0;
  std::vector<BrokenBond> broken_bonds;
  // ductile bonds (dem/contact/bonds.h, yield) still whole at the end that yielded on the way: held at their strength
  std::size_t bonds_yielded_intact = 0;
  // How still the column was when the push started: the speed of its centre of mass and the fastest sphere's.
  // The lab tests a sample at rest; a clod still hopping or rolling on its plate moves from under the needle.
  double bulk_speed_at_push_m_s = 0.0;
  double max_speed_at_push_m_s = 0.0;
  // How far the column's centre of mass has moved across (in x-y) since the push started, at each sample (beside
  // tip_z_m and force_N): a lone clod that rolls or slides out from under the needle shows it here (tens of
  // millimetres), one the needle goes into stays put.
  std::vector<double> sample_shift_m;
  // How far across (in x-y) the needle's axis was from the column's centre of mass when the push started, m: the
  // lever arm of the needle's load about a lone clod's middle
  double axis_offset_from_centre_of_mass_m = 0.0;
  double max_sample_shift_m() const {
    return sample_shift_m.empty() ? 0.0 : *std::max_element(sample_shift_m.begin(), sample_shift_m.end());
  }
};

// progress(fraction in [0, 1]) every sample. Throws std::invalid_argument for a material that is not in the
// model, a probe point with no soil under it, or non-positive settings; std::runtime_error when the needle's
// whole travel met no soil (the sample moved away from under it: nothing was measured).
PenetrometerResult run_penetrometer(const dem::Model& bed_model, const dem::State& bed, const PenetrometerSettings& settings,
                                    const std::function<void(double)>& progress = {});

}  // namespace rollsim::lab
