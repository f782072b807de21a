// Private to the glTF loader: what becomes of images and materials. tinygltf hands each image's
// bytes to loadImage() while it parses; convertMaterials() runs once the model is valid.
#pragma once

#include <string>

#include <tiny_gltf.h>

#include "gltf/model_data.h"

namespace phong::gltf {

// tinygltf::LoadImageDataFunction; user_data is the LoadContext (gltf_prescan.h). Checks the
// bytes tinygltf points it at, and the model's total of decoded pixels, then decodes to RGBA8.
bool loadImage(tinygltf::Image* image, int image_index, std::string* err, std::string* warn,
               int requested_width, int requested_height, const unsigned char* bytes, int size,
               void* user_data);

// Appends every material of the validated model, and the textures they use (image pixels are
// moved out of `model`).
void convertMaterials(tinygltf::Model& model, ModelData& out);

}  // namespace phong::gltf
