#include "input/load_input.h"

#include <cstdio>

#include "assets/gltf_loader.h"
#include "scene/default_view.h"
#include "scene/scene_json.h"
#include "util/paths.h"

namespace phong {
namespace {

bool isModelFile(const std::string& path) {
  const std::string ext = fileExtensionLower(path);
  return ext == ".gltf" || ext == ".glb";
}

}  // namespace

ModelData loadModel(const std::string& mesh_path, bool print_warnings) {
  ModelData model = loadGltf(mesh_path);
  if (print_warnings) {
    // Parts of the model that are not drawn (points, lines, skins...) are said, not hidden.
    for (const std::string& warning : model.warnings) {
      std::fprintf(stderr, "phong-demo: warning: %s: %s\n", mesh_path.c_str(), warning.c_str());
    }
  }
  prepareMipmaps(model);
  return model;
}

LoadedInput loadInput(const std::string& path, bool print_warnings) {
  LoadedInput input;
  if (isModelFile(path)) {
    input.model = loadModel(path, print_warnings);
    input.scene =
        defaultSceneForModel(path, input.model.bounds.center(), input.model.bounds.radius());
  } else {
    input.scene = loadScene(path);
    input.model = loadModel(input.scene.mesh_path, print_warnings);
  }
  return input;
}

Scene loadInputShared(const std::string& path, std::map<std::string, ModelData>& models,
                      bool print_warnings) {
  if (isModelFile(path)) {
    auto it = models.find(path);
    if (it == models.end()) it = models.emplace(path, loadModel(path, print_warnings)).first;
    return defaultSceneForModel(path, it->second.bounds.center(), it->second.bounds.radius());
  }
  Scene scene = loadScene(path);
  if (!models.count(scene.mesh_path)) {
    models.emplace(scene.mesh_path, loadModel(scene.mesh_path, print_warnings));
  }
  return scene;
}

}  // namespace phong
