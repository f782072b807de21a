// The viewer's document: the file it opened (a scene, a model or a lesson), where Ctrl+S writes
// the scene, the window's title, and the numbered screenshot files. Opening and reloading read
// the file into the ViewerState and hand back the models to draw it with; saving writes the
// scene. Each returns what it has to say; the app shows it.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "gltf/model_data.h"
#include "viewer/viewer_options.h"

namespace phong {

struct ViewerState;

// What a file read brings to draw with: a lesson's every model by mesh path, or a scene's one.
struct LoadedModels {
  std::map<std::string, ModelData> lesson_models;  // a lesson; empty otherwise
  std::optional<ModelData> model;                  // a scene or a model file
  std::string mesh_path;                           // the one model's
};

class Document {
 public:
  Document(const ViewOptions& options, const std::string& opened_path);

  const std::string& openedPath() const { return opened_path_; }
  const std::string& savePath() const { return save_path_; }

  // The opened file read again into `state` (a lesson keeps its step); nothing when it does not
  // load, and the state is left as it was. `message` says which.
  std::optional<LoadedModels> reload(ViewerState& state, std::string* message);
  // Another file (Ctrl+O, a drop): over unsaved changes the first request asks, the same request
  // again opens. Nothing when not opened.
  std::optional<LoadedModels> open(const std::string& path, ViewerState& state,
                                   std::string* message);
  // Ctrl+S; the message says where, or why not.
  std::string save(ViewerState& state);

  // The window's title when it must change ("phong-demo — <file>", * for unsaved changes).
  std::optional<std::string> newTitle(const ViewerState& state);
  std::string nextScreenshotPath();        // F12: --screenshot-to, or a numbered file
  std::string nextWindowScreenshotPath();  // Ctrl+F12

 private:
  const ViewOptions& options_;
  std::string opened_path_, save_path_;
  std::string title_path_;  // the file the title names: the opened one, then the last saved
  std::string shown_title_;
  std::string shown_path_;  // what shown_title_ was made from
  bool shown_unsaved_ = false;
  std::string open_asked_;  // a file asked to open over unsaved changes
  int screenshot_number_ = 1, window_screenshot_number_ = 1;
};

}  // namespace phong
