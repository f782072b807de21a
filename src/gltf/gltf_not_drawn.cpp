#include "gltf/gltf_not_drawn.h"

#include <algorithm>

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

}  // namespace

void sayWhatIsNotDrawn(const tinygltf::Model& model, std::vector<std::string>& warnings) {
  sayAttributes(model, warnings);
  sayMaterials(model, warnings);
}

}  // namespace phong::gltf
