#include "viewer/viewer_main.h"

#include "input/load_input.h"
#include "platform/glfw_window.h"
#include "util/paths.h"
#include "viewer/viewer_app.h"

namespace phong {

int runViewer(const ViewOptions& options) {
  // Said before anything else is loaded: without a display nothing here can work.
  requireDisplay();
  const std::string input = options.input.empty() ? defaultScenePath() : options.input;
  LoadedInput loaded = loadInput(input, options.load);
  ViewerApp app(options, input, std::move(loaded.scene), loaded.model);
  return app.run();
}

}  // namespace phong
