// The scene `render MODEL.gltf` uses: a camera framing the model's bounds and default lights.
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace phong {

// Camera on +Z (a little above and to the right) at the distance where the bounding sphere fills
// the vertical field of view with a margin; a white key light (diffuse and specular) above the
// camera, a dim directional fill light from the lower right, ambient 0.15. Documented in
// docs/scene-format.md. Throws phong::Error naming the model when it is too large to frame.
Scene defaultSceneForModel(const std::string& model_path, const glm::vec3& bounds_center,
                           float bounds_radius);

}  // namespace phong
