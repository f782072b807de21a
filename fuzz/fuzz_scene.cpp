// libFuzzer target: scene JSON (scene/scene_json.h, scene/strict_json.h). Any input may be
// refused with phong::Error; nothing else may escape, crash or trip a sanitizer.
#include <cstddef>
#include <cstdint>
#include <string>

#include "scene/scene_json.h"
#include "util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const phong::Scene scene = phong::parseScene(
        std::string(reinterpret_cast<const char*>(data), size), "fuzz.json", "/nonexistent");
    (void)phong::sceneToJson(scene);
  } catch (const phong::Error&) {
  }
  return 0;
}
