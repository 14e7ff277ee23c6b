#include "calibration/calibration_pipeline.h"

#include <boost/math/statistics/univariate_statistics.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <numeric>
#include <cmath>

#include "support/atomic_file.h"
#include "calibration/reports/calibration_report.h"
#include "calibration/fitting/curve_fit.h"
#include "calibration/designs/design_box_behnken.h"
#include "calibration/designs/design_central_composite.h"
#include "calibration/designs/design_factorial.h"
#include "calibration/designs/design_plackett_burman.h"
#include "calibration/fitting/fit_data.h"
#include "support/input_error.h"
#include "calibration/reports/response_plots.h"
#include "calibration/designs/steepest_ascent.h"
#include "calibration/sweeps/summary_lookup.h"
#include "calibration/sweeps/sweep_runner.h"

namespace rollsim::calibration {

namespace {

// Each stage's sweep draws its seeds from its own block, so no two runs of a calibration share a seed.
constexpr std::int64_t seeds_per_stage = 100000;

class Pipeline {
 public:
  Pipeline(const CalibrationSpec& spec, const CalibrationRunOptions& options) : spec_(spec), options_(options) {
    for (const auto& f : spec.factors) codings_.push_back(coding_from_range(f.name, f.low, f.high));
    active_.assign(spec.factors.size(), true);
  }

  CalibrationResult run() {
    if (spec_.screening) screen();
    if (spec_.steepest_ascent) climb();
    surface();
    const Eigen::VectorXd chain_solution = optimization_->level_set.nearest;
    if (spec_.verify_replicates > 0) verification_ = verify_at(chain_solution, "");
    if (!spec_.curve_points.empty()) {
      fit_whole_curve(chain_solution);
      if (spec_.verify_replicates > 0) curve_verification_ = verify_at(curve_->coded, "curve fit");
    }
    CalibrationResult result;
    result.spec = spec_;
    result.stages = std::move(stages_);
    result.codings = codings_;
    result.active = active_;
    result.optimization = std::move(optimization_);
    result.verification = std::move(verification_);
    result.curve = std::move(curve_);
    result.curve_verification = std::move(curve_verification_);
    result.report = options_.out_dir / "report.md";
    support::write_file_atomically(result.report, calibration_report_markdown(result));
    return result;
  }

 private:
  std::vector<FactorCoding> active_codings() const {
    std::vector<FactorCoding> out;
    for (std::size_t f = 0; f < codings_.size(); ++f) {
      if (active_[f]) out.push_back(codings_[f]);
    }
    return out;
  }

  // The stage's whole design `copies` times (replicate_design), said in its title: "..., 30 runs" becomes
  // "..., 30 runs x 4 replicates = 120 runs".
  static void replicate(StageResult& stage, int copies) {
    if (copies <= 1) return;
    const Eigen::Index once = stage.design.runs();
    replicate_design(stage.design, copies);
    stage.title += fmt::format(" x {} replicates = {} runs", copies, once * copies);
  }

  // Design on the active factors -> design.csv -> sweep (inactive factors fixed at their centre) -> results.
  support::CsvTable sweep(StageResult& stage, int stage_index, const std::map<std::string, std::string>& extra_sets = {}) {
    std::filesystem::create_directories(stage.dir);
    write_design_csv(stage.design, stage.dir / "design.csv");
    SweepSpec s;
    s.scene = spec_.scene;
    s.design = stage.dir / "design.csv";
    s.out_dir = stage.dir / "sweep";
    for (const auto& f : stage.design.factors) s.factors.push_back(f.name);
    for (std::size_t f = 0; f < spec_.factors.size(); ++f) {
      if (active_[f]) {
        s.scene_keys[spec_.factors[f].name] = spec_.factors[f].scene_key;
      } else {
        s.fixed_sets.push_back(spec_.factors[f].scene_key + "=" + support::format_number(codings_[f].centre));
      }
    }
    for (const auto& [key, value] : spec_.fixed_sets)
      if (extra_sets.count(key) == 0) s.fixed_sets.push_back(key + "=" + value);
    for (const auto& [key, value] : extra_sets) s.fixed_sets.push_back(key + "=" + value);
    s.responses = {{spec_.response_key, spec_.response_name}};
    s.seed_key = spec_.seed_key;
    s.base_seed = spec_.base_seed + seeds_per_stage * stage_index;
    s.runner = options_.runner;
    s.jobs = options_.jobs > 0 ? options_.jobs : spec_.jobs;
    s.responses_checked = options_.responses_checked;
    const SweepPlan plan = plan_sweep(s);
    spdlog::info("calibrate: {} ({} runs)", stage.title, plan.rows.size());
    const SweepSummary summary = options_.slurm ? run_sweep_slurm(plan, options_.slurm_options) : run_sweep_local(plan);
    if (!summary.failures.empty() || summary.finished < summary.rows) {
      throw support::InputError(fmt::format("calibrate: {}: {} of {} runs finished{}{}; fix the cause and run calibrate again "
                                   "(finished runs are kept)",
                                   stage.title, summary.finished, summary.rows, summary.failures.empty() ? "" : ": ",
                                   fmt::join(summary.failures, "; ")));
    }
    return support::read_csv(summary.results);
  }

