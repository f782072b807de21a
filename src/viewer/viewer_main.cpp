// `phong-demo view`: options, the scene or model, then the window (viewer_app.h).
#include <iostream>

#include "app/cli.h"
#include "app/load_input.h"
#include "platform/glfw_window.h"
#include "util/paths.h"
#include "viewer/viewer_app.h"
#include "viewer/viewer_options.h"

namespace phong {

int runView(ArgumentList& args) {
  const ViewOptions options = parseViewOptions(args);
  if (options.help) {
    std::cout << kViewHelp;
    return kExitOk;
  }
  // Said before anything else is loaded: without a display nothing here can work.
  requireDisplay();
  const std::string input = options.input.empty() ? defaultScenePath() : options.input;
  LoadedInput loaded = loadInput(input);
  ViewerApp app(options, input, std::move(loaded.scene), loaded.model);
  return app.run();
}

}  // namespace phong
