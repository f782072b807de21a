// The options `render` and `view` share for a model's own lights and camera.
#pragma once

#include "app/command_line.h"
#include "load/load_input.h"

namespace phong {

// --default-lights, --default-camera, --camera N, into `load`.
void addModelViewOptions(CLI::App& app, LoadOptions& load);

}  // namespace phong