  // The stage's `response` column (default: the calibration's) fitted on its design's factors, written as
  // <stem>.json and <stem>.txt in the stage's folder.
  FitReport fit(const StageResult& stage, ModelOrder order, const std::string& response = "",
                const std::string& stem = "fit") const {
    std::vector<std::string> names;
    std::map<std::string, FactorCoding> codings;
    for (const auto& f : stage.design.factors) {
      names.push_back(f.name);
      codings[f.name] = f;
    }
    FitDataSource source =
        fit_data_from_table(stage.results, response.empty() ? spec_.response_name : response, names, codings);
    FitReport report = make_fit_report(fit_response_surface(std::move(source.data), order), std::move(source.coding_sources));
    support::write_file_atomically(stage.dir / (stem + ".json"), fit_report_json(report).dump(2) + "\n");
    support::write_file_atomically(stage.dir / (stem + ".txt"), fit_report_text(report));
    return report;
  }

  // A solution in the active factors' real units, with the inactive factors at their centre: every factor's value.
  std::vector<double> every_factor(const std::vector<double>& active_solution) const {
    std::vector<double> out;
    std::size_t next = 0;
    for (std::size_t f = 0; f < codings_.size(); ++f) out.push_back(active_[f] ? active_solution[next++] : codings_[f].centre);
    return out;
  }

  void screen() {
    const ScreeningStage& cfg = *spec_.screening;
    StageResult stage;
    stage.kind = "screening";
    stage.dir = next_folder("screening");
    if (cfg.design == "plackett_burman") {
      stage.design = plackett_burman(codings_, cfg.runs);
      stage.title = fmt::format("Screening: Plackett-Burman design, {} runs", stage.design.runs());
    } else {
      const auto generators = cfg.design == "full_factorial" ? std::vector<std::string>{}
                              : cfg.generators.empty() ? standard_generators(static_cast<int>(codings_.size()), cfg.fraction)
                                                       : cfg.generators;
      stage.design = fractional_factorial(codings_, generators);
      stage.title = fmt::format("Screening: two-level factorial, {} runs", stage.design.runs());
    }
    if (cfg.centre_points > 0) add_centre_points(stage.design, cfg.centre_points);
    replicate(stage, cfg.replicates);
    stage.results = sweep(stage, folder_index());
    stage.fit = fit(stage, ModelOrder::linear);
    // Keep the factors whose main effect is significant; the others stay at their centre from now on.
    const auto& terms = stage.fit->anova.terms;
    std::size_t strongest = 0;
    for (std::size_t f = 0; f < terms.size(); ++f) {
      active_[f] = terms[f].p && *terms[f].p < cfg.significance;
      if (terms[f].f.value_or(0.0) > terms[strongest].f.value_or(0.0)) strongest = f;
    }
    if (std::none_of(active_.begin(), active_.end(), [](bool a) { return a; })) {
      active_[strongest] = true;
      stage.notes.push_back(fmt::format("no factor has p < {}; the strongest, {}, is kept alone", cfg.significance,
                                        codings_[strongest].name));
    }
    // A Box-Behnken design exists for 3 factors or more: with fewer significant, the strongest of the others
    // join them (by F), rather than the chain stopping after its screening
    if (spec_.response_surface.design == "box_behnken") {
      std::vector<std::size_t> by_strength(terms.size());
      std::iota(by_strength.begin(), by_strength.end(), std::size_t{0});
      std::stable_sort(by_strength.begin(), by_strength.end(), [&](std::size_t a, std::size_t b) {
        return terms[a].f.value_or(0.0) > terms[b].f.value_or(0.0);
      });
      std::vector<std::string> joined;
      for (const std::size_t f : by_strength) {
        if (std::count(active_.begin(), active_.end(), true) >= 3) break;
        if (!active_[f]) active_[f] = true, joined.push_back(codings_[f].name);
      }
      if (!joined.empty())
        stage.notes.push_back(fmt::format("Box-Behnken needs 3 factors: the strongest of the others join ({})",
                                          fmt::join(joined, ", ")));
    }
    std::vector<std::string> kept, fixed;
    for (std::size_t f = 0; f < codings_.size(); ++f) {
      (active_[f] ? kept : fixed).push_back(codings_[f].name);
    }
    stage.notes.push_back(fmt::format("kept (p < {}, or joined as noted): {}", cfg.significance, fmt::join(kept, ", ")));
    if (!fixed.empty()) stage.notes.push_back(fmt::format("fixed at their centre from here on: {}", fmt::join(fixed, ", ")));
    stage.plots = {"predicted_vs_actual.svg"};
    support::write_file_atomically(stage.dir / "plots" / stage.plots.front(), predicted_vs_actual_svg(*stage.fit));
    stages_.push_back(std::move(stage));
  }

