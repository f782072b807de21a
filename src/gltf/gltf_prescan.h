// Private to the glTF loader: what stands between a file on disk and tinygltf 2.7, which acts on
// the GLB container, the JSON's nesting, asset.version, extensionsRequired and the URIs of
// buffers and images while it parses. These are checked on the raw bytes first, and the files it
// opens go through callbacks that keep it inside the model's folder.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <tiny_gltf.h>

namespace phong::gltf {

struct GlbLayout {
  std::size_t json_offset = 0;
  std::size_t json_size = 0;
  std::size_t glb_size = 0;  // the header's length: what tinygltf may read
};

// tinygltf's own GLB check lets a BIN chunk end 8 bytes past the data it was given.
GlbLayout checkGlbContainer(const std::vector<std::uint8_t>& file, const std::string& path);

// What tinygltf acts on while it parses: the nesting depth (it recurses once per level),
// asset.version, extensionsRequired, and the URIs of buffers and images, which it opens itself.
void checkDocument(std::string_view json, const std::string& path);

// Shared with tinygltf's callbacks through their user-data pointer, for one loadGltf() call.
struct LoadContext {
  std::string folder;                      // absolute and normal: external files must lie inside
  const tinygltf::Model* model = nullptr;  // being parsed: buffers and views precede images
  std::string refused;                     // why the file-system callbacks refused a path
  std::uint64_t decoded_image_pixels = 0;
};

// File access confined to context.folder; a refusal is recorded in context.refused.
tinygltf::FsCallbacks confinedFileSystem(LoadContext& context);

}  // namespace phong::gltf
