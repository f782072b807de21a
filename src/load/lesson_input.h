// A lesson's steps as scenes, ready to draw: each step's scene file loaded (its mesh once, shared),
// or the previous step's scene as written, then the step's "set" applied. Steps with a comparison
// carry the scene of the other side too.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gltf/model_data.h"
#include "load/load_input.h"
#include "scene/lesson.h"
#include "scene/scene.h"

namespace phong {

struct LessonSlide {
  Scene scene;                   // the step as written
  std::optional<Scene> compare;  // the right-hand side of its split view, when it has one
  std::string compare_label;     // what that side shows: "report-exact", "step 4: ..."
  std::string label;             // what the left side shows, beside compare_label
  // A step with "variants": each variant's scene (the step's scene with the variant's changes),
  // in order; the step's grid says their labels and difference.
  std::vector<Scene> variants;
  // The step's "code", cut from its files (scene/code_excerpt.h): `render --code` and the
  // viewer show it beside the caption.
  std::vector<CodeExcerpt> code;
};

// Whether a step's "code" that cannot be cut (its function renamed, a highlighted line changed)
// fails the lesson, or is said on stderr and left out: the lessons stay open while phong.frag
// is being edited, and `check` and `render --code` say what no longer holds.
enum class StepCodeNeed { Required, Optional };

// Throws phong::Error naming the lesson (and the step) or the scene file that is wrong.
std::vector<LessonSlide> loadLessonSlides(const Lesson& lesson,
                                          std::map<std::string, ModelData>& models,
                                          const LoadOptions& options = {},
                                          StepCodeNeed code = StepCodeNeed::Required);

}  // namespace phong
