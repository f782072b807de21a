// Lesson files (docs/lessons.md): an ordered list of steps a lecturer walks through. A step is a
// scene file, or the previous step's scene with changes (`"set"`, the paths of `--set`), plus a
// title, a caption and optionally a comparison shown side by side. Read strictly, like scene
// files: every error is one line naming the file and the field (`lesson.json: steps[2].caption:
// must be a string`). The scenes themselves are read by load/lesson_input.h.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scene/scene.h"

namespace phong {

// What the right-hand side of a split view shows: the same scene under another lighting model,
// or another step of the lesson.
struct Comparison {
  std::optional<LightingModel> lighting_model;
  int step = -1;  // 0-based; -1 when lighting_model is set
};

struct LessonStep {
  std::string title;
  std::string caption;
  std::string scene_path;  // resolved against the lesson's folder; "" : the previous step's scene
  std::vector<std::pair<std::string, std::string>> sets;  // (PATH, VALUE as JSON), in file order
  std::optional<Comparison> compare;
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
