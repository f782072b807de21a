#include "gltf/gltf_not_drawn.h"

#include <algorithm>

#include "gltf/gltf_element_names.h"

namespace phong::gltf {
namespace {

bool declared(const tinygltf::Model& model, const std::string& extension) {
  return std::find(model.extensionsUsed.begin(), model.extensionsUsed.end(), extension) !=
         model.extensionsUsed.end();
}

// A texture reference's KHR_texture_transform when the file does not declare the extension
// (a declared one is said with the other extensions: "extension ... is ignored").
void sayUndeclaredTransform(const tinygltf::Model& model, const tinygltf::ExtensionMap& extensions,
                            const std::string& element, std::vector<std::string>& warnings) {
  if (extensions.count("KHR_texture_transform") == 0 || declared(model, "KHR_texture_transform")) {
    return;
  }
  warnings.push_back(element +
                     ".extensions.KHR_texture_transform: not in extensionsUsed, so not applied: "
                     "the texture is drawn untransformed");
}

void sayMaterials(const tinygltf::Model& model, std::vector<std::string>& warnings) {
  for (std::size_t i = 0; i < model.materials.size(); ++i) {
    const tinygltf::Material& material = model.materials[i];
    const std::string element = "materials[" + std::to_string(i) + "]";
    const tinygltf::PbrMetallicRoughness& pbr = material.pbrMetallicRoughness;
    sayUndeclaredTransform(model, pbr.baseColorTexture.extensions,
                           element + ".pbrMetallicRoughness.baseColorTexture", warnings);
    sayUndeclaredTransform(model, material.emissiveTexture.extensions, element + ".emissiveTexture",
                           warnings);
    if (pbr.metallicRoughnessTexture.index >= 0) {
      warnings.push_back(element +
                         ".pbrMetallicRoughness.metallicRoughnessTexture: not drawn (the Phong "
                         "model has no metalness or roughness: Ks and the shininess α are the "
                         "scene's)");
    }
    if (material.normalTexture.index >= 0) {
      warnings.push_back(element +
                         ".normalTexture: not drawn (no normal mapping: N is the "
                         "interpolated vertex normal)");
    }
    if (material.occlusionTexture.index >= 0) {
      warnings.push_back(element +
                         ".occlusionTexture: not drawn (the ambient term Ia·Ka is not "
                         "occluded)");
    }
  }
}

void sayAttributes(const tinygltf::Model& model, std::vector<std::string>& warnings) {
  for (std::size_t m = 0; m < model.meshes.size(); ++m) {
    const auto& primitives = model.meshes[m].primitives;
    for (std::size_t p = 0; p < primitives.size(); ++p) {
      const std::string element =
          "meshes[" + std::to_string(m) + "].primitives[" + std::to_string(p) + "].attributes.";
      for (const auto& [semantic, accessor] : primitives[p].attributes) {
        (void)accessor;
        if (semantic.rfind("COLOR_", 0) == 0) {
          warnings.push_back(element + semantic +
                             ": vertex colours are not drawn (Kd is the material's base colour "
                             "and texture, as the course's shade() takes it)");
        } else if (semantic.rfind("TEXCOORD_", 0) == 0 && semantic != "TEXCOORD_0") {
          warnings.push_back(element + semantic +
                             ": not drawn (textures are sampled at TEXCOORD_0 only)");
        }
      }
    }
  }
}

// Morph targets, animations and the scenes other than the drawn one: the file's motion and its
// other views, each named.
void sayMotionAndScenes(const tinygltf::Model& model, std::vector<std::string>& warnings) {
  for (std::size_t m = 0; m < model.meshes.size(); ++m) {
    const auto& primitives = model.meshes[m].primitives;
    for (std::size_t p = 0; p < primitives.size(); ++p) {
      if (primitives[p].targets.empty()) continue;
      warnings.push_back(primitiveName(int(m), int(p)) +
                         ".targets: morph targets not applied (the base geometry is drawn)");
    }
  }
  for (std::size_t i = 0; i < model.animations.size(); ++i) {
    warnings.push_back(elementName("animations", i) + ": not played (the rest pose is drawn)");
  }
  if (model.scenes.empty()) return;  // then every root is drawn
  const std::size_t drawn = model.defaultScene >= 0 ? std::size_t(model.defaultScene) : 0;
  for (std::size_t i = 0; i < model.scenes.size(); ++i) {
    if (i == drawn) continue;
    warnings.push_back(elementName("scenes", i) +
                       ": not drawn (one scene is drawn: " + elementName("scenes", drawn) +
                       (model.defaultScene >= 0 ? ", the file's \"scene\")" : ")"));
  }
  // A mesh on a node that no scene holds.
  std::vector<bool> in_a_scene(model.nodes.size(), false);
  for (const tinygltf::Scene& scene : model.scenes) {
    std::vector<int> stack = scene.nodes;
    while (!stack.empty()) {
      const int node = stack.back();
      stack.pop_back();
      in_a_scene[std::size_t(node)] = true;
      stack.insert(stack.end(), model.nodes[node].children.begin(),
                   model.nodes[node].children.end());
    }
  }
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    if (in_a_scene[i] || model.nodes[i].mesh < 0) continue;
    warnings.push_back(elementName("nodes", i) + ": its mesh " +
                       std::to_string(model.nodes[i].mesh) +
                       " is not drawn (the node is in no scene)");
  }
}

}  // namespace

void sayWhatIsNotDrawn(const tinygltf::Model& model, std::vector<std::string>& warnings) {
  sayAttributes(model, warnings);
  sayMaterials(model, warnings);
  sayMotionAndScenes(model, warnings);
}

}  // namespace phong::gltf
