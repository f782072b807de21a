// What every command opens: a scene file, or a bare model framed by the default view, with its
// model loaded, its warnings said, and its mipmaps built (CPU work a loading thread can do).
// A model's own lights and camera (KHR_lights_punctual, cameras: load/model_lights.h) replace
// the default ones, unless asked not to.
#pragma once

#include <map>
#include <string>

#include "gltf/model_data.h"
#include "scene/scene.h"

namespace phong {

struct LoadedInput {
  Scene scene;
  ModelData model;  // the glTF at scene.mesh_path
};

struct LoadOptions {
  bool model_lights =
      true;  // a bare model lit by its own lights when it has any (--default-lights)
  bool model_camera = true;  // ... seen through its first perspective camera (--default-camera)
  int camera = -1;           // glTF cameras[N] instead of the first (--camera N)
  bool print_warnings = true;
};

// loadGltf, then the model's warnings (parts not drawn, extensions ignored...) on stderr, one
// line each, `phong-demo: warning: <mesh path>: <warning>` unless print_warnings is false, then
// its mipmaps. Throws phong::Error on a bad model.
ModelData loadModel(const std::string& mesh_path, bool print_warnings = true);

// `path` is a scene (.json: loadScene; "lights": "from_model" takes the model's) or a model
// (.gltf/.glb: loadModel, framed by defaultSceneForModel, then its own lights and camera as
// `options` say). Throws phong::Error on a bad scene or model.
LoadedInput loadInput(const std::string& path, const LoadOptions& options = {});

// The same for many inputs sharing meshes: each mesh is loaded once, into `models` (by mesh
// path), and only the scene is returned.
Scene loadInputShared(const std::string& path, std::map<std::string, ModelData>& models,
                      const LoadOptions& options = {});

}  // namespace phong