  void climb() {
    const SteepestAscentStage& cfg = *spec_.steepest_ascent;
    const FitReport& screening = *stages_.back().fit;
    const auto k = static_cast<Eigen::Index>(codings_.size());
    Eigen::VectorXd origin = Eigen::VectorXd::Zero(k);
    const double corner = cfg.origin == PathOrigin::low ? -1.0 : cfg.origin == PathOrigin::high ? 1.0 : 0.0;
    for (Eigen::Index f = 0; f < k; ++f) {
      if (active_[static_cast<std::size_t>(f)]) origin(f) = corner;
    }
    const PolynomialSurface surface = screening.fit.surface();
    SteepestAscentOptions path;
    path.origin = origin;
    path.step = cfg.step;
    path.points = cfg.points;
    path.moves = active_;
    path.ascend = spec_.target > surface.value(origin);
    // From a corner of the screening box the path goes into the box or along its faces, never out of it: a
    // factor whose gradient points out (below its low level from the low corner) would soon leave what any run
    // can take (the paper's firmness path from the low corner took a bond stiffness negative), so it is held
    // at its origin value.
    std::vector<std::string> held;
    if (corner != 0.0) {
      const Eigen::VectorXd gradient = surface.gradient(origin);
      for (Eigen::Index f = 0; f < k; ++f) {
        const double moving = (path.ascend ? 1.0 : -1.0) * gradient(f);
        if (path.moves[static_cast<std::size_t>(f)] && moving * corner > 0.0) {
          path.moves[static_cast<std::size_t>(f)] = false;
          held.push_back(codings_[static_cast<std::size_t>(f)].name);
        }
      }
    }
    const Design full = steepest_ascent(codings_, surface, path);
    StageResult stage;
    stage.kind = "steepest_ascent";
    stage.title = fmt::format("Steepest {}: {} runs along the screening gradient", path.ascend ? "ascent" : "descent",
                              cfg.points);
    stage.dir = next_folder("steepest-ascent");
    stage.design = active_only(full);
    stage.results = sweep(stage, folder_index());
    // Recentre on the path run nearest the target; one path step becomes the new half range.
    const auto y = stage.results.numbers(stage.results.column(spec_.response_name));
    std::size_t best = 0;
    for (std::size_t i = 1; i < y.size(); ++i) {
      if (std::abs(y[i] - spec_.target) < std::abs(y[best] - spec_.target)) best = i;
    }
    const auto best_run = static_cast<Eigen::Index>(best);  // sweep rows are in standard order
    const Eigen::VectorXd step = (full.coded.row(1) - full.coded.row(0)).transpose();
    bool shifted = false;
    for (Eigen::Index f = 0; f < k; ++f) {
      if (!active_[static_cast<std::size_t>(f)]) continue;
      FactorCoding& c = codings_[static_cast<std::size_t>(f)];
      double centre = c.to_real(full.coded(best_run, f));
      const double half = std::abs(step(f)) > 0.0 ? std::abs(step(f)) * c.half_range : c.half_range;
      // The region spans the path's neighbours of that run; nearest at the path's first run (a corner of the
      // screening box), it would reach one step behind the origin, outside everything studied (below the low
      // level: a negative stiffness for the paper's firmness path). It then starts at the origin instead.
      const double origin_real = c.to_real(full.coded(0, f)), towards = step(f) >= 0.0 ? 1.0 : -1.0;
      if (towards * (centre - towards * half - origin_real) < 0.0) centre = origin_real + towards * half, shifted = true;
      c = FactorCoding{c.name, centre, half};
    }
    const bool bracketed = std::any_of(y.begin(), y.end(), [&](double v) { return v >= spec_.target; }) &&
                           std::any_of(y.begin(), y.end(), [&](double v) { return v <= spec_.target; });
    stage.notes.push_back(fmt::format("run {} ({} = {}) is nearest the target {}; the next design is centred there "
                                      "with one path step as its half range",
                                      best + 1, spec_.response_name, format_significant(y[best], 6), spec_.target));
    if (!held.empty())
      stage.notes.push_back(fmt::format("held at the path's origin, their gradient pointing out of the screening box: {}",
                                        fmt::join(held, ", ")));
    if (shifted)
      stage.notes.push_back("that run is the path's first: the next design starts at the path's origin instead of "
                            "reaching one step behind it");
    if (!bracketed) stage.notes.push_back("the path does not bracket the target: lengthen it or start elsewhere");
    stages_.push_back(std::move(stage));
  }

