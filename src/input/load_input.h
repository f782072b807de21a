// What every command opens: a scene file, or a bare model framed by the default view, with its
// model loaded, its warnings said, and its mipmaps built (CPU work a loading thread can do).
#pragma once

#include <map>
#include <string>

#include "assets/model_data.h"
#include "scene/scene.h"

namespace phong {

struct LoadedInput {
  Scene scene;
  ModelData model;  // the glTF at scene.mesh_path
};

// loadGltf, then the model's warnings (parts not drawn, extensions ignored...) on stderr, one
// line each, `phong-demo: warning: <mesh path>: <warning>` unless print_warnings is false, then
// its mipmaps. Throws phong::Error on a bad model.
ModelData loadModel(const std::string& mesh_path, bool print_warnings = true);

// `path` is a scene (.json: loadScene) or a model (.gltf/.glb: loadModel, framed by
// defaultSceneForModel). Throws phong::Error on a bad scene or model.
LoadedInput loadInput(const std::string& path, bool print_warnings = true);

// The same for many inputs sharing meshes: each mesh is loaded once, into `models` (by mesh
// path), and only the scene is returned.
Scene loadInputShared(const std::string& path, std::map<std::string, ModelData>& models,
                      bool print_warnings = true);

}  // namespace phong
