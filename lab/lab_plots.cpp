#include "lab/lab_plots.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "lab/xy_plot.h"

namespace rollsim::lab {

std::string pile_side_view_svg(const PileAngle& pile, std::span<const Vec3> positions_m, std::span<const double> radii_m,
                               double reference_angle_deg) {
  XyPlot p;
  p.title = pile.angle_deg() ? fmt::format("stacking angle {:.1f} deg", *pile.angle_deg()) : std::string("stacking angle: no flank");
  p.x_label = "x (m)";
  p.y_label = "z (m)";
  p.equal_scale = true;
  XySeries spheres{"spheres (side view)", {}, {}, "#bbbbbb", false, 1.2};
  // a thinned silhouette: every sphere centre would be tens of thousands of circles
  const std::size_t stride = std::max<std::size_t>(1, positions_m.size() / 6000);
  for (std::size_t i = 0; i < positions_m.size(); i += stride) {
    spheres.x.push_back(positions_m[i].x());
    spheres.y.push_back(positions_m[i].z());
  }
  (void)radii_m;
  p.series.push_back(spheres);
  XySeries boundary{"boundary points", {}, {}, "#1f77b4", false, 2.2};
  for (const auto& b : pile.boundary) boundary.x.push_back(b.x_m), boundary.y.push_back(b.z_m);
  p.series.push_back(boundary);
  XySeries fitted{"points in the fit", {}, {}, "#ff7f0e", false, 2.6};
  for (const PileFlank* f : {&pile.left, &pile.right})
    for (const auto& b : f->points) fitted.x.push_back(b.x_m), fitted.y.push_back(b.z_m);
  p.series.push_back(fitted);
  for (const PileFlank* f : {&pile.left, &pile.right}) {
    if (!f->line || f->points.empty()) continue;
    const double xa = f->points.front().x_m, xb = f->points.back().x_m;
    p.series.push_back({fmt::format("fit {:.1f} deg", f->line->angle_deg()),
                        {xa, xb},
                        {f->line->intercept_m + f->line->slope * xa, f->line->intercept_m + f->line->slope * xb},
                        "#d62728"});
    if (reference_angle_deg > 0.0) {
      // the measured slope, through the fitted line's middle, falling the way the fitted flank does
      const double xm = 0.5 * (xa + xb), zm = f->line->intercept_m + f->line->slope * xm;
      const double slope = std::copysign(std::tan(reference_angle_deg * std::numbers::pi / 180.0), f->line->slope);
      p.series.push_back({fmt::format("measured {:.1f} deg", reference_angle_deg),
                          {xa, xb},
                          {zm + slope * (xa - xm), zm + slope * (xb - xm)},
                          "#2ca02c"});
    }
  }
  return xy_plot_svg(p);
}

std::string firmness_curve_svg(const FirmnessCurve& curve, const std::vector<std::pair<double, double>>& measured,
                               const std::string& title) {
  XyPlot p;
  p.title = title;
  p.x_label = "depth (mm)";
  p.y_label = "firmness (kPa)";
  XySeries sim{"simulated", {}, {}, "#1f77b4"};
  for (std::size_t k = 0; k < curve.depth_m.size(); ++k) sim.x.push_back(1e3 * curve.depth_m[k]), sim.y.push_back(1e-3 * curve.firmness_Pa[k]);
  p.series.push_back(sim);
  if (!measured.empty()) {
    XySeries m{"measured (paper)", {}, {}, "#d62728", false, 4.0};
    for (const auto& [d, kPa] : measured) m.x.push_back(d), m.y.push_back(kPa);
    p.series.push_back(m);
  }
  return xy_plot_svg(p);
}

std::string broken_bonds_svg(const std::vector<double>& from_axis_m, const std::vector<double>& below_surface_m,
                             const std::vector<bool>& by_30mm, const std::string& title) {
  XyPlot p;
  p.title = title;
  p.x_label = "distance from the needle's axis (mm)";
  p.y_label = "depth below the surface (mm)";
  XySeries early{"broken by 30 mm", {}, {}, "#d62728", false, 3.0}, late{"broken later", {}, {}, "#7f7f7f", false, 2.0};
  for (std::size_t k = 0; k < from_axis_m.size(); ++k) {
    XySeries& s = by_30mm[k] ? early : late;
    s.x.push_back(1e3 * from_axis_m[k]);
    s.y.push_back(1e3 * below_surface_m[k]);
  }
  if (!early.x.empty()) p.series.push_back(early);
  if (!late.x.empty()) p.series.push_back(late);
  if (p.series.empty()) p.series.push_back({"no bond broken", {0.0}, {0.0}, "#ffffff", false, 0.0});
  return xy_plot_svg(p);
}

std::string stress_strain_svg(const CompressionResult& r, const std::string& title) {
  XyPlot p;
  p.title = title;
  p.x_label = "strain (%)";
  p.y_label = "stress (kPa)";
  XySeries load{"loading", {}, {}, "#1f77b4"}, unload{"unloading", {}, {}, "#d62728"};
  for (std::size_t k = 0; k < r.force_N.size(); ++k) {
    XySeries& s = r.loading[k] ? load : unload;
    s.x.push_back(100 * r.strain[k]);
    s.y.push_back(r.force_N[k] / r.area_m2 / 1e3);
  }
  p.series.push_back(load);
  if (!unload.x.empty()) p.series.push_back(unload);
  return xy_plot_svg(p);
}

std::string surface_profile_svg(const std::vector<double>& distance_m, const std::vector<double>& before_m,
                                const std::vector<double>& after_m, const std::string& title) {
  XyPlot p;
  p.title = title;
  p.x_label = "distance along the line (m)";
  p.y_label = "surface height (m)";
  p.series.push_back({"before the pass", distance_m, before_m, "#7f7f7f"});
  p.series.push_back({"after the pass", distance_m, after_m, "#1f77b4"});
  return xy_plot_svg(p);
}

}  // namespace rollsim::lab
