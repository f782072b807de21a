#include "app/scene_options.h"

#include "app/model_view_options.h"
#include "scene/scene_json.h"
#include "util/error.h"

namespace phong {

void addSceneOptions(CLI::App& app, SceneOptions& o) {
  const std::string edge = "(1.." + std::to_string(kMaxRenderEdge) + ")";
  app.add_option("--width", o.width, "override the scene's render width " + edge)
      ->check(integerIn(1, kMaxRenderEdge))
      ->type_name("W");
  app.add_option("--height", o.height, "override the scene's render height " + edge)
      ->check(integerIn(1, kMaxRenderEdge))
      ->type_name("H");
  app.add_option("--lighting-model", o.lighting_model_name,
                 lightingModelHelp() + ": docs/lighting.md")
      ->type_name("M");
  app.add_option("--encoding", o.encoding_name,
                 "how the linear result is written: linear (the course's way, the default) or "
                 "srgb (encoded with the sRGB transfer function)")
      ->type_name("ENC");
  app.add_option("--set", o.sets,
                 "change one field of the scene, by its path in the scene file: "
                 "'lights[1].position=[0,0,-12]', ambient=[0.1,0.1,0.1], "
                 "lights[3].cutoff_deg=18 (repeatable; checked as the file would be)")
      ->type_name("PATH=VALUE")
      ->allow_extra_args(false);  // one value per --set: never the inputs after it
  app.add_option("--only-light", o.only_light, "lights[N] alone: every other light off")
      ->check(integerIn(0, 3 * kMaxLightsPerType - 1))
      ->type_name("N");
  app.add_option("--terms", o.terms,
                 "the terms summed, of ambient,diffuse,specular,emissive (the others off)")
      ->type_name("LIST");
  app.add_option("--camera-position", o.camera_position, "the camera's position")
      ->type_name("X,Y,Z");
  app.add_option("--camera-target", o.camera_target, "the point the camera looks at")
      ->type_name("X,Y,Z");
  addModelViewOptions(app, o.load);
  app.add_option("--backend", o.backend_name,
                 "auto (default: EGL, else OSMesa), egl (Mesa's surfaceless platform, or a GPU "
                 "with --device) or osmesa")
      ->type_name("B");
  app.add_option("--device", o.headless.device,
                 "render on EGL device N (a GPU; see render --list-devices) instead of Mesa's "
                 "surfaceless platform")
      ->check(integerIn(0, 63))
      ->type_name("N");
}

void finishSceneOptions(SceneOptions& o, const std::string& command) {
  const auto backend = headlessBackendFromName(o.backend_name);
  if (!backend) {
    throw UsageError(command, "--backend must be " + std::string(kHeadlessBackendNames) +
                                  ", not '" + o.backend_name + "'");
  }
  o.headless.backend = *backend;
  if (o.headless.device >= 0 && o.headless.backend == HeadlessBackend::OsMesa) {
    throw UsageError(command, "--device is EGL's: it cannot go with --backend osmesa");
  }
  if (!o.lighting_model_name.empty()) {
    o.lighting_model = lightingModelFromName(o.lighting_model_name);
    if (!o.lighting_model) {
      throw UsageError(command, "--lighting-model must be " + lightingModelNames() + ", not '" +
                                    o.lighting_model_name + "'");
    }
  }
  if (!o.encoding_name.empty() && !outputEncodingFromName(o.encoding_name)) {
    throw UsageError(command, "--encoding must be linear or srgb, not '" + o.encoding_name + "'");
  }
  try {
    // --encoding is the scene's render.encoding, set on every input as --set sets it.
    if (!o.encoding_name.empty()) {
      o.overrides.sets.emplace_back("render.encoding", "\"" + o.encoding_name + "\"");
    }
    for (const std::string& set : o.sets) o.overrides.sets.push_back(splitSetArgument(set));
    if (o.only_light >= 0) o.overrides.only_light = o.only_light;
    if (!o.terms.empty()) o.overrides.terms = o.terms;
    if (!o.camera_position.empty()) o.overrides.camera_position = o.camera_position;
    if (!o.camera_target.empty()) o.overrides.camera_target = o.camera_target;
    checkSceneOverrides(o.overrides);
  } catch (const Error& error) {
    throw UsageError(command, error.what());
  }
}

void addVariantOptions(CLI::App& app, VariantOptions& options, const std::string& grid_of,
                       const std::string& note) {
  app.add_option("--variant", options.variants,
                 "small multiples: " + grid_of +
                     " a grid of 2 to 4 variants of the scene, each \"LABEL: PATH=VALUE; "
                     "PATH=VALUE\" (the paths of --set) or \"LABEL\" for the scene as it is "
                     "(repeatable; " +
                     note + ")")
      ->type_name("SPEC")
      ->allow_extra_args(false);
  app.add_option("--difference", options.difference,
                 "with --variant: the difference map of variants A and B (1-based) in a tile of "
                 "its own")
      ->type_name("A,B");
}

VariantGrid finishVariantOptions(const VariantOptions& options, const std::string& command) {
  VariantGrid grid;
  try {
    for (const std::string& text : options.variants) {
      grid.variants.push_back(parseVariantArgument(text));
    }
    if (!options.difference.empty() && options.variants.empty()) {
      throw Error("--difference", "is the difference of two variants: give --variant (2 to 4) too");
    }
    if (!options.difference.empty()) grid.difference = parseDifferenceArgument(options.difference);
    if (!grid.empty()) checkVariantGrid(grid, "--variant");
  } catch (const Error& error) {
    throw UsageError(command, error.what());
  }
  return grid;
}

}  // namespace phong
