// measure.compression: an unconfined compression test of the bed (lab/compression_test.h): the platen's record,
// the stress-strain curve, the strength, the broken bonds and the permanent strain.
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
#include "lab/compression_test.h"
#include "lab/paper_comparison.h"

namespace rollsim::app {

namespace {

using support::number_cells;

using nlohmann::json;

// measure.compression: an unconfined compression test of the bed (lab/compression_test.h).
lab::CompressionSettings read_settings(const YamlSection& test) {
  expect_keys(test, {"material", "speed_m_s", "max_strain", "unload", "start_above_m", "rest_s", "sample_interval_s",
                     "report_strains_pct", "average_strain_window_pct"});
  lab::CompressionSettings c;
  c.platen_material = test.required<std::string>("material");
  c.speed_m_s = test.optional<double>("speed_m_s", c.speed_m_s, Range::positive());
  c.max_strain = test.optional<double>("max_strain", c.max_strain, Range::open(0, 1));
  c.unload = test.optional<bool>("unload", c.unload);
  c.start_above_m = test.optional<double>("start_above_m", c.start_above_m, Range::non_negative());
  c.rest_s = test.optional<double>("rest_s", c.rest_s, Range::non_negative());
  c.sample_interval_s = test.optional<double>("sample_interval_s", c.sample_interval_s, Range::positive());
  if (test.has("report_strains_pct")) {
    c.report_strains.clear();
    for (double pct : test.required<std::vector<double>>("report_strains_pct")) {
      if (!(pct > 0 && pct < 100)) test.fail("report_strains_pct", "each strain must be in (0, 100) %");
      c.report_strains.push_back(pct / 100);
    }
  }
  c.average_strain_window = test.optional<double>("average_strain_window_pct", 100 * c.average_strain_window,
                                                  Range::open(0, 100)) / 100;
  return c;
}

class CompressionMeasurement final : public Measurement {
 public:
  explicit CompressionMeasurement(lab::CompressionSettings settings) : settings_(std::move(settings)) {}
  std::string_view key() const override { return "compression"; }
  std::string_view summary_entry() const override { return "compression"; }
  bool steps_the_model() const override { return true; }
  double stepped_time_s(const dem::State& bed) const override {
    double top_m = 0.0;  // down to max_strain of the specimen's height and back up as far
    for (std::size_t i = 0; i < bed.particles.size(); ++i)
      top_m = std::max(top_m, bed.particles.position[i].z() + bed.particles.radius[i]);
    return 2.0 * settings_.max_strain * top_m / settings_.speed_m_s;
  }
  PlannedKeys planned_keys(const MeasureSectionSpec&) const override {
    PlannedKeys out;
    add_keys(out, "lab.compression",
             {"peak_stress_kPa", "strain_at_peak", "broken_bond_fraction", "bonds_formed", "bonds_broken", "height_m",
              "diameter_m", "contact_z_m", "particles", "steps", "wall_time_s"});
    for (double strain : settings_.report_strains)  // written where the platen got to
      out.push_back({fmt::format("lab.compression.stress_kPa_at_strain_pct.{:g}", 100 * strain), false});
    if (settings_.unload) add_keys(out, "lab.compression", {"permanent_strain", "recovered_strain"}, false);
    return out;
  }
  void check(const dem::Model&, const YamlSection&) const override {}
  json run(const MeasureContext& context, LabOutput& out) const override;

 private:
  lab::CompressionSettings settings_;
};

json CompressionMeasurement::run(const MeasureContext& context, LabOutput& out) const {
  const lab::CompressionSettings& s = settings_;
  const dem::Model& model = context.model;
  const dem::Particles& bed = context.bed.particles;
  spdlog::info("compression test: platen at {} m/s to {:.3g} % strain{}", s.speed_m_s, 100 * s.max_strain,
               s.unload ? ", then back up" : "");
  dem::State state;
  state.particles = bed;
  ProgressBar bar(std::cerr, 0, 1000, 1.0, progress_options_for_stderr());
  const lab::CompressionResult r = lab::run_compression_test(model, std::move(state), s, [&](double f) {
    bar.update(static_cast<std::int64_t>(f * 1000), f);
  });
  bar.finish(1000, 1.0);
  std::vector<std::vector<std::string>> rows;
  rows.reserve(r.force_N.size());
  for (std::size_t k = 0; k < r.force_N.size(); ++k)
    rows.push_back(number_cells({r.time_s[k], r.platen_z_m[k], r.force_N[k], r.strain[k],
                                 r.force_N[k] / r.area_m2 / 1e3, r.loading[k] ? 1.0 : 0.0}));
  const std::string csv =
      support::csv_text({"time_s", "platen_z_m", "force_N", "strain", "stress_kPa", "loading"}, rows);
  out.write("compression.csv", csv);
  out.write("stress_strain.svg", lab::stress_strain_svg(r, "unconfined compression: stress against strain"));
  json at_strain = json::object();
  for (const auto& [strain, stress] : r.stress_at_strain_Pa) at_strain[fmt::format("{:g}", 100 * strain)] = stress / 1e3;
  json c = {{"peak_stress_kPa", r.peak_stress_Pa / 1e3},
            {"strain_at_peak", r.strain_at_peak},
            {"stress_kPa_at_strain_pct", at_strain},
            {"broken_bond_fraction", r.broken_bond_fraction()},
            {"bonds_formed", r.bonds_formed},
            {"bonds_broken", r.bonds_broken},
            {"height_m", r.height_m},
            {"diameter_m", r.diameter_m},
            {"contact_z_m", r.contact_z_m},
            {"particles", r.particles},
            {"steps", r.steps},
            {"wall_time_s", r.wall_s}};
  if (r.permanent_strain) {
    c["permanent_strain"] = *r.permanent_strain;
    c["recovered_strain"] = r.max_strain_reached - *r.permanent_strain;
  }
  spdlog::info("compression test: strength {:.4g} kPa at {:.3g} % strain, {} of {} bonds broken{}", r.peak_stress_Pa / 1e3,
               100 * r.strain_at_peak, r.bonds_broken, r.bonds_formed,
               r.permanent_strain ? fmt::format(", permanent strain {:.3g} %", 100 * *r.permanent_strain) : "");
  return json{{"compression", c}};
}

}  // namespace

std::shared_ptr<const Measurement> read_compression_measurement(const YamlSection& section) {
  return std::make_shared<CompressionMeasurement>(read_settings(section));
}

}  // namespace rollsim::app
