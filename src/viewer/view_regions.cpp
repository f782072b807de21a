#include "viewer/view_regions.h"

#include <algorithm>

#include "viewer/viewer_state.h"

namespace phong {

bool gridShown(const ViewerState& state) { return state.show_grid && !state.grid.empty(); }

bool codeShown(const ViewerState& state) {
  return state.show_code && state.lesson &&
         !state.lesson->slides.at(std::size_t(state.step)).code.empty();
}

Slide viewSlide(const ViewerState& state, PixelSize size) {
  Slide slide;
  slide.scene = state.scene;
  slide.scene.render.width = std::max(size.width, 1);
  slide.scene.render.height = std::max(size.height, 1);
  if (gridShown(state)) {
    // The variants follow the scene as it is edited: each is the scene with its changes.
    for (const Scene& variant : variantScenesOf(state)) {
      slide.variants.push_back(variant);
      slide.variants.back().render = slide.scene.render;
    }
    for (const SceneVariant& variant : state.grid.variants) {
      slide.variant_labels.push_back(variant.label);
    }
    slide.difference = state.grid.difference;
  } else if (state.split) {
    slide.split_right = splitRightScene(state);
    slide.split_right->render = slide.scene.render;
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

std::vector<ViewRegion> viewRegions(const ViewerState& state, PixelSize size) {
  return slideTiles(viewSlide(state, size));
}

int regionAt(const std::vector<ViewRegion>& regions, int x, int y) {
  for (std::size_t i = 0; i < regions.size(); ++i) {
    if (regions[i].shown.contains(x, y)) return int(i);
  }
  return -1;
}

}  // namespace phong
