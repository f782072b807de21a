// Changes to a loaded scene from the command line, without editing its file:
//   --set PATH=VALUE    any field, by the scene file's own path: lights[1].position=[0,0,-12],
//                       ambient=[0.1,0.1,0.1], lights[3].cutoff_deg=18,
//                       lights[0].attenuation[1]=0.3
//   --only-light N      lights[N] alone: every other light disabled
//   --terms LIST        the listed terms of ambient, diffuse, specular, emissive on, the others off
//   --camera-position X,Y,Z and --camera-target X,Y,Z
// Each is applied to the scene as JSON and the whole is read again by the scene file's own
// parser and validation: a bad value gets the file's one-line error, naming the path.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scene/scene.h"

namespace phong {

struct SceneOverrides {
  std::vector<std::pair<std::string, std::string>> sets;  // (PATH, VALUE), in the order given
  std::optional<int> only_light;
  std::optional<std::string> terms;            // "ambient,specular"
  std::optional<std::string> camera_position;  // "X,Y,Z"
  std::optional<std::string> camera_target;

  bool empty() const {
    return sets.empty() && !only_light && !terms && !camera_position && !camera_target;
  }
};

// "PATH=VALUE" → (PATH, VALUE); throws phong::Error("--set", ...) without an '='.
std::pair<std::string, std::string> splitSetArgument(const std::string& argument);

// Checks what can be checked without a scene (the paths' and values' syntax, --terms' names,
// X,Y,Z): throws phong::Error naming the option. Run when the command line is read.
void checkSceneOverrides(const SceneOverrides& overrides);

// Applies every override; throws phong::Error(file, "<path>: <what> (--set ...)") on a path the
// scene has no field for, a value its parser refuses, or a light index past the last light. The
// mesh cannot be overridden (it is loaded before). A scene the overrides make invalid is said
// "(after <from>)": the command line's overrides, a variant's set, an animation's ends.
void applySceneOverrides(Scene& scene, const SceneOverrides& overrides, const std::string& file,
                         const std::string& from = "the command line's overrides");

}  // namespace phong