  Design active_only(const Design& full) const {
    Design d = full;
    d.factors = active_codings();
    d.coded.resize(full.runs(), static_cast<Eigen::Index>(d.factors.size()));
    Eigen::Index column = 0;
    for (std::size_t f = 0; f < active_.size(); ++f) {
      if (active_[f]) d.coded.col(column++) = full.coded.col(static_cast<Eigen::Index>(f));
    }
    return d;
  }

  void surface() {
    const ResponseSurfaceStage& cfg = spec_.response_surface;
    StageResult stage;
    stage.kind = "response_surface";
    stage.dir = next_folder("response-surface");
    const auto factors = active_codings();
    if (cfg.design == "central_composite") {
      stage.design = central_composite(factors, cfg.alpha, cfg.centre_points);
      stage.title = fmt::format("Response surface: central composite design (alpha {:.4g}), {} runs",
                                stage.design.coded.maxCoeff(), stage.design.runs());
    } else if (cfg.design == "box_behnken") {
      stage.design = box_behnken(factors, cfg.centre_points);
      stage.title = fmt::format("Response surface: Box-Behnken design, {} runs", stage.design.runs());
    } else {
      stage.design = multilevel_factorial(factors, cfg.levels);
      add_centre_points(stage.design, cfg.centre_points);
      stage.title = fmt::format("Response surface: {}-level factorial, {} runs", cfg.levels, stage.design.runs());
    }
    replicate(stage, cfg.replicates);
    stage.results = sweep(stage, folder_index());
    stage.fit = fit(stage, cfg.model);
    OptimizationRequest request;
    request.target = spec_.target;
    request.region = spec_.region;
    request.alternatives = spec_.alternatives;
    request.bootstrap_replicates = spec_.bootstrap_replicates;
    request.target_sd = spec_.target_sd;
    request.seed = spec_.bootstrap_seed;
    optimization_ = optimize_fit(*stage.fit, request);
    support::write_file_atomically(stage.dir / "optimize.json", optimization_json(*stage.fit, *optimization_).dump(2) + "\n");
    if (!optimization_->level_set.reachable) {
      stage.notes.push_back("the target is not reached inside the region: the verification runs at the closest point");
    }
    stage.plots = write_fit_plots(*stage.fit, stage.dir / "plots", spec_.target, optimization_->level_set.nearest);
    surface_stage_ = stages_.size();
    stages_.push_back(std::move(stage));
  }

