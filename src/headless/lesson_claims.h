// `phong-demo check LESSON.json`: every claim a lesson's steps make (docs/lessons.md, "claims")
// measured on the frames `render` would write and on the CPU reference at their pixels, so that a
// caption says only what its slide shows. Each tile of a step is rendered (the GPU's frame) and
// probed (what shade() was given at each pixel); the regions of a claim ("model", "lit",
// "inside_cone:K", ...) and the maps' values come from shading/'s equations there.
#pragma once

#include <string>
#include <vector>

#include "headless/render_job.h"
#include "scene/lesson.h"

namespace phong {

class HeadlessRenderer;

struct ClaimResult {
  // A claim, which holds or not; or what the step shows that no claim says: a warning (a tile
  // too dim for a projector) or a figure (the difference tile's scale).
  enum class Verdict { Claim, Warns, Shows };
  Verdict verdict = Verdict::Claim;
  int step = 0;          // 0-based
  std::string sentence;  // what was claimed and what was measured, one line
  bool holds = false;    // a claim's
};

// Checks every claim of `lesson` under `job`'s options (its size, overrides), in step order,
// each step's warnings and figures after its claims.
// Throws phong::Error when a claim cannot be measured at all (a map of a light the scene lacks).
std::vector<ClaimResult> checkLessonClaims(HeadlessRenderer& renderer, const Lesson& lesson,
                                           std::vector<Slide> slides, const RenderJob& job);

}  // namespace phong
