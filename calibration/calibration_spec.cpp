#include "calibration/calibration_spec.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <set>

#include "support/input_error.h"
#include "support/yaml_document.h"

namespace rollsim::calibration {

namespace {

using support::expect_keys;
using support::Range;
using Section = support::YamlSection;

// How many times a stage's whole design is run (`replicates`, default 1): a response that scatters between
// seeds (a pile's packing) needs replicates at every point, not only at the centre.
int read_replicates(const Section& s) {
  const int replicates = s.optional<int>("replicates", 1);
  if (replicates < 1) s.fail("replicates", fmt::format("replicates must be at least 1 (got {})", replicates));
  return replicates;
}

ScreeningStage read_screening(const Section& s) {
  expect_keys(s, {"design", "runs", "generators", "fraction", "centre_points", "replicates", "significance"});
  ScreeningStage stage;
  stage.design = s.optional<std::string>("design", stage.design);
  if (stage.design != "plackett_burman" && stage.design != "fractional_factorial" && stage.design != "full_factorial") {
    s.fail("design", "screening design must be plackett_burman, fractional_factorial or full_factorial");
  }
  stage.runs = s.optional<int>("runs", 0);
  stage.generators = s.optional<std::vector<std::string>>("generators", {});
  stage.fraction = s.optional<int>("fraction", 1);
  stage.centre_points = s.optional<int>("centre_points", 0);
  stage.replicates = read_replicates(s);
  stage.significance = s.optional<double>("significance", stage.significance);
  if (!(stage.significance > 0.0 && stage.significance < 1.0)) s.fail("significance", "significance must be in (0, 1)");
  return stage;
}

SteepestAscentStage read_path(const Section& s) {
  expect_keys(s, {"points", "step", "origin"});
  SteepestAscentStage stage;
  stage.points = s.optional<int>("points", stage.points);
  stage.step = s.optional<double>("step", stage.step);
  const auto origin = s.optional<std::string>("origin", "centre");
  if (origin == "centre" || origin == "center") {
    stage.origin = PathOrigin::centre;
  } else if (origin == "low") {
    stage.origin = PathOrigin::low;
  } else if (origin == "high") {
    stage.origin = PathOrigin::high;
  } else {
    s.fail("origin", "origin must be centre, low or high");
  }
  if (stage.points < 2) s.fail("points", "a path needs at least 2 points");
  if (!(stage.step > 0.0)) s.fail("step", "step must be positive");
  return stage;
}

ResponseSurfaceStage read_surface(const Section& s) {
  expect_keys(s, {"design", "alpha", "centre_points", "levels", "model", "replicates"});
  ResponseSurfaceStage stage;
  stage.design = s.optional<std::string>("design", stage.design);
  if (stage.design != "central_composite" && stage.design != "box_behnken" && stage.design != "full_factorial") {
    s.fail("design", "response_surface design must be central_composite, box_behnken or full_factorial");
  }
  try {
    stage.alpha = parse_alpha(s.optional<std::string>("alpha", "rotatable"));
    stage.model = parse_model_order(s.optional<std::string>("model", "quadratic"));
  } catch (const support::InputError& e) {
    s.fail(s.has("alpha") ? "alpha" : "model", e.what());
  }
  stage.centre_points = s.optional<int>("centre_points", stage.centre_points);
  stage.levels = s.optional<int>("levels", stage.levels);
  stage.replicates = read_replicates(s);
  return stage;
}

}  // namespace

CalibrationSpec read_calibration_spec(const std::filesystem::path& path) {
  // the scene's reader (support/yaml_document.h): the same messages, unknown and duplicate keys refused
  const support::YamlDocument document = support::YamlDocument::from_file(path, "CAL file");
  const Section top = document.root();
  expect_keys(top, {"name", "description", "scene", "response", "target", "set", "seed", "jobs", "factors", "screening",
                    "steepest_ascent", "response_surface", "optimize", "verify", "curve", "bootstrap"});
  CalibrationSpec spec;
  spec.file = path;
  const auto folder = path.parent_path();
  spec.name = top.required<std::string>("name");
  spec.description = top.optional<std::string>("description", "");
  spec.scene = folder / top.required<std::string>("scene");
  const Section response = top.section("response");
  expect_keys(response, {"key", "name"});
  spec.response_key = response.required<std::string>("key");
  std::string default_name = spec.response_key;
  for (char& c : default_name) {
    if (c == '.' || c == '/') c = '_';
  }
  spec.response_name = response.optional<std::string>("name", default_name);
  const Section target = top.section("target");
  expect_keys(target, {"value", "sd"});
  spec.target = target.required<double>("value");
  spec.target_sd = target.optional<double>("sd", 0.0);
  if (spec.target_sd < 0.0) target.fail("sd", "target.sd must not be negative");
  if (const auto sets = top.optional_section("set"))  // scene keys to values, each a value of --set
    for (const std::string& key : sets->keys()) spec.fixed_sets[key] = sets->required<std::string>(key);
  if (const auto seed_section = top.optional_section("seed")) {
    const Section& seed = *seed_section;
    expect_keys(seed, {"key", "base"});
    spec.seed_key = seed.optional<std::string>("key", spec.seed_key);
    spec.base_seed = seed.optional<std::int64_t>("base", spec.base_seed);
  }
  spec.jobs = top.optional<int>("jobs", 1);
  if (spec.jobs < 1) top.fail("jobs", "jobs must be at least 1");

  const std::vector<Section> factors = top.section_list("factors");
  if (factors.empty()) top.fail("factors", "'factors' must be a non-empty list");
  std::set<std::string> names;
  for (const Section& f : factors) {
    expect_keys(f, {"name", "key", "low", "high"});
    CalibrationFactor factor{f.required<std::string>("name"), f.required<std::string>("key"), f.required<double>("low"),
                             f.required<double>("high")};
    if (!(factor.low < factor.high)) f.fail("high", fmt::format("factor '{}': low must be below high", factor.name));
    if (!names.insert(factor.name).second) f.fail("name", fmt::format("factor '{}' appears twice", factor.name));
    spec.factors.push_back(factor);
  }

  if (top.has("screening")) {
    spec.screening = read_screening(top.section("screening"));
  }
  if (top.has("steepest_ascent")) {
    if (!spec.screening) top.fail("steepest_ascent", "steepest_ascent needs a screening stage before it");
    spec.steepest_ascent = read_path(top.section("steepest_ascent"));
  }
  spec.response_surface = read_surface(top.section("response_surface"));
  if (top.has("optimize")) {
    const Section o = top.section("optimize");
    expect_keys(o, {"region", "alternatives"});
    const auto region = o.optional<std::string>("region", "cube");
    if (region == "cube") {
      spec.region = SearchRegion::cube;
    } else if (region == "design") {
      spec.region = SearchRegion::design;
    } else {
      o.fail("region", "optimize.region must be cube or design");
    }
    spec.alternatives = o.optional<int>("alternatives", spec.alternatives);
  }
  if (top.has("verify")) {
    const Section verify = top.section("verify");
    expect_keys(verify, {"replicates", "conditions"});
    spec.verify_replicates = verify.optional<int>("replicates", 3);
    if (spec.verify_replicates < 0) verify.fail("replicates", "verify.replicates must not be negative");
    if (verify.has("conditions")) {
      const std::vector<Section> conditions = verify.section_list("conditions");
      if (conditions.empty()) verify.fail("conditions", "verify.conditions must be a non-empty list of {name, set, target}");
      std::set<std::string> condition_names;
      for (const Section& c : conditions) {
        expect_keys(c, {"name", "set", "target"});
        VerifyCondition condition;
        condition.name = c.required<std::string>("name");
        const bool folder_safe = !condition.name.empty() && std::all_of(condition.name.begin(), condition.name.end(), [](char ch) {
          return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
        });
        if (!folder_safe) c.fail("name", "a condition's name names its folder: letters, digits, '_' and '-' only");
        if (!condition_names.insert(condition.name).second)
          c.fail("name", fmt::format("condition '{}' appears twice", condition.name));
        const Section sets = c.section("set");
        if (sets.keys().empty()) c.fail("set", "'set' must map scene keys to values");
        for (const std::string& key : sets.keys()) {
          for (const auto& factor : spec.factors)
            if (factor.scene_key == key)
              sets.fail(key, fmt::format("'{}' is factor '{}': a condition may not set a calibrated factor", key, factor.name));
          condition.sets[key] = sets.required<std::string>(key);
        }
        condition.target = c.required<double>("target");
        spec.verify_conditions.push_back(std::move(condition));
      }
    }
  }
  if (top.has("curve")) {
    const Section curve = top.section("curve");
    expect_keys(curve, {"points"});
    const std::vector<Section> points = curve.section_list("points");
    if (points.empty()) curve.fail("points", "curve.points must be a non-empty list of {key, target, sd}");
    std::set<std::string> columns{spec.response_name};
    for (const Section& c : points) {
      expect_keys(c, {"key", "name", "target", "sd"});
      CurvePoint point;
      point.key = c.required<std::string>("key");
      std::string default_column = "curve_" + point.key;
      for (char& ch : default_column)
        if (ch == '.' || ch == '/') ch = '_';
      point.name = c.optional<std::string>("name", default_column);
      point.target = c.required<double>("target");
      point.sd = c.optional<double>("sd", 1.0);
      if (!(point.sd > 0.0)) c.fail("sd", "sd must be positive");
      if (!columns.insert(point.name).second) c.fail("name", fmt::format("column '{}' is named twice", point.name));
      spec.curve_points.push_back(std::move(point));
    }
  }
  if (top.has("bootstrap")) {
    const Section b = top.section("bootstrap");
    expect_keys(b, {"replicates", "seed"});
    spec.bootstrap_replicates = b.optional<int>("replicates", spec.bootstrap_replicates);
    spec.bootstrap_seed = static_cast<std::uint64_t>(
        b.optional<std::int64_t>("seed", static_cast<std::int64_t>(spec.bootstrap_seed), Range::non_negative()));
  }
  return spec;
}

}  // namespace rollsim::calibration
