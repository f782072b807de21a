// Private to the glTF loader: the KHR_lights_punctual lights and the cameras of the drawn scene,
// placed by their nodes' world transforms. A malformed light (an index out of range, a negative
// intensity, a cone angle past π/2) is an error naming it; what is odd but usable is a warning.
#pragma once

#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "gltf/model_data.h"

namespace phong::gltf {

void readLightsAndCameras(const tinygltf::Model& model, const std::string& path, ModelData& out);

}  // namespace phong::gltf
