// Rendering a sequence (`render --animate`): frame after frame of one scene, each handed to an
// encoding thread while the next renders, into numbered PNGs, an MP4 and a GIF, all written at
// the end through StagedFiles, or not at all (an error, or Ctrl+C).
#pragma once

#include "headless/headless_renderer.h"
#include "headless/render_job.h"

namespace phong {

// Renders `job.sequence` of `scene` (already loaded, overridden and sized). Throws
// phong::Error; on Ctrl+C, Error("", "interrupted ...") with nothing written.
void renderSequence(HeadlessRenderer& renderer, const Scene& scene, const RenderJob& job);

// The name of frame `index` (0-based) of `frames`: "0001.png", wider when there are more.
std::string sequenceFrameName(int index, int frames);

}  // namespace phong
