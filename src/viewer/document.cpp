#include "viewer/document.h"

#include <algorithm>

#include "load/load_input.h"
#include "scene/lesson.h"
#include "scene/scene_json.h"
#include "util/error.h"
#include "util/files.h"
#include "util/paths.h"
#include "viewer/scene_edit.h"
#include "viewer/viewer_state.h"

namespace phong {

Document::Document(const ViewOptions& options, const std::string& opened_path)
    : options_(options),
      opened_path_(opened_path),
      save_path_(phong::savePath(options, opened_path)),
      title_path_(opened_path),
      shown_title_(windowTitle(opened_path, false)),  // the title the window opens with
      shown_path_(opened_path) {}

std::optional<LoadedModels> Document::reload(ViewerState& state, std::string* message) {
  LoadedModels loaded;
  try {
    if (isLessonFile(opened_path_)) {
      std::shared_ptr<const ViewerLesson> lesson =
          loadViewerLesson(opened_path_, options_.load, loaded.lesson_models);
      const int step = std::min(state.step, int(lesson->slides.size()) - 1);
      state.lesson = std::move(lesson);
      goToStep(state, step);
    } else {
      LoadedInput input = loadInput(opened_path_, options_.load);
      loaded.model = std::move(input.model);
      loaded.mesh_path = input.scene.mesh_path;
      state.lesson.reset();
      state.split = false;
      state.grid = state.command_line_grid;
      state.show_grid = !state.grid.empty();
      state.scene = std::move(input.scene);
      state.home_camera = state.scene.camera;
      selectLightInView(state, 16.0f / 9.0f);
      state.history.reset(state.scene);
      markSaved(state);
    }
    title_path_ = opened_path_;
    *message = "read " + opened_path_ + " from disk";
    return loaded;
  } catch (const Error& error) {
    // The file as it is now is broken: the scene shown stays, and so do its edits.
    *message = std::string("not opened: ") + error.what();
    return std::nullopt;
  }
}

std::optional<LoadedModels> Document::open(const std::string& path, ViewerState& state,
                                           std::string* message) {
  // Unsaved edits are not dropped silently: the first request says so, the same one again opens.
  if (state.unsaved_changes && open_asked_ != path) {
    open_asked_ = path;
    *message = "unsaved changes: open " + path + " again to drop them, or Ctrl+S first";
    return std::nullopt;
  }
  open_asked_.clear();
  const std::string previous = opened_path_;
  const int previous_step = state.step;
  opened_path_ = path;
  state.step = 0;  // another lesson opens on its first step (a reload keeps the step)
  std::optional<LoadedModels> loaded = reload(state, message);
  if (!loaded) {
    opened_path_ = previous;  // the file does not open: the one shown stays the opened one
    state.step = previous_step;
    return std::nullopt;
  }
  save_path_ = options_.save_to.empty() ? defaultSavePath(path) : options_.save_to;
  return loaded;
}

std::string Document::save(ViewerState& state) {
  Scene saved = state.scene;
  saved.mesh = meshPathForSavedScene(saved.mesh_path, save_path_);
  try {
    validateScene(saved, save_path_);
    // Saving a scene over the scene file it was opened from (--save-to naming it) is the one
    // replacement of an input the writer allows; a model, a lesson or a texture stays refused.
    if (fileExtensionLower(opened_path_) == ".json" && !isLessonFile(opened_path_) &&
        sameFile(save_path_, opened_path_)) {
      allowReplacingInput(save_path_);
    }
    saveScene(saved, save_path_);
    markSaved(state);
    // The window now shows the file that holds the scene as it is: the one just written.
    title_path_ = save_path_;
    return "scene saved to " + save_path_;
  } catch (const Error& error) {
    return std::string("not saved: ") + error.what();
  }
}

std::optional<std::string> Document::newTitle(const ViewerState& state) {
  // Asked every frame: the title is made again (a path made normal) only when what it names
  // changed.
  if (title_path_ == shown_path_ && state.unsaved_changes == shown_unsaved_) return std::nullopt;
  shown_path_ = title_path_;
  shown_unsaved_ = state.unsaved_changes;
  std::string title = windowTitle(title_path_, state.unsaved_changes);
  if (title == shown_title_) return std::nullopt;
  shown_title_ = title;
  return title;
}

std::string Document::nextScreenshotPath() {
  return options_.screenshot_to.empty() ? nextNumberedPath(".", "phong-demo", &screenshot_number_)
                                        : options_.screenshot_to;
}

std::string Document::nextWindowScreenshotPath() {
  return options_.window_screenshot_to.empty()
             ? nextNumberedPath(".", "phong-demo-window", &window_screenshot_number_)
             : options_.window_screenshot_to;
}

}  // namespace phong
