// The limits on what phong-demo reads that hold across file kinds, checked before the work they
// bound: one JSON depth for every JSON document (scenes, lessons, --set values, the mistake
// catalogue, glTF), and the pixel budgets of decoded images, judged from the image's header
// before a pixel is decoded. docs/scene-format.md and the README list them; errors name them.
#pragma once

#include <cstdint>

namespace phong {

// Objects and arrays nested deeper than this are refused as they open. Scenes and lessons are a
// few levels deep, glTF a dozen; nlohmann's serializer and tinygltf 2.7's conversion recurse,
// so an unbounded depth would end the process (a stack overflow) rather than give an error.
constexpr int kMaxJsonDepth = 64;

// Arrays of the project's own JSON (scenes, lessons, --set values, the catalogue) hold a few
// lights, steps or mistakes; a longer one is refused as it is read (glTF's are bounded by their
// own counts, src/gltf/gltf_limits.h).
constexpr int kMaxJsonArrayItems = 4096;

// One texture of a model: 8192 × 8192 pixels (256 MiB as RGBA8, a third more with its mipmaps).
constexpr std::uint64_t kMaxTexturePixels = std::uint64_t(8192) * 8192;
// All the textures of one model together: 1 GiB decoded as RGBA8.
constexpr std::uint64_t kMaxModelTexturePixels = std::uint64_t(256) << 20;

// A sequence's video is made in memory before it is written (all or nothing): a GIF holds
// about a byte a pixel, an H.264 MP4 far less. Frames × width × height, checked before the first
// frame is drawn.
constexpr std::uint64_t kMaxGifPixels = std::uint64_t(2) << 30;   // 800×600: 4 473 frames
constexpr std::uint64_t kMaxMp4Pixels = std::uint64_t(16) << 30;  // 1080p: 8 283 frames

}  // namespace phong
