#include "viewer/viewer_main.h"

#include <memory>

#include "load/load_input.h"
#include "platform/glfw_window.h"
#include "scene/lesson.h"
#include "util/paths.h"
#include "viewer/viewer_app.h"

namespace phong {

int runViewer(const ViewOptions& options) {
  // Said before anything else is loaded: without a display nothing here can work.
  requireDisplay();
  const std::string input = options.input.empty() ? defaultScenePath() : options.input;
  if (isLessonFile(input)) {
    // Every step read (and every mesh loaded) now: a step change then only swaps scenes.
    std::map<std::string, ModelData> models;
    std::shared_ptr<const ViewerLesson> lesson = loadViewerLesson(input, options.load, models);
    ViewerApp app(options, input, std::move(lesson), std::move(models));
    return app.run();
  }
  LoadedInput loaded = loadInput(input, options.load);
  ViewerApp app(options, input, std::move(loaded.scene), std::move(loaded.model));
  return app.run();
}

}  // namespace phong
