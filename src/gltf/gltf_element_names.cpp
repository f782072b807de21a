#include "gltf/gltf_element_names.h"

namespace phong::gltf {

std::string elementName(const char* array, std::size_t index) {
  return std::string(array) + "[" + std::to_string(index) + "]";
}

std::string primitiveName(int mesh, int primitive) {
  return "meshes[" + std::to_string(mesh) + "].primitives[" + std::to_string(primitive) + "]";
}

std::string outOfRange(const std::string& field, long long value, std::size_t count,
                       const char* target) {
  return field + " " + std::to_string(value) + " out of range (" + std::to_string(count) + " " +
         target + ")";
}

}  // namespace phong::gltf
