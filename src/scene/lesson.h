// Lesson files (docs/lessons.md): an ordered list of steps a lecturer walks through. A step is a
// scene file, or the previous step's scene with changes (`"set"`, the paths of `--set`), plus a
// title, a caption and optionally a comparison shown side by side. Read strictly, like scene
// files: every error is one line naming the file and the field (`lesson.json: steps[2].caption:
// must be a string`). The scenes themselves are read by slide/lesson_slides.h.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scene/code_excerpt.h"
#include "scene/scene.h"
#include "scene/variants.h"

namespace phong {

// What the right-hand side of a split view shows: the same scene under another lighting model,
// or another step of the lesson.
struct Comparison {
  std::optional<LightingModel> lighting_model;
  int step = -1;  // 0-based; -1 when lighting_model is set
};

// A claim a step makes about its own frames, that `phong-demo check` measures (docs/lessons.md):
// on the GPU frames of its tiles and on the CPU reference at their pixels. Tiles are numbered
// from 1 as on screen: a plain step has tile 1, a comparison 1 (left) and 2 (right), a grid its
// variants in order.
// Under this brightest lit channel (out of 255) a tile reads as dark on a projector: `check` warns
// of it, unless a "dim" claim says the caption means it.
constexpr int kDimBelow = 100;

struct StepClaim {
  enum class Kind {
    Brightest,  // the brightest channel on the model, in `tiles` (all: 0), is >= at_least /255
    Brighter,   // tile a's model is brighter on average than tile b's
    MapRange,   // the map's values over `region` of tile a lie in [low, high]
    Differs,    // tiles a and b differ somewhere in `region` by >= at_least /255
    Same,       // tiles a and b differ nowhere in `region` by more than at_most /255
    Dim,        // tile a is dim by design, as its caption says: its brightest lit channel is
                // under kDimBelow (check warns of any other tile that dim)
  };
  Kind kind = Kind::Brightest;
  int a = 0, b = 0;    // 0-based tiles; Brightest: a = -1 for every tile
  std::string map;     // MapRange: a map of `render --show` (attenuation:1, n_dot_l:0, spot:3)
  std::string region;  // "model", "lit" (MapRange: lit by the map's light), "inside_cone:K",
                       // "outside_cone:K" (K: a spot light's index)
  float low = 0.0f, high = 0.0f;  // MapRange
  int threshold = 0;              // Brightest, Differs: at_least; Same: at_most (out of 255)
  std::string text;               // the claim as written, for messages
};

struct LessonStep {
  std::string title;
  std::string caption;
  std::string scene_path;  // resolved against the lesson's folder; "" : the previous step's scene
  std::string scene_written;  // the path as the lesson writes it, for messages
  std::vector<std::pair<std::string, std::string>> sets;  // (PATH, VALUE as JSON), in file order
  std::optional<Comparison> compare;
  VariantGrid grid;               // "variants" (and "difference"): small multiples; else empty
  std::vector<StepClaim> claims;  // "claims": what the caption says, as checks
  // "code": the shader's lines the step is about, one or two excerpts (the corrected code beside
  // the report's), cut from their files when the lesson's slides are loaded.
  std::vector<StepCode> code;
};

struct Lesson {
  std::string path;  // the file it was read from
  std::string title;
  std::vector<LessonStep> steps;
};

// Largest lesson file read, and most steps: a lesson is a few kilobytes.
constexpr int kMaxLessonSteps = 200;

// Whether a .json file is a lesson (its top level holds "steps") rather than a scene. Reads at
// most the scene files' limit; a file that cannot be read or parsed is "not a lesson", and the
// scene reader then names what is wrong with it.
bool isLessonFile(const std::string& path);

Lesson parseLesson(const std::string& text, const std::string& file);
Lesson loadLesson(const std::string& path);

// "01-the-guided-light": the step's number, two digits at least, and its title in lower case with
// every run of other characters one '-': a file name any system takes.
std::string stepFileStem(const Lesson& lesson, int step);

}  // namespace phong