  // The replicates at coded settings of the last response-surface stage (the chain's solution, or the curve
  // fit's): at the scene as it is, or at each of verify.conditions (each in its own folder of the stage, with the
  // same seeds), each against its own target. `what` names the settings in titles ("" for the chain's own).
  VerificationResult verify_at(const Eigen::VectorXd& coded, const std::string& what) {
    const StageResult& surface_stage = stages_[surface_stage_];
    // copied: the stages pushed below may move the surface stage's fit
    const auto factors = surface_stage.fit->fit.data.factors;
    const std::vector<double> solution = real_settings(*surface_stage.fit, coded);
    const auto stage_dir = next_folder(what.empty() ? "verification" : "curve-fit-verification");
    const int stage_index = folder_index();
    const std::string settings = what.empty() ? "the calibrated settings" : "the " + what + "'s settings";
    std::vector<VerifyCondition> conditions = spec_.verify_conditions;
    const bool named = !conditions.empty();
    if (!named) conditions.push_back({"", {}, spec_.target});
    VerificationResult v;
    for (const VerifyCondition& condition : conditions) {
      StageResult stage;
      stage.kind = "verification";
      stage.title = named ? fmt::format("Verification at {}: {} runs at {}", condition.name, spec_.verify_replicates, settings)
                          : fmt::format("Verification: {} runs at {}", spec_.verify_replicates, settings);
      stage.dir = named ? stage_dir / condition.name : stage_dir;
      stage.design.kind = "verification";
      stage.design.factors = factors;
      stage.design.coded = coded.transpose().replicate(spec_.verify_replicates, 1);
      stage.design.point_type.assign(static_cast<std::size_t>(spec_.verify_replicates), "verification");
      set_standard_order(stage.design);
      stage.results = sweep(stage, stage_index, condition.sets);
      if (named) {
        std::vector<std::string> sets;
        for (const auto& [key, value] : condition.sets) sets.push_back(key + " = " + value);
        stage.notes.push_back(fmt::format("condition {}: {}; target {}", condition.name, fmt::join(sets, ", "),
                                          condition.target));
      }
      ConditionVerification c;
      c.name = condition.name;
      c.target = condition.target;
      c.responses = stage.results.numbers(stage.results.column(spec_.response_name));
      mean_sd(c.responses, c.mean, c.sd);
      c.relative_error_pct = 100.0 * (c.mean - c.target) / c.target;
      v.responses.insert(v.responses.end(), c.responses.begin(), c.responses.end());
      if (named) v.conditions.push_back(std::move(c));
      stages_.push_back(std::move(stage));
    }
    mean_sd(v.responses, v.mean, v.sd);
    v.relative_error_pct = 100.0 * (v.mean - spec_.target) / spec_.target;
    v.settings = every_factor(solution);
    return v;
  }

