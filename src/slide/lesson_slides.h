// A lesson's steps as slides (slide/slide.h), as written: each step's scene file loaded (its mesh
// once, shared), or the previous step's scene as written, then the step's "set" applied; a step
// with a comparison is a split (the other side's scene and both labels), a step with variants a
// grid (each variant's scene, their labels and difference); its title, caption and "code" (cut
// from its files, scene/code_excerpt.h). `render` (headless/render_job.h) and the viewer then
// fit each to their size and options.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gltf/model_data.h"
#include "load/load_input.h"
#include "scene/lesson.h"
#include "scene/scene.h"
#include "slide/slide.h"

namespace phong {

// Whether a step's "code" that cannot be cut (its function renamed, a highlighted line changed)
// fails the lesson, or is said on stderr and left out: the lessons stay open while phong.frag
// is being edited, and `check` and `render --code` say what no longer holds.
enum class StepCodeNeed { Required, Optional };

// Throws phong::Error naming the lesson (and the step) or the scene file that is wrong.
std::vector<Slide> loadLessonSlides(const Lesson& lesson, std::map<std::string, ModelData>& models,
                                    const LoadOptions& options = {},
                                    StepCodeNeed code = StepCodeNeed::Required);

}  // namespace phong
