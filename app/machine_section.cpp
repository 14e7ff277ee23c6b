#include "app/machine_section.h"

#include <charconv>
#include <set>

namespace rollsim::app {

namespace {

// [x, y, z] with z a number or "auto".
void read_pivot(const YamlSection& machine, MachineSectionSpec& out) {
  const auto items = machine.required<std::vector<std::string>>("pivot_m");
  if (items.size() != 3) machine.fail("pivot_m", "must be [x, y, z] or [x, y, auto], got " + std::to_string(items.size()) + " items");
  auto number = [&](const std::string& text, const char* which) {
    double v = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
      machine.fail("pivot_m", std::string(which) + " must be a number, got '" + text + "'");
    return v;
  };
  out.pass.pivot_m = dem::Vec3(number(items[0], "x"), number(items[1], "y"), 0.0);
  if (items[2] != "auto") out.pass.pivot_z_m = number(items[2], "z (or auto)");
}

}  // namespace

std::optional<MachineSectionSpec> read_machine_section(const YamlSection& root) {
  const auto machine = root.optional_section("machine");
  if (!machine) return std::nullopt;
  expect_keys(*machine, {"file", "set", "pivot_m", "clearance_m", "place_on", "bekker_sinkage_exponent",
                         "settle_after_s", "prescribed_depth", "lower_onto_soil", "duration_s", "substeps", "stability", "series_interval_s", "steady_from_s",
                         "profiles", "profile_pitch_m", "pin_radius_m"});
  MachineSectionSpec s;
  s.at = *machine;
  s.file = machine->required_file("file");
  if (const auto set = machine->optional_section("set")) {
    for (const std::string& key : set->keys()) s.overrides.push_back(key + "=" + set->value_text(key));
  }
  read_pivot(*machine, s);
  s.pass.clearance_m = machine->optional<double>("clearance_m", s.pass.clearance_m, Range::non_negative());
  static constexpr std::string_view kPlaceOn[] = {"mean_surface", "clear_of_soil"};  // PlaceOn's order
  s.pass.place_on = static_cast<coupling::MachinePassSettings::PlaceOn>(machine->optional_choice("place_on", kPlaceOn, 0));
  s.pass.settle_after_s = machine->optional<double>("settle_after_s", s.pass.settle_after_s, Range::non_negative());
  s.pass.bekker_sinkage_exponent =
      machine->optional<double>("bekker_sinkage_exponent", s.pass.bekker_sinkage_exponent, Range::closed_open(0, 3));
  if (const auto held = machine->optional_section("prescribed_depth")) {
    expect_keys(*held, {"roller", "depth_m", "lowering_s"});
    coupling::MachinePassSettings::PrescribedDepth d;
    d.roller = held->required<std::string>("roller");
    d.depth_m = held->required<double>("depth_m", Range::non_negative());
    d.lowering_s = held->optional<double>("lowering_s", 0.2, Range::non_negative());
    s.pass.prescribed_depth = d;
  }
  if (const auto lower = machine->optional_section("lower_onto_soil")) {
    if (s.pass.prescribed_depth)
      machine->fail("lower_onto_soil", "the machine is either lowered onto the soil and let float or held at a depth (prescribed_depth): "
                      "not both");
    expect_keys(*lower, {"speed_m_s", "hold_s"});
    coupling::MachinePassSettings::LowerOntoSoil l;
    l.speed_m_s = lower->optional<double>("speed_m_s", l.speed_m_s, Range::positive());
    l.hold_s = lower->optional<double>("hold_s", l.hold_s, Range::non_negative());
    s.pass.lower_onto_soil = l;
  }
  s.pass.duration_s = machine->required<double>("duration_s", Range::positive());
  s.pass.coupling.substeps = machine->optional<int>("substeps", s.pass.coupling.substeps, Range::closed(1, 1000));
  if (const auto stability = machine->optional_section("stability")) {
    expect_keys(*stability, {"max_bound_fraction", "max_added_mass_ratio", "enforce"});
    s.pass.coupling.max_bound_fraction =
        stability->optional<double>("max_bound_fraction", s.pass.coupling.max_bound_fraction, Range::open_closed(0, 1));
    s.pass.coupling.max_added_mass_ratio =
        stability->optional<double>("max_added_mass_ratio", s.pass.coupling.max_added_mass_ratio, Range::positive());
    s.pass.coupling.enforce_stability = stability->optional<bool>("enforce", s.pass.coupling.enforce_stability);
  }
  s.pass.series_interval_s = machine->optional<double>("series_interval_s", s.pass.series_interval_s, Range::positive());
  s.pass.steady_from_s = machine->optional<double>("steady_from_s", s.pass.steady_from_s, Range::non_negative());
  if (s.pass.steady_from_s >= s.pass.duration_s)
    machine->fail("steady_from_s", "must be before the end of the pass (duration_s " + std::to_string(s.pass.duration_s) + " s)");
  std::set<std::string> names;
  for (const YamlSection& line : machine->optional_section_list("profiles")) {
    expect_keys(line, {"name", "start_m", "end_m"});
    coupling::ProfileLine p;
    p.name = line.required<std::string>("name");
    if (!names.insert(p.name).second) line.fail("name", "another profile is named '" + p.name + "'");
    p.start_m = line.required<dem::Vec3>("start_m");
    p.end_m = line.required<dem::Vec3>("end_m");
    if ((p.end_m - p.start_m).head<2>().norm() < 1e-9) line.fail("end_m", "must differ from start_m in x or y");
    s.pass.profiles.push_back(p);
  }
  s.pass.profile_pitch_m = machine->optional<double>("profile_pitch_m", s.pass.profile_pitch_m, Range::positive());
  s.pass.pin_radius_m = machine->optional<double>("pin_radius_m", s.pass.pin_radius_m, Range::positive());
  return s;
}

coupling::MachinePassSettings machine_pass_settings(const MachineSectionSpec& section, const dem::Vec3& gravity_m_s2) {
  coupling::MachinePassSettings p = section.pass;
  try {
    p.machine = coupling::read_machine_file(section.file, section.overrides);
  } catch (const coupling::MachineFileError& e) {
    // the machine file's own place; an override's error already names the override in its reason
    throw SceneError(e.file(), e.line(), e.column(), e.key(), e.reason() + " (machine file of the scene's machine.file)");
  }
  p.world.gravity_m_s2 = gravity_m_s2;
  if (p.prescribed_depth) {
    bool found = false;
    std::string names;
    for (const auto& r : p.machine.rollers) {
      found = found || r.name == p.prescribed_depth->roller;
      names += (names.empty() ? "" : ", ") + r.name;
    }
    if (!found)
      section.at->optional_section("prescribed_depth")
          ->fail("roller", "the machine has no roller '" + p.prescribed_depth->roller + "' (it has " + names + ")");
  }
  return p;
}

}  // namespace rollsim::app
