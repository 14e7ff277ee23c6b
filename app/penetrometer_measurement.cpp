// measure.penetrometer: the cone penetrometer pushed into the bed (lab/penetrometer.h): the force record against
// three datums and two sections, the firmness at Table 2's depths, the bonds the push broke and where.
#include <fmt/format.h>
#include <boost/math/statistics/univariate_statistics.hpp>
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
#include "lab/penetrometer.h"

namespace rollsim::app {

namespace {

using support::format_number;
using support::number_cells;

using nlohmann::json;

// The depths the firmness is written at (Table 2's), mm.
constexpr int kFirmnessDepthsMm[] = {5, 10, 20, 30, 50};

// measure.penetrometer: where and how the needle goes into the bed (lab/penetrometer.h).
lab::PenetrometerSettings read_settings(const YamlSection& probe) {
  expect_keys(probe, {"at_m", "points_m", "material", "needle_radius_m", "cone_half_angle_deg", "speed_m_s", "depth_m",
                      "depth_from", "start_above_m", "crop_half_width_m", "side_walls", "frozen_shell_m", "rest_s",
                      "sample_interval_s"});
  lab::PenetrometerSettings p;
  // [x, y]; "highest": under the bed's highest sphere (a single clod that may have rolled on its plate);
  // "centre_of_mass": on the vertical through the bed's centre of mass (a single clod pushed at its middle)
  if (probe.has("points_m")) {  // several probe points: read by read_points, the first one here
    if (probe.has("at_m")) probe.fail("points_m", "give either at_m (one point) or points_m (several), not both");
  } else if (const std::string named = probe.has("at_m") ? probe.value_text("at_m") : "[";
             !named.starts_with("[")) {  // a named placement, not a point
    if (named == "highest")
      p.placement = lab::PenetrometerSettings::Placement::highest_sphere;
    else if (named == "centre_of_mass")
      p.placement = lab::PenetrometerSettings::Placement::centre_of_mass;
    else
      probe.fail("at_m", "must be [x, y], highest or centre_of_mass, got '" + named + "'");
  } else {
    const auto at = probe.required<std::vector<double>>("at_m");
    if (at.size() != 2)
      probe.fail("at_m", "must be [x, y], highest or centre_of_mass, got " + std::to_string(at.size()) + " numbers");
    p.x_m = at[0];
    p.y_m = at[1];
  }
  p.needle_material = probe.required<std::string>("material");
  p.needle_radius_m = probe.optional<double>("needle_radius_m", p.needle_radius_m, Range::positive());
  p.cone_half_angle_deg = probe.optional<double>("cone_half_angle_deg", p.cone_half_angle_deg, Range::open(0, 90));
  p.speed_m_s = probe.optional<double>("speed_m_s", p.speed_m_s, Range::positive());
  p.depth_m = probe.optional<double>("depth_m", p.depth_m, Range::positive());
  static constexpr std::string_view kDepthFrom[] = {"first_contact", "surface"};  // DepthFrom's order
  p.depth_from = static_cast<lab::PenetrometerSettings::DepthFrom>(probe.optional_choice("depth_from", kDepthFrom, 0));
  p.start_above_m = probe.optional<double>("start_above_m", p.start_above_m, Range::non_negative());
  p.crop_half_width_m = probe.optional<double>("crop_half_width_m", *p.crop_half_width_m, Range::positive());
  static constexpr std::string_view kSideWalls[] = {"auto", "on", "off"};  // SideWalls' order
  p.side_walls = static_cast<lab::PenetrometerSettings::SideWalls>(probe.optional_choice("side_walls", kSideWalls, 0));
  if (probe.has("frozen_shell_m")) {
    p.frozen_shell_m = probe.required<double>("frozen_shell_m", Range::positive());
    if (probe.has("side_walls") && p.side_walls == lab::PenetrometerSettings::SideWalls::on)
      probe.fail("frozen_shell_m", "a frozen shell holds the column instead of side walls: not both");
  }
  p.rest_s = probe.optional<double>("rest_s", p.rest_s, Range::non_negative());
  p.sample_interval_s = probe.optional<double>("sample_interval_s", p.sample_interval_s, Range::positive());
  return p;
}

// measure.penetrometer.points_m: [[x, y], ...], the probe points of a bed read at several places (the field's
// firmness at several points of the finished surface); empty without the key.
std::vector<std::pair<double, double>> read_points(const YamlSection& probe) {
  std::vector<std::pair<double, double>> points;
  if (!probe.has("points_m")) return points;
  for (const auto& xy : probe.required<std::vector<std::vector<double>>>("points_m")) {
    if (xy.size() != 2)
      probe.fail("points_m", "each point must be [x, y], got " + std::to_string(xy.size()) + " numbers");
    points.emplace_back(xy[0], xy[1]);
  }
  if (points.empty()) probe.fail("points_m", "must list at least one [x, y]");
  return points;
}

class PenetrometerMeasurement final : public Measurement {
 public:
  PenetrometerMeasurement(lab::PenetrometerSettings settings, std::vector<std::pair<double, double>> points)
      : settings_(std::move(settings)), points_(std::move(points)) {}
  std::string_view key() const override { return "penetrometer"; }
  std::string_view summary_entry() const override { return "penetrometer"; }
  bool steps_the_model() const override { return true; }
  double stepped_time_s(const dem::State&) const override {
    const lab::PenetrometerSettings& s = settings_;
    return static_cast<double>(std::max<std::size_t>(1, points_.size())) *
           (s.rest_s + (s.start_above_m + s.depth_m + s.max_extra_travel_m) / s.speed_m_s);
  }
  PlannedKeys planned_keys(const MeasureSectionSpec& m) const override {
    PlannedKeys out;
    const lab::PenetrometerSettings& s = settings_;
    if (m.block_diameter_mm) add_keys(out, "lab", {"block_diameter_mm"});
    // each curve is written at the depths it reaches: the push ends depth_m below first contact, which lies at most
    // max_extra_travel_m below the surface and start_above_m + max_extra_travel_m below the tip's start
    // the cone base's reading lags the tip's below the surface by the cone's length
    const double cone_base_reach_m = s.depth_m + s.max_extra_travel_m - s.cone_length_m();
    const std::pair<const char*, double> curves[] = {
        {"lab.firmness_kPa_at_depth_mm", s.depth_m},
        {"lab.firmness_wetted_section_kPa_at_depth_mm", s.depth_m},
        {"lab.firmness_kPa_at_depth_below_surface_mm", s.depth_m + s.max_extra_travel_m},
        {"lab.firmness_kPa_at_cone_base_depth_mm", cone_base_reach_m},
        {"lab.firmness_kPa_at_travel_mm", s.start_above_m + s.depth_m + s.max_extra_travel_m}};
    for (const auto& [curve, reach_m] : curves)
      for (int depth_mm : kFirmnessDepthsMm)
        if (depth_mm <= 1e3 * reach_m + 1e-9) out.push_back({std::string(curve) + "." + std::to_string(depth_mm), false});
    if (s.depth_m >= 0.05 - 1e-12) add_keys(out, "lab", {"firmness_50mm_kPa"}, false);
    if (!points_.empty()) {  // several points: the curves above are their means, with these beside them
      for (int depth_mm : kFirmnessDepthsMm) {
        if (depth_mm <= 1e3 * s.depth_m + 1e-9)
          out.push_back({"lab.firmness_kPa_sd_at_depth_mm." + std::to_string(depth_mm), false});
        if (depth_mm <= 1e3 * cone_base_reach_m + 1e-9)
          out.push_back({"lab.firmness_kPa_sd_at_cone_base_depth_mm." + std::to_string(depth_mm), false});
      }
      if (s.depth_m >= 0.05 - 1e-12) add_keys(out, "lab", {"firmness_50mm_kPa_sd", "firmness_50mm_kPa_points"}, false);
      add_keys(out, "lab.penetrometer", {"points", "points_failed", "particles", "steps", "wall_time_s", "bonds_at_push", "bonds_broken",
                                         "bonds_broken_within_two_needle_radii", "bonds_broken_by_30mm",
                                         "bonds_yielded_intact"});
      return out;
    }
    add_keys(out, "lab.penetrometer",
             {"x_m", "y_m", "surface_z_m", "contact_z_m", "start_z_m", "contact_below_surface_m", "particles",
              "fixed_particles", "steps",
              "wall_time_s", "bonds_at_push", "bonds_broken", "bonds_broken_within_two_needle_radii",
              "bonds_broken_by_30mm", "bonds_yielded_intact", "bulk_speed_at_push_m_s", "max_speed_at_push_m_s",
              "max_sample_shift_m", "axis_offset_from_centre_of_mass_m"});
    return out;
  }
  void check(const dem::Model& model, const YamlSection& at) const override {
    if (model.material_index(settings_.needle_material) < 0)
      at.fail("penetrometer", "the needle's material '" + settings_.needle_material + "' is not a scene material");
  }
  json run(const MeasureContext& context, LabOutput& out) const override;

