#include "viewer/viewer_state.h"

#include <cstdio>

#include "util/error.h"
#include "viewer/scene_edit.h"

namespace phong {
namespace {

const Slide* currentSlide(const ViewerState& state) {
  if (!state.lesson || state.step < 0 || state.step >= int(state.lesson->slides.size())) {
    return nullptr;
  }
  return &state.lesson->slides[std::size_t(state.step)];
}

// A step compared with another step (not with another lighting model of itself).
bool comparesSteps(const ViewerState& state) {
  const Slide* slide = currentSlide(state);
  if (slide == nullptr || !slide->split_right) return false;
  const auto& compare = state.lesson->lesson.steps[std::size_t(state.step)].compare;
  return compare && !compare->lighting_model;
}

// What the split sets beside the model: on the phong rung the other code (corrected |
// report-exact); on another rung, which has the corrected code alone, the phong rung.
LightingModel otherModel(LightingModel model) {
  if (model.rung != kCodeAxisRung) return {kCodeAxisRung, Code::Corrected};
  return {kCodeAxisRung, model.code == Code::Report ? Code::Corrected : Code::Report};
}

}  // namespace

std::shared_ptr<const ViewerLesson> loadViewerLesson(const std::string& path,
                                                     const LoadOptions& options,
                                                     std::map<std::string, ModelData>& models) {
  auto lesson = std::make_shared<ViewerLesson>();
  lesson->lesson = loadLesson(path);
  lesson->slides = loadLessonSlides(lesson->lesson, models, options, StepCodeNeed::Optional);
  return lesson;
}

Scene splitRightScene(const ViewerState& state) {
  if (comparesSteps(state)) return *currentSlide(state)->split_right;
  Scene right = state.scene;  // live: the edits of the left side show on both
  right.lighting_model = otherModel(state.scene.lighting_model);
  return right;
}

std::string splitLeftLabel(const ViewerState& state) {
  const LightingModel model = state.scene.lighting_model;
  return comparesSteps(state) ? currentSlide(state)->left_label
                              : comparisonLabel(model, otherModel(model));
}

std::string splitRightLabel(const ViewerState& state) {
  const LightingModel model = state.scene.lighting_model;
  return comparesSteps(state) ? currentSlide(state)->right_label
                              : comparisonLabel(otherModel(model), model);
}

std::vector<MapSpec> viewerMaps(const ViewerState& state) {
  std::vector<std::string> names;
  const int k = state.selected_light;
  if (k >= 0 && k < int(state.scene.lights.size())) {
    const std::string light = std::to_string(k);
    names = {"n_dot_l:" + light, "attenuation:" + light};
    if (state.scene.lights[std::size_t(k)].type == LightType::Spot)
      names.push_back("spot:" + light);
    names.insert(names.end(), {"r_dot_v:" + light, "light:" + light});
  }
  names.insert(names.end(), {"term:diffuse", "term:specular", "normals"});
  std::vector<MapSpec> maps;
  for (const std::string& name : names) maps.push_back(parseMapSpec(name));
  return maps;
}

std::string cycleMap(ViewerState& state) {
  const std::vector<MapSpec> maps = viewerMaps(state);
  std::size_t next = 0;
  if (state.map) {
    next = maps.size();  // a map no longer in the list (another light selected): off
    for (std::size_t i = 0; i < maps.size(); ++i) {
      if (maps[i].text == state.map->text) next = i + 1;
    }
  }
  if (next >= maps.size()) {
    state.map.reset();
    return "false-colour map off";
  }
  state.map = maps[next];
  return "false-colour map: " + mapTitle(*state.map) + " (F: next)";
}

std::string goToStep(ViewerState& state, int step) {
  if (!state.lesson) return "not a lesson: open a lesson file to step through it";
  const int count = int(state.lesson->slides.size());
  if (step < 0 || step >= count) {
    return step < 0 ? "the first step" : "the last step (" + std::to_string(count) + ")";
  }
  state.step = step;
  const Slide& slide = state.lesson->slides[std::size_t(step)];
  state.scene = slide.scene;
  state.home_camera = slide.scene.camera;
  const VariantGrid& grid = state.lesson->lesson.steps[std::size_t(step)].grid;
  state.grid = grid.empty() ? state.command_line_grid : grid;
  state.show_grid = !state.grid.empty();
  state.split = slide.split_right.has_value() && !state.show_grid;
  state.split_divider = 0.5f;
  markSaved(state);
  state.history.reset(slide.scene);
  selectLightInView(state, 16.0f / 9.0f);  // the first light the step shows, in view if one is
  return "step " + std::to_string(step + 1) + " / " + std::to_string(count) + ": " +
         state.lesson->lesson.steps[std::size_t(step)].title;
}

void markSaved(ViewerState& state) {
  state.saved_scene = state.scene;
  state.unsaved_changes = false;
  state.quit_asked = false;
}

void recheckUnsaved(ViewerState& state) {
  state.unsaved_changes = state.scene != state.saved_scene;
  if (!state.unsaved_changes) state.quit_asked = false;
}

const std::vector<Scene>& variantScenesOf(const ViewerState& state) {
  auto& cache = state.variant_cache;
  if (cache.variants != state.grid.variants || cache.base != state.scene) {
    cache.variants = state.grid.variants;
    cache.base = state.scene;
    cache.scenes.clear();
    for (const SceneVariant& variant : state.grid.variants) {
      try {
        cache.scenes.push_back(variantScene(state.scene, variant, "the grid"));
      } catch (const Error&) {
        cache.scenes.push_back(state.scene);
      }
    }
  }
  return cache.scenes;
}

}  // namespace phong
