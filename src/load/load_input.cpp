#include "load/load_input.h"

#include <algorithm>
#include <cstdio>

#include "gltf/gltf_loader.h"
#include "load/model_lights.h"
#include "scene/default_view.h"
#include "scene/scene_json.h"
#include "util/paths.h"
#include "util/text.h"

namespace phong {
namespace {

bool isModelFile(const std::string& path) {
  const std::string ext = fileExtensionLower(path);
  return ext == ".gltf" || ext == ".glb";
}

// Warnings of one kind (the same text but for numbers and names: a thousand lights past the
// limit, every node of a skin) are one line, with a count, in the order they first came.
void printWarnings(const std::string& file, const std::vector<std::string>& warnings) {
  std::vector<std::pair<std::string, int>> firsts;  // first warning of each shape, count
  std::vector<std::string> shapes;
  for (const std::string& warning : warnings) {
    const std::string shape = messageShape(warning);
    const auto seen = std::find(shapes.begin(), shapes.end(), shape);
    if (seen != shapes.end()) {
      ++firsts[std::size_t(seen - shapes.begin())].second;
    } else {
      shapes.push_back(shape);
      firsts.emplace_back(warning, 1);
    }
  }
  for (const auto& [warning, count] : firsts) {
    std::fprintf(stderr, "phong-demo: warning: %s: %s", file.c_str(), warning.c_str());
    if (count > 1) std::fprintf(stderr, " (and %d more like it)", count - 1);
    std::fprintf(stderr, "\n");
  }
}

// The model's lights in place of the scene's, their mapping's warnings said.
void takeModelLights(Scene& scene, const ModelData& model, const std::string& mesh_path,
                     bool print_warnings) {
  std::vector<std::string> warnings;
  scene.lights = phongLightsFromModel(model, warnings);
  scene.lights_from_model = false;  // from here on, ordinary scene lights (Ctrl+S writes them)
  if (print_warnings) {
    printWarnings(mesh_path, warnings);
  }
}

// `notes`: what the default view did that the model's own warnings do not say (printed here).
Scene sceneForModel(const std::string& path, const ModelData& model, const LoadOptions& options,
                    std::vector<std::string>& notes) {
  Scene scene = defaultSceneForModel(path, model.bounds.center(), model.bounds.radius());
  const std::string framing = framingNote(scene.transform);
  if (!framing.empty()) notes.push_back(framing);
  const bool wants_camera = options.model_camera || options.camera >= 0;
  const bool rescaled = !framing.empty();
  // The model's own lights and cameras stand at its own scale, not at the one it is drawn at.
  if (rescaled && options.model_lights && !model.lights.empty()) {
    notes.push_back(
        "its own lights are not used: they stand at the model's scale, not the "
        "one it is drawn at (the default lights light it)");
  } else if (options.model_lights && !model.lights.empty()) {
    takeModelLights(scene, model, path, options.print_warnings);
  }
  if (rescaled && wants_camera && !model.cameras.empty()) {
    notes.push_back(
        "its own camera is not used: it stands at the model's scale (the default "
        "view frames it)");
  } else if (wants_camera) {
    if (const auto camera = cameraFromModel(model, options.camera, path)) scene.camera = *camera;
  }
  if (options.print_warnings) printWarnings(path, notes);
  validateScene(scene, path);
  return scene;
}

Scene finishScene(Scene scene, const ModelData& model, const LoadOptions& options,
                  const std::string& path) {
  if (scene.lights_from_model) {
    takeModelLights(scene, model, scene.mesh_path, options.print_warnings);
    validateScene(scene, path);
  }
  return scene;
}

}  // namespace

ModelData loadModel(const std::string& mesh_path, bool print_warnings) {
  ModelData model = loadGltf(mesh_path);
  if (print_warnings) {
    // Parts of the model that are not drawn (points, lines, skins...) are said, not hidden.
    printWarnings(mesh_path, model.warnings);
  }
  prepareMipmaps(model);
  return model;
}

LoadedInput loadInput(const std::string& path, const LoadOptions& options) {
  LoadedInput input;
  if (isModelFile(path)) {
    input.model = loadModel(path, options.print_warnings);
    std::vector<std::string> notes;
    input.scene = sceneForModel(path, input.model, options, notes);
    // Shown with the file's own warnings (the viewer's File section).
    input.model.warnings.insert(input.model.warnings.end(), notes.begin(), notes.end());
  } else {
    Scene scene = loadScene(path);
    input.model = loadModel(scene.mesh_path, options.print_warnings);
    input.scene = finishScene(std::move(scene), input.model, options, path);
  }
  return input;
}

Scene loadInputShared(const std::string& path, std::map<std::string, ModelData>& models,
                      const LoadOptions& options) {
  if (isModelFile(path)) {
    auto it = models.find(path);
    if (it == models.end())
      it = models.emplace(path, loadModel(path, options.print_warnings)).first;
    std::vector<std::string> notes;
    return sceneForModel(path, it->second, options, notes);
  }
  Scene scene = loadScene(path);
  auto it = models.find(scene.mesh_path);
  if (it == models.end()) {
    it = models.emplace(scene.mesh_path, loadModel(scene.mesh_path, options.print_warnings)).first;
  }
  return finishScene(std::move(scene), it->second, options, path);
}

}  // namespace phong
