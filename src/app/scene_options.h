// The options `render` and `inspect` share: the frame's size and lighting model, the overrides
// (--set, --only-light, --terms, --camera-*), a model's own lights and camera, and the backend.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/command_line.h"
#include "load/load_input.h"
#include "platform/headless_context.h"
#include "scene/scene.h"
#include "scene/scene_overrides.h"
#include "scene/variants.h"

namespace phong {

struct SceneOptions {
  int width = 0, height = 0;
  std::optional<LightingModel> lighting_model;
  SceneOverrides overrides;
  LoadOptions load;
  HeadlessOptions headless;

  // What CLI11 fills; finish() turns it into the fields above.
  std::string lighting_model_name, backend_name = "auto", encoding_name;
  std::vector<std::string> sets;
  int only_light = -1;
  std::string terms, camera_position, camera_target;

  // The settings, into a RenderJob or an InspectJob (the same fields by the same names).
  template <typename Job>
  void copyInto(Job& job) const {
    job.width = width;
    job.height = height;
    job.lighting_model = lighting_model;
    job.overrides = overrides;
    job.load = load;
    job.headless = headless;
  }
};

// Adds the options to `app`, bound to `options`.
void addSceneOptions(CLI::App& app, SceneOptions& options);

// After parsing: names checked, overrides built and checked. Throws UsageError naming `command`.
void finishSceneOptions(SceneOptions& options, const std::string& command);

// --variant SPEC (repeatable) and --difference A,B, the small multiples `render` and `view`
// share (scene/variants.h). `grid_of` says what becomes the grid ("each frame", "the 3-D view");
// `note` ends --variant's help.
struct VariantOptions {
  std::vector<std::string> variants;
  std::string difference;
};
void addVariantOptions(CLI::App& app, VariantOptions& options, const std::string& grid_of,
                       const std::string& note);
// The grid they give (empty when neither is there); throws UsageError naming `command`.
VariantGrid finishVariantOptions(const VariantOptions& options, const std::string& command);

}  // namespace phong
