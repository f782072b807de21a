// Private to the two halves of gltf::validateModel: gltf_validate.cpp (buffers, accessors,
// meshes, materials, textures) and gltf_validate_nodes.cpp (nodes, skins, scenes, the budgets).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "gltf/gltf_element_names.h"
#include "util/error.h"

namespace phong::gltf {

constexpr int kByte = TINYGLTF_COMPONENT_TYPE_BYTE;
constexpr int kUnsignedByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
constexpr int kShort = TINYGLTF_COMPONENT_TYPE_SHORT;
constexpr int kUnsignedShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
constexpr int kUnsignedInt = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;

// The model under inspection, and the file every refusal names.
class ModelChecker {
 public:
  ModelChecker(const tinygltf::Model& model, const std::string& path)
      : model_(model), path_(path) {}

 protected:
  [[noreturn]] void fail(const std::string& element, const std::string& message) const {
    throw Error(path_, element.empty() ? message : element + ": " + message);
  }

  // -1 stands for "absent" where the field is optional.
  void checkRef(int value, std::size_t count, const std::string& element, const std::string& field,
                const char* target, bool optional = true) const {
    if (optional && value == -1) return;
    if (value < 0 || std::size_t(value) >= count) {
      fail(element, outOfRange(field, value, count, target));
    }
  }

  const tinygltf::Model& model_;
  const std::string& path_;
};

// "unsigned short", or "component type 1234" for a value glTF does not define.
std::string componentName(int component_type);
// "VEC3", or "type 99".
std::string typeName(int type);
bool allFinite(const std::vector<double>& values);

// Nodes (references, transforms, one parent each, no cycle), skins, then scenes (roots only).
void checkNodeGraph(const tinygltf::Model& model, const std::string& path);

// What the conversion will produce, known from the counts alone: refused before allocating.
// Relies on every other check having passed.
void checkDrawBudget(const tinygltf::Model& model, const std::string& path);

// What the conversion will decode from the accessors the drawn scene reads, each counted once
// however many primitives or nodes share it: refused before reading. Relies on every other check.
void checkReadBudget(const tinygltf::Model& model, const std::string& path);

}  // namespace phong::gltf
