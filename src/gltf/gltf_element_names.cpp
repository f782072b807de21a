#include "gltf/gltf_element_names.h"

namespace phong::gltf {

std::string elementName(const char* array, std::size_t index) {
  return std::string(array) + "[" + std::to_string(index) + "]";
}

std::string primitiveName(int mesh, int primitive) {
  return "meshes[" + std::to_string(mesh) + "].primitives[" + std::to_string(primitive) + "]";
}

}  // namespace phong::gltf
