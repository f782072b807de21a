// Procedural textures for the default models. Each one is built so that a texturing error shows:
// distinct colours per quadrant or per longitude, and digits that read backwards or upside down
// when U or V is flipped.
#pragma once

#include <cstdint>
#include <vector>

namespace phong::make_assets {

// 8-bit RGBA, rows top to bottom: row 0 is v = 0 in glTF's convention.
struct Rgba8Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 4
};

Rgba8Image makeCubeColorTexture();     // 4×4 numbered checker, quadrant colours, a large "F"
Rgba8Image makeCubeEmissiveTexture();  // black with a glowing frame inset from the face edges
Rgba8Image makeSphereColorTexture();   // 16 longitude × 8 latitude cells, hue follows longitude
Rgba8Image makeFloorColorTexture();    // 4×4 tiles with grout and numbered tiles; tiles seamlessly

}  // namespace phong::make_assets
