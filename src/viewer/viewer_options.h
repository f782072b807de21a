// What `phong-demo view` was asked for (app/view_command.cpp parses it), and where saved scenes and
// screenshots go by default.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "load/load_input.h"
#include "scene/variants.h"

namespace phong {

struct ViewOptions {
  std::string input;                 // scene (.json) or model (.gltf/.glb); empty: default scene
  std::string save_to;               // Ctrl+S; empty: savePath()
  std::string screenshot_to;         // F12; empty: a numbered file in the current folder
  std::string window_screenshot_to;  // Ctrl+F12; empty: a numbered file in the current folder
  bool present = false;            // --present: open as Shift+F11 makes it (full screen, no panel)
  std::string shader;              // --shader: the fragment shader in place of phong.frag
  int width = 1280, height = 720;  // window size at start, screen coordinates
  int benchmark_frames = 0;        // > 0: render that many frames, print timings, exit
  bool vsync = true;
  float ui_scale = 0.0f;  // --ui-scale; 0: the monitor's content scale
  // --pick X Y: the inspector on the surface point at framebuffer pixel (X, Y) from the first
  // frame, as a Ctrl + click there would (tests and the benchmark); none: nothing picked.
  std::optional<std::array<int, 2>> pick;
  bool panel_cache = true;
  VariantGrid grid;  // --variant, --difference: the view a grid of variants
  LoadOptions load;  // a model's own lights and camera (--default-lights, --default-camera,
                     // --camera)  // false: ImGui draws the panel every frame (--no-panel-cache)
};

// "<folder>/<name>.saved.json" beside the opened scene or model: never the opened file itself.
std::string defaultSavePath(const std::string& opened_path);

// The name of the saved file when the built-in default scene is open (no scene named), and
// --save-to is not given: in the current folder, not in the data folder, which is the source
// tree or an installed, read-only share/phong-demo.
constexpr char kDefaultSceneSaveName[] = "default.saved.json";

// Where Ctrl+S writes: --save-to when given; else, with no scene named, kDefaultSceneSaveName
// in the current folder (an absolute path); else defaultSavePath(opened_path).
std::string savePath(const ViewOptions& options, const std::string& opened_path);

// "phong-demo — <path>" with the path as the file system names it ("a//b/./c" is "a/b/c"), and
// " *" after it while there are unsaved changes.
std::string windowTitle(const std::string& path, bool unsaved_changes);

// "<folder>/<prefix>-NNNN.png" with the first number from `*counter` on that names no file yet;
// advances the counter past it.
// What Ctrl+O offers: the scene files, lessons (.json) and models (.gltf, .glb) in the opened
// file's folder, then in the data folder's assets/scenes, assets/lessons and assets/models; each
// folder's sorted, each file once, at most 500.
std::vector<std::string> openCandidates(const std::string& opened_path);

std::string nextNumberedPath(const std::string& folder, const std::string& prefix, int* counter);

}  // namespace phong
