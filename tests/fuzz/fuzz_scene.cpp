// libFuzzer target: the scene parser and validator on arbitrary bytes.
// Every input must either parse or throw SceneError; anything else (another
// exception, a crash, a sanitizer report) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/core_types.hpp"
#include "scene/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    triax::parse_scene(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
  } catch (const triax::SceneError&) {
  }
  return 0;
}
