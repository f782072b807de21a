// `phong-demo view`: options, then the viewer (viewer/viewer_main.h).
#include "app/command_line.h"
#include "app/commands.h"
#include "app/model_view_options.h"
#include "app/scene_options.h"
#include "scene/scene_json.h"
#include "util/error.h"
#include "util/files.h"
#include "viewer/viewer_main.h"

namespace phong {
namespace {

const char kUsage[] = "usage: phong-demo view [SCENE.json | MODEL.gltf | MODEL.glb] [options]";
const char kDescription[] =
    "Opens a window on the scene (no argument: the built-in default scene). A model is framed\n"
    "by the default camera and lights. Press H or F1 in the window for the keys; see\n"
    "docs/viewer.md. Needs a display; without one, use 'phong-demo render'.";

}  // namespace

std::optional<ViewOptions> parseViewCommand(const std::vector<std::string>& args) {
  ViewOptions options;
  std::vector<std::string> inputs;
  bool no_vsync = false, no_panel_cache = false;
  CLI::App app;
  setUpCommand(app, kUsage, kDescription);
  app.add_option("input", inputs, "a scene file or a model (default: the built-in scene)")
      ->type_name("INPUT");
  app.add_option("--save-to", options.save_to,
                 "where Ctrl+S writes the scene (default: beside the opened file, "
                 "<name>.saved.json; for the built-in default scene, default.saved.json in the "
                 "current folder; the opened file only if named here)")
      ->type_name("PATH");
  app.add_option("--screenshot-to", options.screenshot_to,
                 "where F12 writes the 3-D view (default: phong-demo-NNNN.png in the current "
                 "folder)")
      ->type_name("PATH");
  app.add_option(
         "--window-screenshot-to", options.window_screenshot_to,
         "where Ctrl+F12 writes the whole window (default: phong-demo-window-NNNN.png in the "
         "current folder)")
      ->type_name("PATH");
  app.add_option("--width", options.width, "window width at start (default 1280)")
      ->check(integerIn(1, kMaxRenderEdge))
      ->type_name("W");
  app.add_option("--height", options.height, "window height at start (default 720)")
      ->check(integerIn(1, kMaxRenderEdge))
      ->type_name("H");
  app.add_option("--benchmark-frames", options.benchmark_frames,
                 "render N frames as fast as possible (no vsync, panel open), print the median "
                 "and 95th-percentile frame time, exit")
      ->check(integerIn(1, 1000000))
      ->type_name("N");
  app.add_option("--ui-scale", options.ui_scale,
                 "the panel's size: 2 doubles its fonts, widgets and plots, for a projector "
                 "(default: the monitor's content scale; Ctrl + / Ctrl - change it)")
      ->check(numberIn(0.5, 4.0))
      ->type_name("S");
  std::vector<int> pick;
  app.add_option("--pick", pick,
                 "open with the inspector on the surface point at pixel X Y of the 3-D view "
                 "(from its top-left corner), as Ctrl + click there")
      ->expected(2)
      ->allow_extra_args(false)  // "--pick 100 100 scene.json": the scene is not a third value
      ->check(integerIn(0, kMaxRenderEdge))
      ->type_name("X Y");
  app.add_option("--shader", options.shader,
                 "draw with this fragment shader in place of the data folder's "
                 "shaders/phong.frag, and reload it whenever it is saved (a student's own)")
      ->type_name("FILE.frag");
  VariantOptions variants;
  addVariantOptions(app, variants, "the 3-D view", "Shift+G turns the grid off and on");
  app.add_flag("--present", options.present,
               "open as a presentation: full screen, the panel hidden (Shift+F11 and F11 go back "
               "to the window)");
  app.add_flag("--no-vsync", no_vsync, "do not wait for the display's refresh");
  app.add_flag("--no-panel-cache", no_panel_cache,
               "draw the panel every frame, not only when it changes (the same pixels, slower: "
               "to compare, or to rule the cache out)");
  addModelViewOptions(app, options.load);
  if (!parseCommandLine(app, "view", args)) return std::nullopt;
  if (inputs.size() > 1) {
    throw UsageError("view",
                     "one scene or model at a time ('" + inputs[0] + "' and '" + inputs[1] + "')");
  }
  if (!inputs.empty()) options.input = inputs.front();
  if (!options.shader.empty()) checkReadable(options.shader, kMiB, "shader files");
  options.vsync = !no_vsync;
  // Checked against the 3-D view when the window has opened (viewer_app.cpp): exit 2 outside it.
  if (pick.size() == 2) options.pick = std::array<int, 2>{pick[0], pick[1]};
  options.panel_cache = !no_panel_cache;
  options.grid = finishVariantOptions(variants, "view");
  return options;
}

int runViewCommand(const std::vector<std::string>& args) {
  const std::optional<ViewOptions> options = parseViewCommand(args);
  return options ? runViewer(*options) : kExitOk;
}

}  // namespace phong
