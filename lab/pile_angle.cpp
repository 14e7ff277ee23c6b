#include "lab/pile_angle.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>

namespace rollsim::lab {

double LineFit::angle_deg() const { return std::atan(std::abs(slope)) * 180.0 / std::numbers::pi; }  // atan(inf) = pi/2

LineFit fit_line(std::span<const BoundaryPoint> points) {
  const double n = static_cast<double>(points.size());
  if (points.size() < 2) throw std::invalid_argument("fit_line: needs at least two points");
  double mx = 0, mz = 0;
  for (const auto& p : points) mx += p.x_m / n, mz += p.z_m / n;
  double sxx = 0, sxz = 0, szz = 0;
  for (const auto& p : points) {
    const double dx = p.x_m - mx, dz = p.z_m - mz;
    sxx += dx * dx, sxz += dx * dz, szz += dz * dz;
  }
  if (!(sxx > 0)) throw std::invalid_argument("fit_line: the points share one x");
  LineFit f;
  f.slope = sxz / sxx;
  f.intercept_m = mz - f.slope * mx;
  f.r_squared = szz > 0 ? sxz * sxz / (sxx * szz) : 1.0;
  f.points = points.size();
  return f;
}

std::optional<double> PileAngle::angle_deg() const {
  if (left.line && right.line) return 0.5 * (left.line->angle_deg() + right.line->angle_deg());
  if (left.line) return left.line->angle_deg();
  if (right.line) return right.line->angle_deg();
  return std::nullopt;
}

namespace {
void check(const PileAngleOptions& o) {
  if (!(o.column_width_m > 0)) throw std::invalid_argument("pile angle: the column width must be > 0");
  if (!(o.low_fraction >= 0 && o.low_fraction < o.high_fraction && o.high_fraction <= 1))
    throw std::invalid_argument("pile angle: the flank fractions must satisfy 0 <= low < high <= 1");
  if (o.max_empty_columns < 0) throw std::invalid_argument("pile angle: max_empty_columns must be >= 0");
  if (o.min_column_height_m && *o.min_column_height_m < 0)
    throw std::invalid_argument("pile angle: min_column_height_m must be >= 0");
  if (!(o.min_flank_height_m >= 0)) throw std::invalid_argument("pile angle: min_flank_height_m must be >= 0");
  if (o.contour_step_m && !(*o.contour_step_m > 0)) throw std::invalid_argument("pile angle: the contour step must be > 0");
}

// Points every `step` along the outer contour of a flank's columns (in walking order from the crest, side
// -1 or +1): from the crest column's outer edge, to each next column's inner edge (a vertical step for
// neighbouring columns, a straight line over a gap of empty ones), across its top to its outer edge, and at
// the last column down to the base. Only points with lo <= z <= hi are kept.
std::vector<BoundaryPoint> contour_points(const std::vector<BoundaryPoint>& columns, int side, double width,
                                          double step, double base_z, double lo, double hi) {
  auto inner = [&](long long c) { return static_cast<double>(side > 0 ? c : c + 1) * width; };
  auto outer = [&](long long c) { return static_cast<double>(side > 0 ? c + 1 : c) * width; };
  std::vector<std::pair<double, double>> vertex;
  for (std::size_t k = 0; k < columns.size(); ++k) {
    if (k > 0) vertex.emplace_back(inner(columns[k].column), columns[k].z_m);
    vertex.emplace_back(outer(columns[k].column), columns[k].z_m);
  }
  vertex.emplace_back(outer(columns.back().column), base_z);
  std::vector<BoundaryPoint> out;
  double next = 0.0;  // arc length of the next point, from the first vertex
  double walked = 0.0;
  for (std::size_t k = 1; k < vertex.size(); ++k) {
    const auto [xa, za] = vertex[k - 1];
    const auto [xb, zb] = vertex[k];
    const double length = std::hypot(xb - xa, zb - za);
    for (; next <= walked + length; next += step) {
      const double t = length > 0 ? (next - walked) / length : 0.0;
      const double x = xa + t * (xb - xa), z = za + t * (zb - za);
      if (z >= lo && z <= hi) out.push_back({x, z, static_cast<long long>(std::floor(x / width))});
    }
    walked += length;
  }
  return out;
}

// fit_line, or a vertical line where every point shares one x (a face standing straight up, seen alone).
LineFit fit_flank(const std::vector<BoundaryPoint>& points, int side) {
  const auto [lo, hi] = std::minmax_element(points.begin(), points.end(),
                                            [](const BoundaryPoint& p, const BoundaryPoint& q) { return p.x_m < q.x_m; });
  if (hi->x_m > lo->x_m) return fit_line(points);
  LineFit vertical;
  vertical.slope = -side * std::numeric_limits<double>::infinity();
  vertical.intercept_m = std::numeric_limits<double>::quiet_NaN();
  vertical.r_squared = 1.0;
  vertical.points = points.size();
  return vertical;
}
}  // namespace

std::vector<BoundaryPoint> side_view_boundary(std::span<const Vec3> positions_m, std::span<const double> radii_m,
                                              const PileAngleOptions& o) {
  check(o);
  if (positions_m.size() != radii_m.size()) throw std::invalid_argument("pile angle: one radius per position");
  std::map<long long, BoundaryPoint> top;  // column index -> its highest sphere's (x, top)
  for (std::size_t i = 0; i < positions_m.size(); ++i) {
    const Vec3& x = positions_m[i];
    if ((o.x_min_m && x.x() < *o.x_min_m) || (o.x_max_m && x.x() > *o.x_max_m)) continue;
    const auto column = static_cast<long long>(std::floor(x.x() / o.column_width_m));
    const double z = x.z() + radii_m[i];
    auto [it, fresh] = top.emplace(column, BoundaryPoint{x.x(), z, column});
    if (!fresh && z > it->second.z_m) it->second = {x.x(), z, column};
  }
  std::vector<BoundaryPoint> out;
  for (const auto& [column, point] : top) out.push_back(point);
  return out;
}

PileAngle measure_pile_angle(std::span<const Vec3> positions_m, std::span<const double> radii_m,
                             const PileAngleOptions& o) {
  PileAngle a;
  a.boundary = side_view_boundary(positions_m, radii_m, o);
  if (a.boundary.empty()) return a;
  const auto crest = std::max_element(a.boundary.begin(), a.boundary.end(),
                                      [](const BoundaryPoint& p, const BoundaryPoint& q) { return p.z_m < q.z_m; });
  a.crest = *crest;
  const double height = a.crest.z_m - o.base_z_m;
  const double lo = o.base_z_m + std::max(o.low_fraction * height, o.min_flank_height_m);
  const double hi = o.base_z_m + o.high_fraction * height;
  a.band_lo_m = lo, a.band_hi_m = hi;
  const double min_height = o.min_column_height_m ? *o.min_column_height_m : 2.0 * o.column_width_m;
  // Walk out from the crest on each side while the silhouette is connected; the band [lo, hi] of the
  // connected run is the flank.
  const auto crest_index = static_cast<std::ptrdiff_t>(crest - a.boundary.begin());
  const auto n = static_cast<std::ptrdiff_t>(a.boundary.size());
  for (const int side : {-1, +1}) {
    if ((side < 0 && o.flanks == PileFlanks::right) || (side > 0 && o.flanks == PileFlanks::left)) continue;
    PileFlank& f = side < 0 ? a.left : a.right;
    std::ptrdiff_t k = crest_index + side;
    std::vector<BoundaryPoint> pile{a.crest};  // the crest and this side's pile columns, from the crest out
    for (; k >= 0 && k < n; k += side) {
      const long long gap = std::llabs(a.boundary[k].column - pile.back().column) - 1;
      if (gap > o.max_empty_columns) break;
      if (a.boundary[k].z_m < o.base_z_m + min_height) continue;  // a lone sphere on the plate: an empty column
      const double fall = pile.back().z_m - a.boundary[k].z_m;
      if (fall > f.largest_step_m) f.largest_step_m = fall, f.largest_step_x_m = 0.5 * (pile.back().x_m + a.boundary[k].x_m);
      pile.push_back(a.boundary[k]);
      f.columns.push_back(a.boundary[k].column);
      f.toe = a.boundary[k];
      if (o.fit_points == PileFitPoints::column_tops && a.boundary[k].z_m >= lo && a.boundary[k].z_m <= hi)
        f.points.push_back(a.boundary[k]);
    }
    f.detached_columns = static_cast<std::size_t>(side < 0 ? k + 1 : n - k);
    // With one flank asked for (a box test: the side the baffle opened), a crest with nothing beyond it is a fill
    // that stood where the baffle held it: its face comes straight down from the crest column, 90 deg, not "no
    // angle". With both flanks, a side without columns is the edge of what was seen, not a face.
    const bool face_at_crest = o.flanks != PileFlanks::both;
    if (o.fit_points == PileFitPoints::contour && (pile.size() > 1 || face_at_crest)) {
      // the contour comes down to the plate at the toe's outer edge, as it does in a photograph: a block that
      // stands alone still shows its face
      f.points = contour_points(pile, side, o.column_width_m, o.contour_step_m.value_or(0.25 * o.column_width_m),
                                o.base_z_m, lo, hi);
    }
    if (side < 0) std::reverse(f.points.begin(), f.points.end());
    if (f.points.size() >= 3) f.line = fit_flank(f.points, side);
  }
  return a;
}

}  // namespace rollsim::lab