  // Beyond the paper: every measured point of the curve (spec.curve_points) read from the response-surface
  // stage's runs, a quadratic surface for each, and the settings that minimise their weighted misses together.
  void fit_whole_curve(const Eigen::VectorXd& chain_solution) {
    const StageResult& surface_stage = stages_[surface_stage_];
    StageResult stage;
    stage.kind = "curve_fit";
    stage.title = fmt::format("Whole-curve fit: {} measured points by weighted least squares on the response surfaces",
                              spec_.curve_points.size());
    stage.dir = next_folder("curve-fit");
    std::filesystem::create_directories(stage.dir);
    stage.design = surface_stage.design;
    stage.results = surface_stage.results;
    // every point's value from each run's summary.json, as a column of the stage's table
    const std::size_t run_column = stage.results.column("run");
    for (const CurvePoint& point : spec_.curve_points) {
      stage.results.header.push_back(point.name);
      for (std::size_t r = 0; r < stage.results.row_count(); ++r) {
        const auto run = static_cast<int>(stage.results.number(r, run_column));
        const auto summary_path =
            surface_stage.dir / "sweep" / "runs" / fmt::format("row-{:04d}", run) / "summary.json";
        const double value = lookup_response(read_summary(summary_path), point.key, summary_path.string());
        stage.results.rows[r].push_back(support::CsvCell{support::format_number(value), 0, 0});
      }
    }
    {
      std::vector<std::vector<std::string>> rows;
      for (const auto& row : stage.results.rows) {
        rows.emplace_back();
        for (const support::CsvCell& cell : row) rows.back().push_back(cell.text);
      }
      support::write_file_atomically(stage.dir / "results.csv", support::csv_text(stage.results.header, rows));
    }
    CurveFitRequest request;
    request.lower = optimization_->lower;
    request.upper = optimization_->upper;
    CurveCalibration curve;
    for (const CurvePoint& point : spec_.curve_points) {
      const FitReport report = fit(stage, spec_.response_surface.model, point.name, "fit_" + point.name);
      CurvePointFit fitted;
      fitted.point = point;
      fitted.r2 = report.statistics.r2;
      fitted.adj_r2 = report.statistics.adj_r2;
      fitted.pred_r2 = report.statistics.pred_r2;
      fitted.at_level_set = report.fit.surface().value(chain_solution);
      curve.points.push_back(fitted);
      request.surfaces.push_back(report.fit.surface());
      request.targets.push_back(point.target);
      request.sd.push_back(point.sd);
    }
    const CurveFitResult minimum = fit_curve(request);
    curve.coded = minimum.coded;
    curve.objective = minimum.objective;
    curve.rms_miss = minimum.rms_miss;
    curve.at_bound = minimum.at_bound;
    double ss = 0.0;
    for (std::size_t i = 0; i < curve.points.size(); ++i) {
      curve.points[i].at_curve_fit = minimum.predicted[i];
      ss += std::pow(curve.points[i].at_level_set - curve.points[i].point.target, 2);
    }
    curve.rms_miss_level_set = std::sqrt(ss / static_cast<double>(curve.points.size()));
    curve.settings = every_factor(real_settings(*surface_stage.fit, curve.coded));
    for (std::size_t f = 0, a = 0; f < codings_.size(); ++f)
      if (active_[f] && curve.at_bound[a++])
        stage.notes.push_back(fmt::format("the minimum lies on the search region's bound in {}: the curve asks for "
                                          "more than the region holds", spec_.factors[f].name));
    support::write_file_atomically(stage.dir / "curve_fit.json", curve_json(curve).dump(2) + "\n");
    curve_ = std::move(curve);
    stages_.push_back(std::move(stage));
  }

  nlohmann::ordered_json curve_json(const CurveCalibration& c) const {
    nlohmann::ordered_json j;
    j["objective"] = c.objective;
    j["rms_miss"] = c.rms_miss;
    j["rms_miss_at_level_set_solution"] = c.rms_miss_level_set;
    for (std::size_t f = 0; f < spec_.factors.size(); ++f) j["settings"][spec_.factors[f].name] = c.settings[f];
    for (const CurvePointFit& p : c.points)
      j["points"].push_back({{"key", p.point.key}, {"name", p.point.name}, {"target", p.point.target}, {"sd", p.point.sd},
                             {"r2", p.r2}, {"adj_r2", p.adj_r2}, {"pred_r2", p.pred_r2},
                             {"at_level_set_solution", p.at_level_set}, {"at_curve_fit", p.at_curve_fit}});
    return j;
  }

  // sample mean and SD (n - 1; 0 for one run)
  static void mean_sd(const std::vector<double>& x, double& mean, double& sd) {
    namespace stats = boost::math::statistics;
    mean = x.empty() ? 0.0 : stats::mean(x);
    sd = x.size() > 1 ? std::sqrt(stats::sample_variance(x)) : 0.0;
  }

  const CalibrationSpec& spec_;
  const CalibrationRunOptions& options_;
  std::vector<FactorCoding> codings_;
  std::vector<bool> active_;
  std::vector<StageResult> stages_;
  std::optional<OptimizationReport> optimization_;
  std::optional<VerificationResult> verification_;
  std::optional<CurveCalibration> curve_;
  std::optional<VerificationResult> curve_verification_;
  std::size_t surface_stage_ = 0;  // index in stages_ of the response-surface stage
  // Each stage's folder is numbered in the order run (a verification with conditions is one folder of several
  // stages); the folder's number less one is also its block of seeds.
  int folders_ = 0;
  std::filesystem::path next_folder(const std::string& name) {
    return options_.out_dir / fmt::format("{}-{}", ++folders_, name);
  }
  int folder_index() const { return folders_ - 1; }
};

}  // namespace

CalibrationResult run_calibration(const CalibrationSpec& spec, const CalibrationRunOptions& options) {
  if (options.out_dir.empty()) throw support::InputError("calibrate: no output directory");
  return Pipeline(spec, options).run();
}

}  // namespace rollsim::calibration
