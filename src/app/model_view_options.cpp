#include "app/model_view_options.h"

namespace phong {

void addModelViewOptions(CLI::App& app, LoadOptions& load) {
  app.add_option("--camera", load.camera,
                 "see a model through its glTF cameras[N] (default: its first perspective camera, "
                 "when it has one)")
      ->check(integerIn(0, 1 << 20))
      ->type_name("N");
  app.add_flag(
      "--default-lights", [&load](std::int64_t) { load.model_lights = false; },
      "light a model with the default lights, not its own (KHR_lights_punctual)");
  app.add_flag(
      "--default-camera", [&load](std::int64_t) { load.model_camera = false; },
      "frame a model with the default camera, not its own");
}

}  // namespace phong
