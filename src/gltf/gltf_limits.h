// Private to the glTF loader: the sizes beyond which a model is refused.
#pragma once

#include <cstdint>

#include "util/limits.h"

namespace phong::gltf {

// Beyond these a model is refused rather than half-loaded: the renderer's indices are 32-bit, and
// memory runs out long before a larger model could be drawn at an interactive rate.
constexpr std::uint64_t kMaxVertices = 50'000'000;
constexpr std::uint64_t kMaxIndices = 50'000'000;
// tinygltf takes the document's length as an unsigned int.
constexpr std::uint64_t kMaxFileBytes = std::uint64_t(1) << 31;
// What the accessors the drawn scene reads may decode to (4 bytes per component), each read
// counted once however many primitives or nodes share it: an accessor without a bufferView costs
// nothing in the file, so the draw budget, which counts only the vertices used, cannot bound it.
constexpr std::uint64_t kMaxDecodedAccessorBytes = std::uint64_t(1) << 30;
// JSON depth and texture pixels: util/limits.h, as for every file the project reads. (tinygltf
// 2.7 converts JSON values recursively: 30 000 nested arrays overflow the stack.)
using phong::kMaxJsonDepth;
using phong::kMaxModelTexturePixels;
using phong::kMaxTexturePixels;

}  // namespace phong::gltf
