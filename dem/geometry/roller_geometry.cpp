#include "dem/geometry/roller_geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "dem/geometry/ring_stack_mesh.h"

namespace rollsim::dem::geometry {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Where the ribs or lugs stand around the axis, and how many mesh columns each part of a ring gets.
struct ColumnLayout {
  std::int32_t blocks = 0;       // ribs or lugs around; 0 for a plain roller
  double width = 0.0;            // m, of a block
  std::int32_t plain = 0;        // columns of a plain ring
  std::int32_t top_inner = 0;    // columns strictly inside a block's top
  std::int32_t gap_inner = 0;    // columns strictly inside the gap to the next block
  std::int32_t columns() const { return blocks == 0 ? plain : blocks * (4 + top_inner + gap_inner); }
};

ColumnLayout layout_for(const RollerSpec& s) {
  ColumnLayout c;
  const double r = s.radius_m, tol = s.chord_tolerance_m;
  c.plain = circle_segments(r, tol);
  if (s.ribs.count > 0) {
    c.blocks = s.ribs.count;
    c.width = s.ribs.width_m;
  } else if (s.lugs.count_around > 0) {
    c.blocks = s.lugs.count_around;
    c.width = s.lugs.width_m;
  }
  if (c.blocks > 0) {
    // The large end has the longest arcs: enough columns there are enough everywhere.
    const double half = std::asin(0.5 * c.width / r);
    c.top_inner = arc_segments(r, 2.0 * half, tol) - 1;
    c.gap_inner = arc_segments(r, kTwoPi / c.blocks - 2.0 * half, tol) - 1;
  }
  return c;
}

// One ring at height z with base radius r; blocks stand `height` proud of it (0: absent here).
void add_ring(RingStack& stack, const ColumnLayout& c, double r, double z, double height) {
  const auto on_circle = [&](double angle) { stack.points.emplace_back(r * std::cos(angle), r * std::sin(angle), z); };
  if (c.blocks == 0) {
    for (std::int32_t j = 0; j < c.plain; ++j) on_circle(kTwoPi * j / c.plain);
    return;
  }
  const double half = std::asin(0.5 * c.width / r);          // half the angle a block covers at its base
  const double foot = r * std::cos(half), w2 = 0.5 * c.width;  // its side walls stand on the circle there
  for (std::int32_t b = 0; b < c.blocks; ++b) {
    const double phi = kTwoPi * b / c.blocks;
    const Vec3 e(std::cos(phi), std::sin(phi), 0), t(-std::sin(phi), std::cos(phi), 0);
    const Vec3 base_start = foot * e - w2 * t + Vec3(0, 0, z), base_end = foot * e + w2 * t + Vec3(0, 0, z);
    const Vec3 top_start = height > 0.0 ? Vec3((r + height) * e - w2 * t + Vec3(0, 0, z)) : base_start;
    const Vec3 top_end = height > 0.0 ? Vec3((r + height) * e + w2 * t + Vec3(0, 0, z)) : base_end;
    stack.points.push_back(base_start);
    stack.points.push_back(top_start);
    for (std::int32_t i = 1; i <= c.top_inner; ++i) {
      const double f = static_cast<double>(i) / (c.top_inner + 1);
      if (height > 0.0)
        stack.points.push_back((1.0 - f) * top_start + f * top_end);  // the flat top
      else
        on_circle(phi - half + 2.0 * half * f);  // no block here: the base circle
    }
    stack.points.push_back(top_end);
    stack.points.push_back(base_end);
    const double gap = kTwoPi / c.blocks - 2.0 * half;
    for (std::int32_t i = 1; i <= c.gap_inner; ++i) on_circle(phi + half + gap * i / (c.gap_inner + 1));
  }
}

// The rings of the outer surface: (z, block height) from the large end to the small end.
std::vector<std::pair<double, double>> ring_levels(const RollerSpec& s, const ColumnLayout& c, bool with_blocks) {
  const double length = roller_length_m(s), z0 = -0.5 * length, z1 = 0.5 * length;
  const double spacing = 2.0 * kTwoPi * s.radius_m / c.plain;  // rings about two chord lengths apart
  std::vector<std::pair<double, double>> rings;
  const auto span = [&](double a, double b, double h) {  // levels from a to b, both included
    for (double z : axial_levels(a, b, spacing)) rings.emplace_back(z, h);
  };
  if (s.lugs.rows > 0) {
    const double pitch = length / s.lugs.rows, h = with_blocks ? s.lugs.height_m : 0.0;
    double z = z0;
    for (std::int32_t row = 0; row < s.lugs.rows; ++row) {
      const double start = z0 + (row + 0.5) * pitch - 0.5 * s.lugs.length_m, end = start + s.lugs.length_m;
      span(z, start, 0.0);  // between rows, then the lug's end walls as pairs of rings at one z
      span(start, end, h);
      z = end;
    }
    span(z, z1, 0.0);
  } else {
    span(z0, z1, with_blocks && s.ribs.count > 0 ? s.ribs.height_m : 0.0);
  }
  return rings;
}

TriangleMesh outer_surface(const RollerSpec& s, const ColumnLayout& c, bool with_blocks) {
  const double length = roller_length_m(s), r0 = s.radius_m, r1 = roller_small_end_radius_m(s);
  RingStack stack;
  stack.columns = c.columns();
  for (const auto& [z, h] : ring_levels(s, c, with_blocks)) {
    const double r = r0 + (r1 - r0) * (z + 0.5 * length) / length;
    if (r <= 0.0) {  // a cone's apex: every column collapses onto the axis
      for (std::int32_t j = 0; j < stack.columns; ++j) stack.points.emplace_back(0.0, 0.0, z);
      continue;
    }
    add_ring(stack, c, r, z, h);
  }
  stack.cap_first = true;
  stack.cap_last = r1 > 0.0;
  return ring_stack_mesh(stack);
}

}  // namespace

