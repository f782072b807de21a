// Strict lesson-file reading (docs/lessons.md): every key known, every type checked, each error
// naming the field by its JSON path, as scene files are read.
#include "scene/lesson.h"

#include <cctype>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "scene/json_reader.h"
#include "scene/scene_json.h"
#include "scene/scene_overrides.h"
#include "scene/strict_json.h"
#include "util/error.h"
#include "util/files.h"
#include "util/text.h"

namespace phong {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxTitleChars = 80;
constexpr std::size_t kMaxCaptionChars = 400;
constexpr int kMaxCaptionSentences = 3;

// Lessons are read by the project's one strict JSON reader, as scene files are.
using LessonReader = JsonReader;

// Sentences end with '.', '!' or '?' before a space or the end: "(1, 0.3, 0)." is one.
int countSentences(const std::string& text) {
  int sentences = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if ((c == '.' || c == '!' || c == '?') && (i + 1 == text.size() || text[i + 1] == ' ')) {
      ++sentences;
    }
  }
  return std::max(sentences, 1);
}

Comparison readComparison(const LessonReader& r, const json& value, const std::string& path,
                          int step_count, int self) {
  Comparison out;
  if (value.is_string()) {
    out.lighting_model = lightingModelFromName(value.get<std::string>());
    if (!out.lighting_model) {
      r.fail(path, std::string("must be a lighting model (") + kLightingModelNames +
                       ") or a step number, not " + printable(value.get<std::string>()));
    }
    return out;
  }
  if (!value.is_number_integer()) {
    r.fail(path,
           std::string("must be a lighting model (") + kLightingModelNames + ") or a step number");
  }
  const long long number = value.get<long long>();
  if (number < 1 || number > step_count) {
    r.fail(path, "step " + std::to_string(number) + " does not exist (steps 1 to " +
                     std::to_string(step_count) + ")");
  }
  if (number - 1 == self) r.fail(path, "a step cannot be compared with itself");
  out.step = int(number - 1);
  return out;
}

LessonStep readStep(const LessonReader& r, const json& value, const std::string& path,
                    const std::string& base_dir, int index, int step_count) {
  r.expectObject(value, path, {"title", "caption", "scene", "set", "compare"});
  LessonStep step;
  if (!value.contains("title")) r.fail(path, "needs a title");
  if (!value.contains("caption")) r.fail(path, "needs a caption");
  step.title = r.text(value["title"], path + ".title", kMaxTitleChars);
  step.caption = r.text(value["caption"], path + ".caption", kMaxCaptionChars);
  if (countSentences(step.caption) > kMaxCaptionSentences) {
    r.fail(path + ".caption", "has " + std::to_string(countSentences(step.caption)) +
                                  " sentences; a caption has one to three");
  }
  if (value.contains("scene")) {
    const std::string scene = r.text(value["scene"], path + ".scene", 4096);
    step.scene_path = (std::filesystem::path(base_dir) / scene).lexically_normal().string();
  } else if (index == 0) {
    r.fail(path, "the first step needs a scene (\"scene\": \"FILE.json\")");
  }
  if (value.contains("set")) {
    const json& sets = value["set"];
    if (!sets.is_object()) r.fail(path + ".set", "must be an object of PATH: VALUE");
    SceneOverrides overrides;
    for (const auto& item : sets.items()) {
      overrides.sets.emplace_back(item.key(), item.value().dump());
    }
    try {
      checkSceneOverrides(overrides);  // a malformed path is said now, before any scene is read
    } catch (const Error& error) {
      r.fail(path + ".set", error.message());
    }
    step.sets = std::move(overrides.sets);
  }
  if (value.contains("compare")) {
    step.compare = readComparison(r, value["compare"], path + ".compare", step_count, index);
  }
  return step;
}

}  // namespace

bool isLessonFile(const std::string& path) {
  try {
    const json doc = parseStrictJson(readFileText(path, kMaxSceneFileBytes, "lesson files"), path);
    return doc.is_object() && doc.contains("steps");
  } catch (const std::exception&) {
    return false;
  }
}

Lesson parseLesson(const std::string& text, const std::string& file) {
  const LessonReader r(file);
  const json doc = parseStrictJson(text, file);
  r.expectObject(doc, "top level", {"title", "steps"});
  Lesson lesson;
  lesson.path = file;
  if (!doc.contains("title")) r.fail("top level", "needs a title");
  lesson.title = r.text(doc["title"], "title", kMaxTitleChars);
  if (!doc.contains("steps") || !doc["steps"].is_array()) r.fail("steps", "must be an array");
  const json& steps = doc["steps"];
  if (steps.empty()) r.fail("steps", "must hold at least one step");
  if (steps.size() > std::size_t(kMaxLessonSteps)) {
    r.fail("steps", "holds " + std::to_string(steps.size()) + " steps; at most " +
                        std::to_string(kMaxLessonSteps));
  }
  const std::string base_dir = std::filesystem::path(file).parent_path().string();
  for (std::size_t i = 0; i < steps.size(); ++i) {
    lesson.steps.push_back(readStep(r, steps[i], "steps[" + std::to_string(i) + "]", base_dir,
                                    int(i), int(steps.size())));
  }
  return lesson;
}

Lesson loadLesson(const std::string& path) {
  return parseLesson(readFileText(path, kMaxSceneFileBytes, "lesson files"), path);
}

std::string stepFileStem(const Lesson& lesson, int step) {
  char number[16];
  std::snprintf(number, sizeof number, "%02d-", step + 1);
  std::string stem = number;
  bool dash = false;
  for (unsigned char c : lesson.steps.at(std::size_t(step)).title) {
    if (std::isalnum(c)) {
      if (dash && stem.back() != '-') stem += '-';
      stem += char(std::tolower(c));
      dash = false;
    } else {
      dash = true;
    }
    if (stem.size() >= 60) break;
  }
  return stem;
}

}  // namespace phong
