// Rendering a sequence (`render --animate`): frame after frame of one scene, each handed to an
// encoding thread while the next renders, into numbered PNGs, an MP4 and a GIF, all written at
// the end through StagedFiles, or not at all (an error, or Ctrl+C).
#pragma once

#include "headless/headless_renderer.h"
#include "headless/render_job.h"
#include "slide/slide.h"

namespace phong {

// Renders `job.sequence` of `slide` (its scene already loaded, overridden and sized): each frame
// is the slide with the sequence's changes made to its scene, to each side of a split and to
// each variant of a grid; with --captions, what changes and the frame's values under it. Throws
// phong::Error; on Ctrl+C, Error("", "interrupted ...") with nothing written.
void renderSequence(HeadlessRenderer& renderer, const Slide& slide, const RenderJob& job);

// The name of frame `index` (0-based) of `frames`: "0001.png", wider when there are more.
std::string sequenceFrameName(int index, int frames);

}  // namespace phong