std::optional<Frustum> roller_cavity(const RollerSpec& s) {
  validate(s);
  const double t = s.wall_thickness_m;
  if (t == 0.0) return std::nullopt;
  const double length = roller_length_m(s), r0 = s.radius_m, r1 = roller_small_end_radius_m(s);
  const double z0 = -0.5 * length, z1 = 0.5 * length;
  // A wall t thick normal to a generatrix at half-angle alpha is t / cos(alpha) thick radially.
  const double inset = t / std::cos(std::atan2(r0 - r1, length));
  const auto r_at = [&](double z) { return r0 + (r1 - r0) * (z - z0) / length - inset; };
  const double c0 = z0 + t;
  double c1 = z1 - t;
  if (r_at(c1) < 0.0) c1 = z0 + (r0 - inset) * length / (r0 - r1);  // the cavity's own apex
  return Frustum::solid(r_at(c0), c0, std::max(0.0, r_at(c1)), c1);
}

MassProperties plain_roller_mass_properties(const RollerSpec& s, double density) {
  validate(s);
  const double length = roller_length_m(s);
  const MassProperties body =
      solid_frustum_mass_properties(s.radius_m, -0.5 * length, roller_small_end_radius_m(s), 0.5 * length, density);
  const std::optional<Frustum> cavity = roller_cavity(s);
  if (!cavity) return body;
  return remove(body, solid_frustum_mass_properties(cavity->r0_m, cavity->z0_m, cavity->r1_m, cavity->z1_m, density));
}

RollerGeometry build_roller(const RollerSpec& s, double density) {
  validate(s);
  RollerGeometry g;
  const ColumnLayout layout = layout_for(s);
  g.surface = outer_surface(s, layout, true);
  g.mass = plain_roller_mass_properties(s, density);
  const bool blocks = layout.blocks > 0;
  if (blocks) {
    // The blocks' share, measured on meshes with identical chords so the tessellation error cancels.
    const MassProperties with = mesh_mass_properties(g.surface, density);
    const MassProperties without = mesh_mass_properties(outer_surface(s, layout, false), density);
    g.mass = combine(g.mass, remove(with, without));
  } else {
    const double length = roller_length_m(s);
    if (s.kind == RollerKind::cylinder)
      g.analytic = Cylinder::solid(s.radius_m, length);
    else
      g.analytic = Frustum::solid(s.radius_m, -0.5 * length, roller_small_end_radius_m(s), 0.5 * length);
  }
  return g;
}

}  // namespace rollsim::dem::geometry
