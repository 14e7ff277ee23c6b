#pragma once
// The stacking (repose) angle as the source paper measures it: a side view of the pile, its boundary
// points, a least-squares straight line through them, angle = atan(slope). Here the side view looks along
// the world y axis; the boundary is the top of the spheres' silhouette in columns of a set width along x,
// and each flank of the pile (left and right of its crest) gets its own line, through the boundary points
// between a low and a high fraction of the pile's height, so that the flat crest and the toe's scattered
// spheres do not bend the line. A flank is the connected run of columns from the crest outwards: it ends at
// the first gap of more than max_empty_columns empty columns (a column lower than min_column_height_m counts
// as empty), so that a clod that rolled away across the plate (the paper's photograph would show it apart
// from the pile) is not taken for part of the slope.
//
// Which points enter the line: either each column's top (one point per column), or points evenly spaced
// along the side view's outer contour, the columns' flat tops and the steps between them, as the edge
// contour of the paper's photograph gives them (Photoshop grey scale, Matlab reads the contour's points).
// The two agree on a pile whose face falls a sphere or two per column; they part where the soil stands as
// a block: a face that drops many sphere diameters from one column to the next is one column top to the
// first rule (the fit sees only the talus below it) and a run of contour points to the second, as it is in
// the photograph. Each flank also reports its largest step, so a standing face is named, not only weighed.
#include <optional>
#include <span>
#include <vector>

#include "dem/types.h"

namespace rollsim::lab {

using dem::Vec3;

struct BoundaryPoint {
  double x_m = 0.0;  // x of the sphere that is highest in its column (a contour point: its x on the contour)
  double z_m = 0.0;  // top of the silhouette in the column: max(z + r) of the spheres in it
  long long column = 0;  // floor(x / column_width) of the column
};

// A least-squares line z = intercept + slope x through points (at least two distinct x).
struct LineFit {
  double intercept_m = 0.0;
  double slope = 0.0;
  double r_squared = 0.0;
  std::size_t points = 0;
  double angle_deg() const;  // atan(|slope|); 90 for a vertical line (slope infinite)
};
LineFit fit_line(std::span<const BoundaryPoint> points);

// The points a flank's line is fitted through (see the file comment).
enum class PileFitPoints { column_tops, contour };
// Which flanks are measured: a heap has two; the soil of a box test is held on one side by the box's back
// wall, and what stands between the crest and that wall is the fill, not a flank.
enum class PileFlanks { both, left, right };

struct PileAngleOptions {
  double column_width_m = 0.01;  // the paper's elementary sphere's diameter
  double base_z_m = 0.0;         // the plate the pile stands on
  double low_fraction = 0.15;    // flank points between these fractions of the crest's height above the base
  double high_fraction = 0.85;
  std::optional<double> x_min_m, x_max_m;  // columns considered (default: all the spheres')
  int max_empty_columns = 2;     // a flank ends at a wider gap in the silhouette (spheres apart from the pile)
  // A column whose top is lower than this above the base counts as empty: a lone fine lying on the plate does
  // not join a rolled-away clod to the pile. Default: two column widths.
  std::optional<double> min_column_height_m;
  PileFitPoints fit_points = PileFitPoints::column_tops;
  PileFlanks flanks = PileFlanks::both;
  std::optional<double> contour_step_m;  // spacing of contour points; default: a quarter of the column width
  // The band's lower end is at least this above the base. Clods that ran out one deep onto the plate, still
  // touching the pile, form a flat apron as high as one clod; it is not the pile's inclined face, and with a
  // band that starts at 0.15 of a 0.45 m crest (67 mm) a 130 mm clod's top is inside it. Default 0: the
  // fractions alone.
  double min_flank_height_m = 0.0;
};

struct PileFlank {
  std::vector<BoundaryPoint> points;  // used in the fit, in x order
  std::optional<LineFit> line;        // nullopt with fewer than 3 points
  std::optional<BoundaryPoint> toe;   // the last column connected to the crest on this side
  std::size_t detached_columns = 0;   // columns beyond the first wide gap: not part of the pile
  std::vector<long long> columns;     // the pile's columns on this side, from the crest outwards
  // The largest fall of the silhouette from one pile column to the next on this side (m), and the x where it
  // is: one or two sphere diameters on a pile's face, the face's height where the soil stands as a block.
  double largest_step_m = 0.0;
  double largest_step_x_m = 0.0;
};

struct PileAngle {
  std::vector<BoundaryPoint> boundary;  // every column's top, in x order
  double band_lo_m = 0.0, band_hi_m = 0.0;  // the heights between which flank points are fitted
  BoundaryPoint crest;
  PileFlank left, right;                // x below / above the crest (a flank not measured stays empty)
  // The angle of one flank, or the mean of both when both have a line; nullopt when neither does.
  std::optional<double> angle_deg() const;
};

// Throws std::invalid_argument for a column width <= 0, fractions outside 0 <= low < high <= 1, a
// negative max_empty_columns, min_column_height_m or min_flank_height_m, or a contour step <= 0.
std::vector<BoundaryPoint> side_view_boundary(std::span<const Vec3> positions_m, std::span<const double> radii_m,
                                              const PileAngleOptions& options = {});
PileAngle measure_pile_angle(std::span<const Vec3> positions_m, std::span<const double> radii_m,
                             const PileAngleOptions& options = {});

}  // namespace rollsim::lab
