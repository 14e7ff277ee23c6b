// measure.stacking_angle: the angle of repose of the pile the run left (lab/pile_angle.h): each column's top, the
// flanks' fitted lines, the side view.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <utility>

#include "app/measure_section.h"
#include "app/measurement.h"
#include "app/progress_bar.h"
#include "support/csv_table.h"
#include "lab/lab_plots.h"
#include "lab/paper_comparison.h"
#include "lab/pile_angle.h"

namespace rollsim::app {

namespace {

using support::number_cells;

using nlohmann::json;

lab::PileAngleOptions read_options(const YamlSection& pile) {
  expect_keys(pile, {"column_width_m", "base_z_m", "low_fraction", "high_fraction", "x_min_m", "x_max_m", "max_empty_columns",
                     "min_column_height_m", "fit_points", "contour_step_m", "min_flank_height_m", "flanks"});
  lab::PileAngleOptions o;
  o.column_width_m = pile.optional<double>("column_width_m", o.column_width_m, Range::positive());
  o.base_z_m = pile.optional<double>("base_z_m", o.base_z_m);
  o.low_fraction = pile.optional<double>("low_fraction", o.low_fraction, Range::closed_open(0, 1));
  o.high_fraction = pile.optional<double>("high_fraction", o.high_fraction, Range::open_closed(0, 1));
  if (o.low_fraction >= o.high_fraction) pile.fail("high_fraction", "must be above low_fraction");
  if (pile.has("x_min_m")) o.x_min_m = pile.required<double>("x_min_m");
  if (pile.has("x_max_m")) o.x_max_m = pile.required<double>("x_max_m");
  if (o.x_min_m && o.x_max_m && *o.x_max_m <= *o.x_min_m) pile.fail("x_max_m", "must be above x_min_m");
  o.max_empty_columns = pile.optional<int>("max_empty_columns", o.max_empty_columns, Range::closed(0, 1000000));
  if (pile.has("min_column_height_m")) o.min_column_height_m = pile.required<double>("min_column_height_m", Range::non_negative());
  static constexpr std::string_view kFitPoints[] = {"column_tops", "contour"};  // PileFitPoints' order
  o.fit_points = static_cast<lab::PileFitPoints>(pile.optional_choice("fit_points", kFitPoints, 0));
  static constexpr std::string_view kFlanks[] = {"both", "left", "right"};  // PileFlanks' order
  o.flanks = static_cast<lab::PileFlanks>(pile.optional_choice("flanks", kFlanks, 0));
  if (pile.has("contour_step_m")) o.contour_step_m = pile.required<double>("contour_step_m", Range::positive());
  o.min_flank_height_m = pile.optional<double>("min_flank_height_m", 0.0, Range::non_negative());
  return o;
}


class StackingAngleMeasurement final : public Measurement {
 public:
  explicit StackingAngleMeasurement(lab::PileAngleOptions options) : options_(std::move(options)) {}
  std::string_view key() const override { return "stacking_angle"; }
  std::string_view summary_entry() const override { return "stacking"; }
  bool steps_the_model() const override { return false; }
  double stepped_time_s(const dem::State&) const override { return 0.0; }
  PlannedKeys planned_keys(const MeasureSectionSpec&) const override {
    PlannedKeys out;
    add_keys(out, "lab", {"stacking_angle_deg"}, false);
    for (const char* flank : {"lab.stacking.flanks.left", "lab.stacking.flanks.right"})
      add_keys(out, flank, {"angle_deg", "r_squared", "points", "detached_columns", "largest_step_m", "largest_step_x_m"},
               false);
    add_keys(out, "lab.stacking", {"boundary_points"});
    add_keys(out, "lab.stacking", {"band_m.0", "band_m.1", "crest_m.0", "crest_m.1"}, false);  // null without a pile
    return out;
  }
  void check(const dem::Model&, const YamlSection&) const override {}
  json run(const MeasureContext& context, LabOutput& out) const override;

 private:
  lab::PileAngleOptions options_;
};

json StackingAngleMeasurement::run(const MeasureContext& context, LabOutput& out) const {
  const lab::PileAngleOptions& o = options_;
  const dem::Particles& bed = context.bed.particles;
  const lab::PileAngle a = lab::measure_pile_angle(bed.position, bed.radius, o);
  const std::pair<const char*, const lab::PileFlank*> named_flanks[] = {{"left", &a.left}, {"right", &a.right}};
  // every column's top, and which flank's pile it belongs to (empty: the crest, or detached beyond a gap)
  auto flank_of = [&](const lab::BoundaryPoint& b) {
    for (const auto& [name, f] : named_flanks)
      if (std::find(f->columns.begin(), f->columns.end(), b.column) != f->columns.end()) return name;
    return "";
  };
  std::vector<std::vector<std::string>> boundary;
  for (const auto& b : a.boundary) {
    boundary.push_back(number_cells({b.x_m, b.z_m}));
    boundary.back().push_back(flank_of(b));
  }
  out.write("pile_boundary.csv", support::csv_text({"x_m", "z_m", "flank"}, boundary));
  std::vector<std::vector<std::string>> fitted;  // the points each flank's line went through
  for (const auto& [name, f] : named_flanks)
    for (const auto& p : f->points) {
      fitted.push_back(number_cells({p.x_m, p.z_m}));
      fitted.back().push_back(name);
    }
  out.write("pile_fit_points.csv", support::csv_text({"x_m", "z_m", "flank"}, fitted));
  out.write("pile_side_view.svg",
             lab::pile_side_view_svg(a, bed.position, bed.radius, lab::kStackingAngleMeasuredDeg));
  json result;
  if (const auto angle = a.angle_deg()) result["stacking_angle_deg"] = *angle;
  json flanks = json::object();
  for (const auto& [name, f] : named_flanks)
    if (f->line) {
      // a vertical line (every point at one x) has no finite slope or intercept: null in the JSON
      flanks[name] = {{"angle_deg", f->line->angle_deg()},
                      {"slope", std::isfinite(f->line->slope) ? json(f->line->slope) : json()},
                      {"intercept_m", std::isfinite(f->line->intercept_m) ? json(f->line->intercept_m) : json()},
                      {"r_squared", f->line->r_squared}, {"points", f->line->points},
                      {"detached_columns", f->detached_columns},
                      {"largest_step_m", f->largest_step_m}, {"largest_step_x_m", f->largest_step_x_m}};
      if (f->toe) flanks[name]["toe_m"] = {f->toe->x_m, f->toe->z_m};
    }
  result["stacking"] = {{"flanks", flanks},
                     {"fit_points", o.fit_points == lab::PileFitPoints::contour ? "contour" : "column_tops"},
                     {"band_m", {a.band_lo_m, a.band_hi_m}},
                     {"crest_m", {a.crest.x_m, a.crest.z_m}},
                     {"boundary_points", a.boundary.size()}};
  if (a.angle_deg()) spdlog::info("stacking angle {:.2f} deg", *a.angle_deg());
  for (const auto& [name, f] : named_flanks)
    if (f->largest_step_m > 10 * o.column_width_m)
      spdlog::warn("stacking: the {} flank's silhouette falls {:.3f} m from one column to the next at x = {:.3f} m: "
                   "the soil stands there as a block with a face, not as a slope",
                   name, f->largest_step_m, f->largest_step_x_m);
  return result;
}

}  // namespace

std::shared_ptr<const Measurement> read_stacking_angle_measurement(const YamlSection& section) {
  return std::make_shared<StackingAngleMeasurement>(read_options(section));
}

}  // namespace rollsim::app
