// libFuzzer target: KHR_lights_punctual, as Blender writes it. The input is the JSON of the
// extension's `lights` array and of the nodes that carry them ({"lights": [...], "nodes":
// [...]}), put into a small valid glTF with one triangle; the model is loaded (the loader's
// checks of lights and nodes) and its lights mapped to Phong's (load/model_lights.h). Anything may
// be refused with phong::Error; nothing else may escape, crash or trip a sanitizer.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gltf/gltf_loader.h"
#include "load/model_lights.h"
#include "util/error.h"
#include "util/files.h"

namespace {

std::string privateFolder() {
  static std::string folder = [] {
    char name[] = "/tmp/phong_fuzz_lights_XXXXXX";
    return std::string(::mkdtemp(name) != nullptr ? name : "/tmp");
  }();
  return folder;
}

// One triangle (positions only: 3 × vec3 floats, base64) under node 0. The input's "lights"
// become the extension's lights and its "nodes" follow node 0 as further roots of scene 0.
nlohmann::json gltfWith(const nlohmann::json& input) {
  nlohmann::json doc = nlohmann::json::parse(R"({"asset": {"version": "2.0"},
  "extensionsUsed": ["KHR_lights_punctual"],
  "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],
  "bufferViews": [{"buffer": 0, "byteLength": 36}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                 "min": [0, 0, 0], "max": [1, 1, 0]}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
  "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0})");
  if (input.contains("lights"))
    doc["extensions"]["KHR_lights_punctual"]["lights"] = input["lights"];
  if (input.contains("nodes") && input["nodes"].is_array()) {
    for (const nlohmann::json& node : input["nodes"]) {
      doc["nodes"].push_back(node);
      doc["scenes"][0]["nodes"].push_back(doc["nodes"].size() - 1);
    }
  }
  return doc;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Only a JSON object of the input's shape is of interest here: glTF's JSON parsing itself is
  // fuzz_gltf's.
  const nlohmann::json input = nlohmann::json::parse(data, data + size, nullptr, false);
  if (input.is_discarded() || !input.is_object()) return 0;
  const std::string text = gltfWith(input).dump();
  const std::string path = privateFolder() + "/model.gltf";
  try {
    phong::writeFileAtomic(path, std::vector<std::uint8_t>(text.begin(), text.end()));
    const phong::ModelData model = phong::loadGltf(path);
    std::vector<std::string> warnings;
    (void)phong::phongLightsFromModel(model, warnings);
  } catch (const phong::Error&) {
  }
  return 0;
}
