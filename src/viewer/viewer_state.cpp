#include "viewer/viewer_state.h"

#include "viewer/scene_edit.h"

namespace phong {
namespace {

const LessonSlide* currentSlide(const ViewerState& state) {
  if (!state.lesson || state.step < 0 || state.step >= int(state.lesson->slides.size())) {
    return nullptr;
  }
  return &state.lesson->slides[std::size_t(state.step)];
}

// A step compared with another step (not with another lighting model of itself).
bool comparesSteps(const ViewerState& state) {
  const LessonSlide* slide = currentSlide(state);
  if (slide == nullptr || !slide->compare) return false;
  const auto& compare = state.lesson->lesson.steps[std::size_t(state.step)].compare;
  return compare && !compare->lighting_model;
}

LightingModel otherModel(LightingModel model) {
  return model == LightingModel::Corrected ? LightingModel::ReportExact : LightingModel::Corrected;
}

}  // namespace

Scene splitRightScene(const ViewerState& state) {
  if (comparesSteps(state)) return *currentSlide(state)->compare;
  Scene right = state.scene;  // live: the edits of the left side show on both
  right.lighting_model = otherModel(state.scene.lighting_model);
  return right;
}

std::string splitLeftLabel(const ViewerState& state) {
  return comparesSteps(state) ? currentSlide(state)->label : toString(state.scene.lighting_model);
}

std::string splitRightLabel(const ViewerState& state) {
  return comparesSteps(state) ? currentSlide(state)->compare_label
                              : toString(otherModel(state.scene.lighting_model));
}

std::string goToStep(ViewerState& state, int step) {
  if (!state.lesson) return "not a lesson: open a lesson file to step through it";
  const int count = int(state.lesson->slides.size());
  if (step < 0 || step >= count) {
    return step < 0 ? "the first step" : "the last step (" + std::to_string(count) + ")";
  }
  state.step = step;
  const LessonSlide& slide = state.lesson->slides[std::size_t(step)];
  state.scene = slide.scene;
  state.home_camera = slide.scene.camera;
  state.split = slide.compare.has_value();
  state.split_divider = 0.5f;
  state.unsaved_changes = false;
  state.selected_light = 0;
  for (std::size_t i = 0; i < slide.scene.lights.size(); ++i) {
    if (slide.scene.lights[i].enabled) {
      state.selected_light = int(i);  // the first light the step shows
      break;
    }
  }
  clampSelection(state);
  return "step " + std::to_string(step + 1) + " / " + std::to_string(count) + ": " +
         state.lesson->lesson.steps[std::size_t(step)].title;
}

}  // namespace phong
