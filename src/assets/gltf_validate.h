// Private to the glTF loader: everything that stands between a file on disk and the conversion.
// tinygltf 2.7 parses, but checks neither accessor bounds, index ranges nor image buffer views, so
// nothing it produces is used before these functions have accepted it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <tiny_gltf.h>

#include "assets/model_data.h"

namespace phong::gltf {

// Beyond these a model is refused rather than half-loaded: the renderer's indices are 32-bit, and
// memory runs out long before a larger model could be drawn at an interactive rate.
constexpr std::uint64_t kMaxVertices = 50'000'000;
constexpr std::uint64_t kMaxIndices = 50'000'000;
// tinygltf takes the document's length as an unsigned int.
constexpr std::uint64_t kMaxFileBytes = std::uint64_t(1) << 31;
// A single image may be kMaxImageEdge² RGBA8 (1 GiB); a model may not hold many of them.
constexpr std::uint64_t kMaxDecodedImageBytes = std::uint64_t(2) << 30;

// --- before tinygltf parses (gltf_images.cpp) -------------------------------------------------

struct GlbLayout {
  std::size_t json_offset = 0;
  std::size_t json_size = 0;
  std::size_t glb_size = 0;  // the header's length: what tinygltf may read
};

// tinygltf's own GLB check lets a BIN chunk end 8 bytes past the data it was given.
GlbLayout checkGlbContainer(const std::vector<std::uint8_t>& file, const std::string& path);

// What tinygltf acts on while it parses: asset.version, extensionsRequired, and the URIs of
// buffers and images, which it opens itself.
void checkDocument(std::string_view json, const std::string& path);

// Shared with tinygltf's callbacks through their user-data pointer, for one loadGltf() call.
struct LoadContext {
  std::string folder;                      // absolute and normal: external files must lie inside
  const tinygltf::Model* model = nullptr;  // being parsed: buffers and views precede images
  std::string refused;                     // why the file-system callbacks refused a path
  std::uint64_t decoded_image_bytes = 0;
};

// File access confined to context.folder; a refusal is recorded in context.refused.
tinygltf::FsCallbacks confinedFileSystem(LoadContext& context);

// tinygltf::LoadImageDataFunction; user_data is the LoadContext. Decodes to RGBA8.
bool loadImage(tinygltf::Image* image, int image_index, std::string* err, std::string* warn,
               int requested_width, int requested_height, const unsigned char* bytes, int size,
               void* user_data);

// --- after tinygltf has parsed (gltf_validate.cpp) --------------------------------------------

// Throws phong::Error(path, "<element>: <what is wrong>") on the first problem found.
void validateModel(const tinygltf::Model& model, const std::string& path);

// The nodes loadGltf draws: the default scene's, else scene 0's, else every root node.
std::vector<int> drawnRoots(const tinygltf::Model& model);

// Bytes one element of the accessor occupies, with the column padding of small matrices.
std::uint64_t elementSize(const tinygltf::Accessor& accessor);

// The data-dependent checks, made when the converter has read an accessor.
void checkFinite(const std::vector<float>& values, int accessor, const std::string& path);
void checkIndexValues(const std::vector<std::uint32_t>& indices, std::size_t vertex_count,
                      const std::string& primitive, const std::string& path);

// --- conversion of materials and textures (gltf_images.cpp) ----------------------------------

// Appends every material of the validated model, and the textures they use (image pixels are
// moved out of `model`).
void convertMaterials(tinygltf::Model& model, ModelData& out);

// "meshes[2].primitives[0]"
std::string primitiveName(int mesh, int primitive);

// 'text' (in quotes unless told otherwise), shortened and without control characters: messages
// stay one line whatever the file holds.
std::string printable(std::string_view text, bool quoted = true);

}  // namespace phong::gltf
