// glTF 2.0 (.gltf and .glb) → ModelData. tinygltf parses; everything is validated here before any
// of it can reach GL (tinygltf 2.7 checks neither accessor bounds nor index ranges).
#pragma once

#include <string>

#include "gltf/model_data.h"

namespace phong {

// Loads every mesh of the default scene (or scene 0), with node transforms baked into vertices.
// Throws phong::Error naming `path` and what is wrong on any malformed or unsupported input.
ModelData loadGltf(const std::string& path);

}  // namespace phong
