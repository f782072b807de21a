// libFuzzer target: the command line's scene overrides (scene/scene_overrides.h) on the report's
// scene: each input line is one `--set PATH=VALUE`, or `--only-light N`, `--terms LIST`,
// `--camera-position X,Y,Z`, `--camera-target X,Y,Z` when it starts with that word. Checked as
// the command line is, then applied. Anything may be refused with phong::Error; nothing else.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "scene/scene_json.h"
#include "scene/scene_overrides.h"
#include "util/error.h"

namespace {

// The report's scene, as assets/scenes/report.json has it (no mesh is loaded).
const char kScene[] = R"({"mesh": "none.gltf", "ambient": [0.1, 0.1, 0.1],
  "camera": {"position": [0, 0, 8], "target": [0, 0, 0], "fov_y_deg": 45},
  "lights": [
    {"type": "point", "position": [2, 2, 3], "diffuse": [1, 1, 1], "specular": [1, 1, 1],
     "attenuation": [1, 0.3, 0]},
    {"type": "directional", "direction": [0, 0, -1], "diffuse": [0, 1, 0], "specular": [0, 1, 0]},
    {"type": "spot", "position": [0, 0, 5], "direction": [0, 0, -1], "diffuse": [1, 1, 0],
     "specular": [1, 1, 0], "cutoff_deg": 18, "exponent": 0.5}]})";

bool startsWith(const std::string& text, const char* word, std::string* rest) {
  const std::string prefix = std::string(word) + " ";
  if (text.rfind(prefix, 0) != 0) return false;
  *rest = text.substr(prefix.size());
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const phong::Scene base = phong::parseScene(kScene, "report.json", "/nonexistent");
  phong::SceneOverrides overrides;
  std::istringstream lines(std::string(reinterpret_cast<const char*>(data), size));
  try {
    for (std::string line, rest; std::getline(lines, line);) {
      if (startsWith(line, "--only-light", &rest)) {
        overrides.only_light = std::atoi(rest.c_str());
      } else if (startsWith(line, "--terms", &rest)) {
        overrides.terms = rest;
      } else if (startsWith(line, "--camera-position", &rest)) {
        overrides.camera_position = rest;
      } else if (startsWith(line, "--camera-target", &rest)) {
        overrides.camera_target = rest;
      } else {
        overrides.sets.push_back(phong::splitSetArgument(line));
      }
    }
    phong::checkSceneOverrides(overrides);
    phong::Scene scene = base;
    phong::applySceneOverrides(scene, overrides, "report.json");
    (void)phong::sceneToJson(scene);
  } catch (const phong::Error&) {
  }
  return 0;
}
