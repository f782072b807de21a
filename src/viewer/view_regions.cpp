#include "viewer/view_regions.h"

#include <algorithm>

#include "text/code_view.h"
#include "viewer/viewer_state.h"

namespace phong {

bool gridShown(const ViewerState& state) { return state.show_grid && !state.grid.empty(); }

bool codeShown(const ViewerState& state) {
  return state.show_code && state.lesson &&
         !state.lesson->slides.at(std::size_t(state.step)).code.empty();
}

Slide viewSlide(const ViewerState& state, PixelSize area) {
  Slide slide;
  slide.scene = state.scene;
  slide.scene.render.width = std::max(area.width, 1);
  slide.scene.render.height = std::max(area.height, 1);
  if (codeShown(state)) {
    slide.code = state.lesson->slides.at(std::size_t(state.step)).code;
    slide.code_width = codeColumnWidth(slide.scene.render.width);
    slide.scene.render.width = std::max(slide.scene.render.width - slide.code_width, 1);
  }
  if (gridShown(state)) {
    // The variants follow the scene as it is edited: each is the scene with its changes.
    for (const Scene& variant : variantScenesOf(state)) {
      // Tiles of one slide; a variant keeps its own background and encoding.
      slide.variants.push_back(variant);
      slide.variants.back().render.width = slide.scene.render.width;
      slide.variants.back().render.height = slide.scene.render.height;
    }
    for (const SceneVariant& variant : state.grid.variants) {
      slide.variant_labels.push_back(variant.label);
    }
    slide.difference = state.grid.difference;
  } else if (state.split) {
    slide.split_right = splitRightScene(state);
    slide.split_right->render = slide.scene.render;  // the halves of one image, as render's
    slide.left_label = splitLeftLabel(state);
    slide.right_label = splitRightLabel(state);
    slide.split_divider = state.split_divider;
  }
  if (state.lesson) {
    const LessonStep& step = state.lesson->lesson.steps.at(std::size_t(state.step));
    slide.title = step.title;
    slide.caption = step.caption;
  }
  return slide;
}

std::optional<MapLegend> viewLegend(const ViewerState& state, int difference_largest) {
  if (state.map) return mapLegend(*state.map);
  if (state.split && state.split_difference && !gridShown(state)) {
    return MapLegend{"|" + splitLeftLabel(state) + " − " + splitRightLabel(state) + "|",
                     viridisSteps(64), "0", std::to_string(difference_largest) + "/255"};
  }
  return std::nullopt;
}

PixelSize frameSize(const ViewerState& state, PixelSize area) {
  if (area.empty()) return area;
  if (!state.lesson) return area;  // no code, no caption: the whole area
  const Slide slide = viewSlide(state, area);
  return {slide.scene.render.width, gridHeight(slide)};
}

std::vector<ViewRegion> viewRegions(const ViewerState& state, PixelSize area) {
  return slideTiles(viewSlide(state, area));
}

int regionAt(const std::vector<ViewRegion>& regions, int x, int y) {
  for (std::size_t i = 0; i < regions.size(); ++i) {
    if (regions[i].shown.contains(x, y)) return int(i);
  }
  return -1;
}

}  // namespace phong
