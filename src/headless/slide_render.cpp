#include "headless/slide_render.h"

#include "headless/cpu_map.h"
#include "headless/headless_renderer.h"

namespace phong {

ImageRGBA8 renderSlide(HeadlessRenderer& renderer, const Slide& slide, const MapSpec* map,
                       bool legend) {
  const TileDrawer draw = [&](const Scene& scene) {
    return map != nullptr ? renderMap(renderer, scene, *map) : renderer.render(scene);
  };
  const std::optional<MapLegend> described =
      map != nullptr && legend ? std::optional<MapLegend>(mapLegend(*map)) : std::nullopt;
  return composeSlide(slide, draw, described);
}

}  // namespace phong
