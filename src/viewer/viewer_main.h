// The viewer's entry point: the scene or model, then the window (viewer_app.h).
#pragma once

#include "viewer/viewer_options.h"

namespace phong {

// Opens the window and runs until it closes; returns the process exit code. Throws phong::Error
// when there is no display, or the scene or model cannot be loaded.
int runViewer(const ViewOptions& options);

}  // namespace phong
