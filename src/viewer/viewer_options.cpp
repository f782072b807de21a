#include "viewer/viewer_options.h"

#include <cstdio>
#include <filesystem>

#include "app/cli.h"
#include "scene/scene_json.h"
#include "util/paths.h"

namespace phong {

const char kViewHelp[] =
    "usage: phong-demo view [SCENE.json | MODEL.gltf | MODEL.glb] [options]\n"
    "\n"
    "Opens a window on the scene (no argument: the built-in default scene). A model is framed\n"
    "by the default camera and lights. Press H or F1 in the window for the keys; see\n"
    "docs/viewer.md.\n"
    "\n"
    "options:\n"
    "  --save-to PATH             where Ctrl+S writes the scene (default: beside the opened\n"
    "                             file, <name>.saved.json; for the built-in default scene,\n"
    "                             default.saved.json in the current folder; the opened file\n"
    "                             only if named here)\n"
    "  --screenshot-to PATH       where F12 writes the 3-D view (default: phong-demo-NNNN.png\n"
    "                             in the current folder)\n"
    "  --window-screenshot-to P   where F11 writes the whole window (default:\n"
    "                             phong-demo-window-NNNN.png in the current folder)\n"
    "  --width W, --height H      window size at start (default 1280 x 720)\n"
    "  --benchmark-frames N       render N frames as fast as possible (no vsync, panel open),\n"
    "                             print the median and 95th-percentile frame time, exit\n"
    "  --no-vsync                 do not wait for the display's refresh\n"
    "  --no-panel-cache           draw the panel every frame, not only when it changes (the\n"
    "                             same pixels, slower: to compare, or to rule the cache out)\n"
    "  -h, --help                 this text\n"
    "\n"
    "Needs a display; without one, use 'phong-demo render'.\n";

ViewOptions parseViewOptions(ArgumentList& args) {
  ViewOptions options;
  while (!args.done()) {
    const std::string arg = args.take();
    if (arg == "-h" || arg == "--help") {
      options.help = true;
    } else if (arg == "--save-to") {
      options.save_to = args.value(arg);
    } else if (arg == "--screenshot-to") {
      options.screenshot_to = args.value(arg);
    } else if (arg == "--window-screenshot-to") {
      options.window_screenshot_to = args.value(arg);
    } else if (arg == "--width") {
      options.width = args.intValue(arg, 1, kMaxRenderEdge);
    } else if (arg == "--height") {
      options.height = args.intValue(arg, 1, kMaxRenderEdge);
    } else if (arg == "--benchmark-frames") {
      options.benchmark_frames = args.intValue(arg, 1, 1000000);
    } else if (arg == "--no-vsync") {
      options.vsync = false;
    } else if (arg == "--no-panel-cache") {
      options.panel_cache = false;
    } else if (!arg.empty() && arg[0] == '-') {
      args.fail("unknown option '" + arg + "'");
    } else if (!options.input.empty()) {
      args.fail("one scene or model at a time ('" + options.input + "' and '" + arg + "')");
    } else {
      options.input = arg;
    }
  }
  return options;
}

std::string defaultSavePath(const std::string& opened_path) {
  const std::filesystem::path path(opened_path);
  return resolvePath(parentDirectory(opened_path), path.stem().string() + ".saved.json");
}

std::string savePath(const ViewOptions& options, const std::string& opened_path) {
  if (!options.save_to.empty()) return options.save_to;
  if (!options.input.empty()) return defaultSavePath(opened_path);
  std::error_code ec;
  const std::filesystem::path here = std::filesystem::current_path(ec);
  return ec ? kDefaultSceneSaveName : (here / kDefaultSceneSaveName).string();
}

std::string nextNumberedPath(const std::string& folder, const std::string& prefix, int* counter) {
  for (;; ++*counter) {
    char number[16];
    std::snprintf(number, sizeof number, "%04d", *counter);
    const std::string path = resolvePath(folder, prefix + "-" + number + ".png");
    if (!std::filesystem::exists(path)) {
      ++*counter;
      return path;
    }
  }
}

}  // namespace phong
