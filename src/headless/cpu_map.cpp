#include "headless/cpu_map.h"

#include "headless/headless_renderer.h"

namespace phong {

ImageRGBA8 renderMap(HeadlessRenderer& renderer, const Scene& scene, const MapSpec& spec) {
  const int width = scene.render.width, height = scene.render.height;
  const std::vector<std::optional<SurfaceSample>> samples = renderer.probeSurfaces(scene);
  const glm::mat4 view = scene.camera.view();
  ImageRGBA8 image;
  image.width = width;
  image.height = height;
  image.pixels.resize(std::size_t(width) * std::size_t(height) * 4);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const glm::vec3 colour = samples[i] ? mapColour(spec, explainShade(scene, view, *samples[i]))
                                        : scene.render.background;
    const std::array<int, 3> eight_bit = eightBitColour(colour);
    for (int c = 0; c < 3; ++c) image.pixels[i * 4 + std::size_t(c)] = std::uint8_t(eight_bit[c]);
    image.pixels[i * 4 + 3] = 255;
  }
  return image;
}

}  // namespace phong
