// Before the viewer takes an edited phong.frag, the edit draws the scene once in a process of
// its own (`phong-demo render --shader`), at the 3-D view's size, under a time limit: a shader
// whose loop never ends (llvmpipe has no watchdog) or that crashes the driver takes that process
// with it, never the window, and the last good program stays.
#pragma once

#include <string>

#include "scene/scene.h"

namespace phong {

// "" when the trial finished (drawn, or refused with a compile error, which the viewer's own
// build then reports at its line); otherwise why the edit is not taken: "timed out after 2 s
// drawing one 1280x720 frame (a loop that never ends?)", "crashed the driver (SIGSEGV) ...".
std::string trialShader(const Scene& scene, const std::string& fragment_path, int width, int height,
                        double timeout_s);

}  // namespace phong
