// libFuzzer target: the scene reader (app/yaml_document.h + app/scene_spec.h) on arbitrary bytes. Every input
// must end in a SceneError (or be a valid scene): no crash, no sanitizer report, no hang. Fuzzed by tools/fuzz.sh
// (clang -fsanitize=fuzzer,address,undefined); the normal build replays its corpus through it (replay_main.cpp).
#include <cstddef>
#include <cstdint>
#include <string>

#include "app/scene_spec.h"
#include "app/yaml_document.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const rollsim::app::YamlDocument document = rollsim::app::YamlDocument::from_string(
        std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml", "/nonexistent");
    (void)rollsim::app::read_scene(document);
  } catch (const rollsim::app::SceneError&) {
    // the expected end of a bad scene: a message with file, line and key
  }
  return 0;
}
