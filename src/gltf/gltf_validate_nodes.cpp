// The node graph half of gltf::validateModel, and what the drawn scene will cost to read and draw.
#include <algorithm>
#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "gltf/gltf_element_names.h"
#include "gltf/gltf_limits.h"
#include "gltf/gltf_validate.h"
#include "gltf/gltf_validate_parts.h"

namespace phong::gltf {
namespace {

using tinygltf::Accessor;
using tinygltf::Model;

bool isTriangles(int mode) {
  return mode == TINYGLTF_MODE_TRIANGLES || mode == TINYGLTF_MODE_TRIANGLE_STRIP ||
         mode == TINYGLTF_MODE_TRIANGLE_FAN;
}

// Nodes, skins and scenes: the hierarchy loadGltf walks must be a forest of the model's nodes.
class NodeGraphValidator : public ModelChecker {
 public:
  NodeGraphValidator(const Model& model, const std::string& path)
      : ModelChecker(model, path), parent_(model.nodes.size(), -1) {}

  void run() {
    checkNodes();
    checkSkins();
    checkScenes();
  }

 private:
  void checkNodes() {
    const std::size_t count = model_.nodes.size();
    for (std::size_t i = 0; i < count; ++i) {
      const tinygltf::Node& node = model_.nodes[i];
      const std::string element = elementName("nodes", i);
      checkRef(node.mesh, model_.meshes.size(), element, "mesh", "meshes");
      checkRef(node.skin, model_.skins.size(), element, "skin", "skins");
      checkRef(node.camera, model_.cameras.size(), element, "camera", "cameras");
      checkTransform(node, element);
      for (int child : node.children) {
        checkRef(child, count, element, "child", "nodes", false);
        if (std::size_t(child) == i) fail(element, "is its own child");
        if (parent_[child] != -1) {
          fail(elementName("nodes", child), "has two parents (nodes " +
                                                std::to_string(parent_[child]) + " and " +
                                                std::to_string(i) + ")");
        }
        parent_[child] = int(i);
      }
    }
    // With one parent each, a node no root reaches hangs below a cycle: climb to it.
    std::vector<bool> reached(count, false);
    std::vector<int> stack;
    for (std::size_t i = 0; i < count; ++i) {
      if (parent_[i] == -1) stack.push_back(int(i));
    }
    while (!stack.empty()) {
      const int node = stack.back();
      stack.pop_back();
      reached[node] = true;
      for (int child : model_.nodes[node].children) stack.push_back(child);
    }
    for (std::size_t i = 0; i < count; ++i) {
      if (reached[i]) continue;
      int node = int(i);
      for (std::size_t step = 0; step < count; ++step) node = parent_[node];
      fail(elementName("nodes", std::size_t(node)), "is part of a cycle in the node hierarchy");
    }
  }

  void checkTransform(const tinygltf::Node& node, const std::string& element) const {
    const auto check = [&](const std::vector<double>& values, std::size_t size, const char* name) {
      if (!values.empty() && values.size() != size) {
        fail(element, std::string(name) + " has " + std::to_string(values.size()) +
                          " numbers, expected " + std::to_string(size));
      }
      if (!allFinite(values)) fail(element, std::string(name) + " is not finite");
    };
    check(node.matrix, 16, "matrix");
    check(node.translation, 3, "translation");
    check(node.rotation, 4, "rotation");
    check(node.scale, 3, "scale");
    if (!node.rotation.empty()) {
      const auto& q = node.rotation;
      if (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3] < 1e-12) {
        fail(element, "rotation is a zero quaternion");
      }
    }
  }

  void checkSkins() const {
    for (std::size_t i = 0; i < model_.skins.size(); ++i) {
      const tinygltf::Skin& skin = model_.skins[i];
      const std::string element = elementName("skins", i);
      if (skin.joints.empty()) fail(element, "has no joints");
      for (int joint : skin.joints)
        checkRef(joint, model_.nodes.size(), element, "joint", "nodes", false);
      checkRef(skin.skeleton, model_.nodes.size(), element, "skeleton", "nodes");
      if (skin.inverseBindMatrices == -1) continue;
      checkRef(skin.inverseBindMatrices, model_.accessors.size(), element,
               "inverseBindMatrices accessor", "accessors");
      const Accessor& matrices = model_.accessors[skin.inverseBindMatrices];
      if (matrices.type != TINYGLTF_TYPE_MAT4 || matrices.componentType != kFloat ||
          matrices.normalized) {
        fail(element, "inverseBindMatrices accessor " + std::to_string(skin.inverseBindMatrices) +
                          " is " + typeName(matrices.type) + " of " +
                          componentName(matrices.componentType) + ", expected MAT4 of float");
      }
      if (matrices.count < skin.joints.size()) {
        fail(element, "inverseBindMatrices has " + std::to_string(matrices.count) +
                          " matrices for " + std::to_string(skin.joints.size()) + " joints");
      }
    }
  }

  void checkScenes() const {
    for (std::size_t s = 0; s < model_.scenes.size(); ++s) {
      const std::string element = elementName("scenes", s);
      std::set<int> seen;
      for (int node : model_.scenes[s].nodes) {
        checkRef(node, model_.nodes.size(), element, "node", "nodes", false);
        if (parent_[node] != -1) {
          fail(element, "node " + std::to_string(node) + " is not a root (child of node " +
                            std::to_string(parent_[node]) + ")");
        }
        if (!seen.insert(node).second)
          fail(element, "lists node " + std::to_string(node) + " twice");
      }
    }
    checkRef(model_.defaultScene, model_.scenes.size(), "", "scene", "scenes");
  }