 private:
  // one push at the settings' point; its files named with `prefix` ("" for a single point, "point_2_")
  json run_one(const MeasureContext& context, const lab::PenetrometerSettings& s, LabOutput& out,
               const std::string& prefix) const;
  lab::PenetrometerSettings settings_;
  std::vector<std::pair<double, double>> points_;
};

json PenetrometerMeasurement::run(const MeasureContext& context, LabOutput& out) const {
  if (points_.empty()) return run_one(context, settings_, out, "");
  // several points, each pushed into the same bed as the run left it (each its own column): the curves are the
  // means over the points that reached a depth, with their sample SD
  // A point whose needle met no soil (the bed moved from under it) is reported and left out of the means; the
  // others stand. Only when every point failed has nothing been measured.
  json per_point = json::array();
  std::size_t failed = 0;
  std::string first_failure;
  for (std::size_t k = 0; k < points_.size(); ++k) {
    lab::PenetrometerSettings s = settings_;
    s.x_m = points_[k].first;
    s.y_m = points_[k].second;
    try {
      per_point.push_back(run_one(context, s, out, fmt::format("point_{}_", k + 1)));
    } catch (const std::runtime_error& e) {
      spdlog::warn("penetrometer point {} of {} left out of the means: {}", k + 1, points_.size(), e.what());
      per_point.push_back({{"penetrometer", {{"x_m", s.x_m}, {"y_m", s.y_m}}}, {"failed", e.what()}});
      if (failed++ == 0) first_failure = e.what();
    }
  }
  if (failed == points_.size())
    throw std::runtime_error(fmt::format("every one of the {} penetrometer points failed; the first: {}", failed, first_failure));
  auto measured = [](const json& one) { return !one.contains("failed"); };
  namespace stats = boost::math::statistics;
  auto mean_sd = [](const std::vector<double>& v) {
    const double m = stats::mean(v);
    return std::pair<double, double>{m, v.size() > 1 ? std::sqrt(stats::sample_variance(v)) : 0.0};
  };
  json result;
  // the calibration's reading (from first contact) and the hand instrument's (the cone base's depth): each the mean
  // over the points that reached a depth, with its sample SD
  struct MeanCurve {
    const char *key, *sd_key;
    bool writes_50mm;  // firmness_50mm_kPa and its SD and count are the first reading's
  };
  for (const auto& [key, sd_key, writes_50mm] :
       {MeanCurve{"firmness_kPa_at_depth_mm", "firmness_kPa_sd_at_depth_mm", true},
        MeanCurve{"firmness_kPa_at_cone_base_depth_mm", "firmness_kPa_sd_at_cone_base_depth_mm", false}}) {
    json curve = json::object(), curve_sd = json::object();
    for (int depth_mm : kFirmnessDepthsMm) {
      std::vector<double> at;
      for (const json& one : per_point)
        if (measured(one) && one[key].contains(std::to_string(depth_mm)))
          at.push_back(one[key][std::to_string(depth_mm)].get<double>());
      if (at.empty()) continue;
      const auto [m, sd] = mean_sd(at);
      curve[std::to_string(depth_mm)] = m;
      curve_sd[std::to_string(depth_mm)] = sd;
      if (depth_mm == 50 && writes_50mm) {
        result["firmness_50mm_kPa"] = m;
        result["firmness_50mm_kPa_sd"] = sd;
        result["firmness_50mm_kPa_points"] = at.size();
      }
    }
    result[key] = curve;
    result[sd_key] = curve_sd;
  }
  json total = {{"points", points_.size() - failed}, {"points_failed", failed}};
  for (const char* key : {"particles", "steps", "wall_time_s", "bonds_at_push", "bonds_broken",
                          "bonds_broken_within_two_needle_radii", "bonds_broken_by_30mm", "bonds_yielded_intact"}) {
    double sum = 0.0;
    for (const json& one : per_point)
      if (measured(one)) sum += one["penetrometer"][key].get<double>();
    total[key] = sum;
  }
  total["at"] = per_point;
  result["penetrometer"] = total;
  return result;
}

json PenetrometerMeasurement::run_one(const MeasureContext& context, const lab::PenetrometerSettings& s,
                                      LabOutput& out, const std::string& prefix) const {
  const MeasureSectionSpec& m = context.section;
  const dem::Model& model = context.model;
  const dem::State& bed = context.bed;
  const char* datum = s.depth_from == lab::PenetrometerSettings::DepthFrom::surface ? "the surface" : "first contact";
  if (s.placement == lab::PenetrometerSettings::Placement::highest_sphere)
    spdlog::info("penetrometer under the highest sphere: {} mm below {} at {} m/s", s.depth_m * 1e3, datum, s.speed_m_s);
  else if (s.placement == lab::PenetrometerSettings::Placement::centre_of_mass)
    spdlog::info("penetrometer over the bed's centre of mass: {} mm below {} at {} m/s", s.depth_m * 1e3, datum,
                 s.speed_m_s);
  else
    spdlog::info("penetrometer at ({:.3f}, {:.3f}) m: {} mm below {} at {} m/s", s.x_m, s.y_m, s.depth_m * 1e3, datum,
                 s.speed_m_s);
  const double most_s = (s.start_above_m + s.depth_m + s.max_extra_travel_m) / s.speed_m_s;
  const auto samples = static_cast<std::int64_t>(std::ceil(most_s / s.sample_interval_s));
  ProgressBar bar(std::cerr, 0, samples, most_s, progress_options_for_stderr());
  const lab::PenetrometerResult r = lab::run_penetrometer(model, bed, s, [&](double f) {
    bar.update(static_cast<std::int64_t>(f * static_cast<double>(samples)), f * most_s);
  });
  bar.finish(static_cast<std::int64_t>(r.tip_z_m.size()), static_cast<double>(r.tip_z_m.size()) * s.sample_interval_s);
  // One record, four datums and two sections (docs/lab.md, "Which depth, which S"): depth below first contact
  // with S = pi r^2 (the figures the shipped calibrations read), the tip's below the soil's surface under the
  // needle, the cone base's below that surface (the hand instrument's depth: 0 when the base is flush with the
  // surface), and the needle's travel from its start; and S the cone's wetted section.
  const double area = std::numbers::pi * s.needle_radius_m * s.needle_radius_m;
  const double cone_length_m = s.cone_length_m();
  std::vector<std::vector<std::string>> rows;
  rows.reserve(r.tip_z_m.size());
  for (std::size_t k = 0; k < r.tip_z_m.size(); ++k) {
    const double depth = r.curve.contact_z_m - r.tip_z_m[k];
    const double wetted = lab::wetted_section_m2(depth, s.needle_radius_m, s.cone_half_angle_deg);
    rows.push_back(number_cells({r.tip_z_m[k], r.force_N[k], depth, r.surface_z_m - r.tip_z_m[k],
                                 r.surface_z_m - r.tip_z_m[k] - cone_length_m, r.start_z_m - r.tip_z_m[k],
                                 r.force_N[k] / area / 1e3, wetted}));
    rows.back().push_back(wetted > 0 ? format_number(r.force_N[k] / wetted / 1e3) : std::string());
    rows.back().push_back(format_number(r.sample_shift_m[k]));
  }
  const std::string csv = support::csv_text({"tip_z_m", "force_N", "depth_m", "depth_below_surface_m",
                                             "cone_base_depth_m", "travel_m",
                                             "firmness_kPa", "wetted_section_m2", "firmness_wetted_kPa",
                                             "sample_shift_m"},
                                            rows);
  out.write(prefix + "penetration.csv", csv);
  std::vector<std::pair<double, double>> measured;
  if (m.measured_file) {
    const support::CsvTable t = support::read_csv(*m.measured_file);
    const std::size_t depth = t.column("depth_mm"), value = t.column(m.measured_column);
    for (std::size_t row = 0; row < t.row_count(); ++row) measured.emplace_back(t.number(row, depth), t.number(row, value));
  }
  out.write(prefix + "firmness_curve.svg", lab::firmness_curve_svg(r.curve, measured, "cone penetrometer: firmness against depth"));
  auto at_depths = [](const lab::FirmnessCurve& c) {
    json at = json::object();
    for (int depth_mm : kFirmnessDepthsMm) {
      const double p = c.firmness_at_Pa(depth_mm * 1e-3);
      if (std::isfinite(p)) at[std::to_string(depth_mm)] = p / 1e3;
    }
    return at;
  };
  json at_depth = at_depths(r.curve);
  // the bonds the push broke, and how many of them within two needle radii of the axis (at the tip's path)
  std::vector<std::vector<std::string>> broken_rows;
  std::size_t near_axis = 0, by_30mm = 0;
  std::vector<double> from_axis, below_surface;
  std::vector<bool> early;
  for (const auto& b : r.broken_bonds) {
    broken_rows.push_back(number_cells({b.centre_m.x(), b.centre_m.y(), b.centre_m.z(), b.from_axis_m,
                                        b.below_surface_m, b.by_30mm ? 1.0 : 0.0}));
    if (b.from_axis_m <= 2.0 * s.needle_radius_m) ++near_axis;
    by_30mm += b.by_30mm;
    from_axis.push_back(b.from_axis_m);
    below_surface.push_back(b.below_surface_m);
    early.push_back(b.by_30mm);
  }
  out.write(prefix + "broken_bonds.csv",
            support::csv_text({"x_m", "y_m", "z_m", "from_axis_m", "below_surface_m", "broken_by_30mm"}, broken_rows));
  if (r.bonds_at_push > 0)
    out.write(prefix + "broken_bonds.svg",
               lab::broken_bonds_svg(from_axis, below_surface, early, "bonds broken by the needle, where they were"));
  // a sample not at rest: the needle's speed is the scale (the paper's 0.01 m/s); a tenth of it moves the sample
  // by a tenth of the depth during the push
  if (r.bulk_speed_at_push_m_s > 0.1 * s.speed_m_s)
    spdlog::warn("penetrometer: the sample was not at rest when the push started: its centre of mass moved at {:.3g} "
                 "m/s (the needle {} m/s), its fastest sphere at {:.3g} m/s; let it settle longer",
                 r.bulk_speed_at_push_m_s, s.speed_m_s, r.max_speed_at_push_m_s);
  if (r.bonds_at_push > 0)
    spdlog::info("penetrometer: {} of {} bonds broken, {} within two needle radii of the axis", r.broken_bonds.size(),
                 r.bonds_at_push, near_axis);
  json result;
  if (m.block_diameter_mm) result["block_diameter_mm"] = *m.block_diameter_mm;
  result["firmness_kPa_at_depth_mm"] = at_depth;
  result["firmness_kPa_at_depth_below_surface_mm"] =
      at_depths(lab::firmness_curve_from_datum(r.tip_z_m, r.force_N, r.surface_z_m, s.needle_radius_m));
  result["firmness_kPa_at_cone_base_depth_mm"] = at_depths(
      lab::firmness_curve_from_datum(r.tip_z_m, r.force_N, r.surface_z_m - cone_length_m, s.needle_radius_m));
  result["firmness_kPa_at_travel_mm"] = at_depths(lab::firmness_curve_from_datum(r.tip_z_m, r.force_N, r.start_z_m, s.needle_radius_m));
  result["firmness_wetted_section_kPa_at_depth_mm"] =
      at_depths(lab::wetted_section_curve(r.curve, s.needle_radius_m, s.cone_half_angle_deg));
  if (at_depth.contains("50")) result["firmness_50mm_kPa"] = at_depth["50"];
  result["penetrometer"] = {{"x_m", r.x_m},
                         {"y_m", r.y_m},
                         {"surface_z_m", r.surface_z_m},
                         {"contact_z_m", r.curve.contact_z_m},
                         {"start_z_m", r.start_z_m},
                         {"contact_below_surface_m", r.surface_z_m - r.curve.contact_z_m},
                         {"particles", r.particles},
                         {"side_walls", r.side_walls},
                         {"fixed_particles", r.fixed_particles},
                         {"steps", r.steps},
                         {"wall_time_s", r.wall_s},
                         {"bonds_at_push", r.bonds_at_push},
                         {"bonds_broken", r.broken_bonds.size()},
                         {"bonds_broken_within_two_needle_radii", near_axis},
                         {"bonds_broken_by_30mm", by_30mm},
                         {"bonds_yielded_intact", r.bonds_yielded_intact},
                         {"bulk_speed_at_push_m_s", r.bulk_speed_at_push_m_s},
                         {"max_speed_at_push_m_s", r.max_speed_at_push_m_s},
                         {"max_sample_shift_m", r.max_sample_shift_m()},
                         {"axis_offset_from_centre_of_mass_m", r.axis_offset_from_centre_of_mass_m}};
  return result;
}

}  // namespace

std::shared_ptr<const Measurement> read_penetrometer_measurement(const YamlSection& section) {
  return std::make_shared<PenetrometerMeasurement>(read_settings(section), read_points(section));
}

}  // namespace rollsim::app
