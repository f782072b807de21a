// libFuzzer target: `--animate` specs (scene/animation.h): each input line is one spec, parsed
// and then evaluated at the first, a middle and the last of 7 frames of a small scene. Anything
// may be refused with phong::Error; nothing else may escape, crash or trip a sanitizer.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "scene/animation.h"
#include "scene/scene_json.h"
#include "util/error.h"

namespace {

const char kScene[] = R"({"mesh": "none.gltf",
  "camera": {"position": [0, 0, 8], "target": [0, 0, 0]},
  "lights": [{"type": "point", "position": [2, 2, 3], "attenuation": [1, 0.3, 0]},
             {"type": "spot", "position": [0, 0, 5], "direction": [0, 0, -1], "cutoff_deg": 18}]})";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const phong::Scene base = phong::parseScene(kScene, "scene.json", "/nonexistent");
  std::istringstream lines(std::string(reinterpret_cast<const char*>(data), size));
  try {
    std::vector<phong::AnimationSpec> specs;
    for (std::string line; std::getline(lines, line) && specs.size() < 8;) {
      specs.push_back(phong::parseAnimationSpec(line));
    }
    const phong::SceneSequence sequence(base, specs, "scene.json");
    for (int frame : {0, 3, 6}) (void)phong::sceneToJson(sequence.at(frame, 7));
  } catch (const phong::Error&) {
  }
  return 0;
}