  std::vector<int> parent_;  // filled by checkNodes(): -1 for a root
};

// Counts what the conversion will allocate for the drawn scene, before it allocates anything.
class DrawBudgetChecker : public ModelChecker {
 public:
  using ModelChecker::ModelChecker;

  void run() const {
    std::uint64_t vertices = 0, indices = 0;
    std::vector<int> stack = drawnRoots(model_);
    while (!stack.empty()) {
      const tinygltf::Node& node = model_.nodes[stack.back()];
      stack.pop_back();
      stack.insert(stack.end(), node.children.begin(), node.children.end());
      if (node.mesh == -1) continue;
      for (const tinygltf::Primitive& primitive : model_.meshes[node.mesh].primitives) {
        if (!isTriangles(primitive.mode)) continue;
        const std::uint64_t vertex_count =
            model_.accessors[primitive.attributes.at("POSITION")].count;
        const std::uint64_t n =
            primitive.indices == -1 ? vertex_count : model_.accessors[primitive.indices].count;
        const std::uint64_t triangles =
            primitive.mode == TINYGLTF_MODE_TRIANGLES ? n / 3 : (n >= 3 ? n - 2 : 0);
        // Flat shading gives each triangle its own vertices; otherwise only used ones are kept.
        const bool flat = primitive.attributes.count("NORMAL") == 0;
        vertices += flat ? 3 * triangles : std::min(vertex_count, 3 * triangles);
        indices += 3 * triangles;
        if (vertices > kMaxVertices || indices > kMaxIndices) {
          fail("", "the scene needs more than " + std::to_string(kMaxVertices) + " vertices or " +
                       std::to_string(kMaxIndices) + " indices");
        }
      }
    }
  }
};

// Sizes what the conversion will decode, before it decodes anything, as loadGltf reads it: vertex
// attributes once per accessor, indices once per primitive, inverse bind matrices once per skin.
class ReadBudgetChecker : public ModelChecker {
 public:
  using ModelChecker::ModelChecker;

  void run() const {
    std::set<int> attributes, skins;
    std::set<std::pair<int, std::size_t>> primitives;  // (mesh, primitive)
    std::uint64_t bytes = 0;
    std::vector<int> stack = drawnRoots(model_);
    while (!stack.empty()) {
      const tinygltf::Node& node = model_.nodes[stack.back()];
      stack.pop_back();
      stack.insert(stack.end(), node.children.begin(), node.children.end());
      if (node.mesh == -1) continue;
      if (node.skin != -1 && skins.insert(node.skin).second &&
          model_.skins[node.skin].inverseBindMatrices != -1) {
        bytes += decodedBytes(model_.skins[node.skin].inverseBindMatrices);
      }
      const std::vector<tinygltf::Primitive>& mesh = model_.meshes[node.mesh].primitives;
      for (std::size_t p = 0; p < mesh.size(); ++p) {
        const tinygltf::Primitive& primitive = mesh[p];
        if (!isTriangles(primitive.mode) || !primitives.emplace(node.mesh, p).second) continue;
        for (const char* semantic : {"POSITION", "NORMAL", "TEXCOORD_0"}) {
          const auto found = primitive.attributes.find(semantic);
          if (found != primitive.attributes.end() && attributes.insert(found->second).second) {
            bytes += decodedBytes(found->second);
          }
        }
        if (primitive.indices != -1) bytes += decodedBytes(primitive.indices);
      }
    }
    // Each term is below 2^32 (counts are bounded), and there are fewer terms than file bytes.
    if (bytes > kMaxDecodedAccessorBytes) {
      const auto mib = [](std::uint64_t n) { return std::to_string((n + (1 << 20) - 1) >> 20); };
      fail("", "the accessors the scene reads decode to " + mib(bytes) +
                   " MiB, more than the limit of " + mib(kMaxDecodedAccessorBytes) + " MiB");
    }
  }

 private:
  // One 4-byte float or index per component.
  std::uint64_t decodedBytes(int accessor) const {
    const Accessor& a = model_.accessors[accessor];
    return a.count * std::uint64_t(tinygltf::GetNumComponentsInType(std::uint32_t(a.type))) * 4;
  }
};

}  // namespace

void checkNodeGraph(const Model& model, const std::string& path) {
  NodeGraphValidator(model, path).run();
}

void checkDrawBudget(const Model& model, const std::string& path) {
  DrawBudgetChecker(model, path).run();
}

void checkReadBudget(const Model& model, const std::string& path) {
  ReadBudgetChecker(model, path).run();
}

std::vector<int> drawnRoots(const Model& model) {
  if (model.defaultScene >= 0) return model.scenes[model.defaultScene].nodes;
  if (!model.scenes.empty()) return model.scenes[0].nodes;
  std::vector<bool> is_child(model.nodes.size(), false);
  for (const tinygltf::Node& node : model.nodes) {
    for (int child : node.children) is_child[child] = true;
  }
  std::vector<int> roots;
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    if (!is_child[i]) roots.push_back(int(i));
  }
  return roots;
}

}  // namespace phong::gltf
