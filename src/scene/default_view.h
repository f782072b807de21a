// The scene `render MODEL.gltf` uses: a camera framing the model's bounds and default lights.
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace phong {

// Camera on +Z (a little above and to the right) at the distance where the bounding sphere fills
// the vertical field of view with a margin; a white key light (diffuse and specular) above the
// camera, a dim directional fill light from the lower right, ambient 0.15. Documented in
// docs/scene-format.md. A model too large or too far to frame as it is gets a transform that
// scales it down and centres it (said by framingNote); one beyond the transform's ranges throws
// phong::Error naming the model.
Scene defaultSceneForModel(const std::string& model_path, const glm::vec3& bounds_center,
                           float bounds_radius);

// What the default view did to the model's scale, in the scene file's words; "" when nothing.
std::string framingNote(const Transform& transform);

}  // namespace phong
