#pragma once
// A scene's `machine:` section: a machine file (machines/*.yaml) with overrides, where its hitch pivot
// starts, and how the pass over the settled bed runs (coupling interval, series, pin-board lines).
// Read with the rest of the scene (every key checked, docs/coupling.md "The machine section of a
// scene"); turned into coupling::MachinePassSettings before any output exists, so that an error in the
// machine file refuses the run as an error in the scene does.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/yaml_document.h"
#include "coupling/machine_pass.h"
#include "lab/penetrometer.h"

namespace rollsim::app {

struct MachineSectionSpec {
  std::filesystem::path file;          // absolute; exists
  std::vector<std::string> overrides;  // "rollers/1/shape/radius_m=0.08", in file order
  // Everything but the machine itself and gravity, as read: pivot (x, y, and z unless "auto"),
  // clearance, duration, coupling, series, steady window, profiles.
  coupling::MachinePassSettings pass;
  // machine.penetrometer: a virtual cone penetrometer pushed into the finished bed after the pass
  std::optional<lab::PenetrometerSettings> penetrometer;
  std::optional<YamlSection> at;       // machine: for errors found later (machine file, placement)
};

// Reads `machine:` of the scene's top level; nullopt when the scene has none.
std::optional<MachineSectionSpec> read_machine_section(const YamlSection& root);

// Reads the machine file with its overrides; a MachineFileError becomes a SceneError at its own file,
// line and key (or at machine.set when an override is wrong). gravity_m_s2 is the scene's.
coupling::MachinePassSettings machine_pass_settings(const MachineSectionSpec& section, const dem::Vec3& gravity_m_s2);

}  // namespace rollsim::app
