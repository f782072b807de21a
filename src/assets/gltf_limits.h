// Private to the glTF loader: the sizes beyond which a model is refused.
#pragma once

#include <cstdint>

namespace phong::gltf {

// Beyond these a model is refused rather than half-loaded: the renderer's indices are 32-bit, and
// memory runs out long before a larger model could be drawn at an interactive rate.
constexpr std::uint64_t kMaxVertices = 50'000'000;
constexpr std::uint64_t kMaxIndices = 50'000'000;
// tinygltf takes the document's length as an unsigned int.
constexpr std::uint64_t kMaxFileBytes = std::uint64_t(1) << 31;
// A single image may be kMaxImageEdge² RGBA8 (1 GiB); a model may not hold many of them.
constexpr std::uint64_t kMaxDecodedImageBytes = std::uint64_t(2) << 30;
// What the accessors the drawn scene reads may decode to (4 bytes per component), each read
// counted once however many primitives or nodes share it: an accessor without a bufferView costs
// nothing in the file, so the draw budget, which counts only the vertices used, cannot bound it.
constexpr std::uint64_t kMaxDecodedAccessorBytes = std::uint64_t(1) << 30;
// tinygltf 2.7 converts JSON values recursively (30 000 nested arrays overflow the stack); glTF's
// own structure is less than a dozen levels deep.
constexpr int kMaxJsonDepth = 64;

}  // namespace phong::gltf
