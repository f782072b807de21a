// The pixel-test rig: a flat textured quad built in code, and the CPU reference image of a scene
// lit on it, computed per pixel from the equations (shading/phong_reference.h) — ray through the
// pixel centre, hit on the quad's plane, bilinear texture lookup, shadeReference, round(I·255).
#pragma once

#include <vector>

#include "gltf/model_data.h"
#include "image/image.h"
#include "scene/scene.h"

namespace phong::test {

constexpr float kQuadHalfSize = 4.0f;  // the quad spans [-4, 4]² in its local XY plane, z = 0

// Smooth colour gradients (so 8-bit bilinear weights stay within a count) with clear
// orientation: red grows with u, green with v, blue with a slow wave.
ImageRGBA8 makeGradientTexture(int size);

// One quad facing +Z, uv (0, 0) at the top-left corner (-4, +4), sampled LINEAR, CLAMP_TO_EDGE.
// `emissive_factor` non-zero adds the same texture as an emissive texture.
ModelData makeQuadModel(const glm::vec4& base_color_factor = glm::vec4(1.0f),
                        const glm::vec3& emissive_factor = glm::vec3(0.0f),
                        bool double_sided = false);

struct ReferenceFrame {
  ImageRGBA8 image;
  std::vector<bool> interior;  // the pixel and its 8 neighbours all see the quad
  int interior_count = 0;
};

// The scene as shade() should light the quad, at scene.render.width × height.
ReferenceFrame renderReference(const Scene& scene, const ModelData& quad);

struct PixelAgreement {
  int compared = 0;
  int within = 0;  // every channel within the tolerance
  int worst = 0;   // largest channel difference seen
  int worst_x = -1, worst_y = -1;
  double share() const { return compared ? double(within) / compared : 0.0; }
};

PixelAgreement compareInterior(const ReferenceFrame& reference, const ImageRGBA8& actual,
                               int tolerance);

}  // namespace phong::test
