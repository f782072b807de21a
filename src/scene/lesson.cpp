// Strict lesson-file reading (docs/lessons.md): every key known, every type checked, each error
// naming the field by its JSON path, as scene files are read.
#include "scene/lesson.h"

#include <cctype>
#include <cstdint>
#include <filesystem>
#include <map>
#include <regex>
#include <tuple>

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
constexpr std::size_t kMaxCodeExcerpts = 2;  // the corrected code beside the report's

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
      r.fail(path, "must be a lighting model (" + lightingModelNames() +
                       ") or a step number, not " + printable(value.get<std::string>()));
    }
    return out;
  }
  if (!value.is_number_integer()) {
    r.fail(path, "must be a lighting model (" + lightingModelNames() + ") or a step number");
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

std::vector<std::pair<std::string, std::string>> readSets(const LessonReader& r, const json& sets,
                                                          const std::string& path) {
  if (!sets.is_object()) r.fail(path, "must be an object of PATH: VALUE");
  SceneOverrides overrides;
  for (const auto& item : sets.items()) {
    overrides.sets.emplace_back(item.key(), item.value().dump());
  }
  try {
    checkSceneOverrides(overrides);  // a malformed path is said now, before any scene is read
  } catch (const Error& error) {
    r.fail(path, error.message());
  }
  return std::move(overrides.sets);
}

// "variants": [{"label": ..., "set": {...}}, ...], "difference": [A, B] (1-based).
VariantGrid readGrid(const LessonReader& r, const json& step, const std::string& path) {
  VariantGrid grid;
  const json& variants = step["variants"];
  if (!variants.is_array()) r.fail(path + ".variants", "must be an array of {label, set}");
  for (std::size_t i = 0; i < variants.size(); ++i) {
    const std::string where = path + ".variants[" + std::to_string(i) + "]";
    r.expectObject(variants[i], where, {"label", "set"});
    if (!variants[i].contains("label")) r.fail(where, "needs a label");
    SceneVariant variant;
    variant.label = r.text(variants[i]["label"], where + ".label", kMaxVariantLabelBytes);
    if (variants[i].contains("set")) variant.sets = readSets(r, variants[i]["set"], where + ".set");
    grid.variants.push_back(std::move(variant));
  }
  if (step.contains("difference")) {
    const json& pair = step["difference"];
    if (!pair.is_array() || pair.size() != 2) {
      r.fail(path + ".difference", "must be two variant numbers [A, B], 1-based");
    }
    std::array<int, 2> difference{};
    for (std::size_t k = 0; k < 2; ++k) {
      const std::string where = path + ".difference[" + std::to_string(k) + "]";
      const int number = r.integer(pair[k], where);
      if (number < 1 || number > kMaxVariants) {
        r.fail(where, "must be a variant's number, 1 to " + std::to_string(kMaxVariants));
      }
      difference[k] = number - 1;
    }
    grid.difference = difference;
  }
  try {
    checkVariantGrid(grid, path + ".variants");
  } catch (const Error& error) {
    r.fail(path + ".variants", error.message());
  }
  return grid;
}

// A tile number (1-based) of a step with `tiles` tiles, as 0-based.
int readTile(const LessonReader& r, const json& value, const std::string& path, int tiles) {
  const int tile = r.integer(value, path);
  if (tile < 1 || tile > tiles) {
    r.fail(path, "tile " + std::to_string(tile) + " does not exist (this step shows " +
                     std::to_string(tiles) + (tiles == 1 ? " tile)" : " tiles)"));
  }
  return tile - 1;
}

std::pair<int, int> readTilePair(const LessonReader& r, const json& value, const std::string& path,
                                 int tiles) {
  if (!value.is_array() || value.size() != 2) r.fail(path, "must be two tile numbers [A, B]");
  const int a = readTile(r, value[0], path + "[0]", tiles);
  const int b = readTile(r, value[1], path + "[1]", tiles);
  if (a == b) r.fail(path, "compares a tile with itself");
  return {a, b};
}

std::string readRegion(const LessonReader& r, const json& value, const std::string& path,
                       bool lit_allowed) {
  const std::string region = r.string(value, path);
  const bool indexed = region.rfind("inside_cone:", 0) == 0 ||
                       region.rfind("outside_cone:", 0) == 0 || region.rfind("lit:", 0) == 0 ||
                       region.rfind("unlit:", 0) == 0;
  if (region == "model" || (lit_allowed && region == "lit")) return region;
  if (indexed) {
    const std::string index = region.substr(region.find(':') + 1);
    if (!index.empty() && index.size() <= 2 &&
        index.find_first_not_of("0123456789") == std::string::npos) {
      return region;
    }
  }
  r.fail(path, std::string("must be \"model\"") + (lit_allowed ? ", \"lit\"" : "") +
                   ", \"lit:K\", \"unlit:K\" (K: a light), \"inside_cone:K\" or "
                   "\"outside_cone:K\" (K: a spot light), not " +
                   printable(region));
}

// One of "claims": {"brightest": N}, {"dim": TILE}, {"brighter": [A, B]}, {"map": M, "tile": A,
// "over": R, "range": [LOW, HIGH]}, {"differ": [A, B], "where": R, "at_least": N},
// {"same": [A, B], "where": R, "at_most": N}.
StepClaim readClaim(const LessonReader& r, const json& value, const std::string& path, int tiles) {
  if (!value.is_object()) r.fail(path, "must be an object");
  StepClaim claim;
  claim.text = value.dump();
  // A bound every frame meets claims nothing: at least 1, at most 254.
  const auto level = [&](const std::string& key) {
    const int n = r.integer(value[key], path + "." + key);
    if (n < 1 || n > 254) {
      r.fail(path + "." + key, "must be 1 to 254 (8-bit levels; 0 and 255 hold for any frame)");
    }
    return n;
  };
  if (value.contains("brightest")) {
    r.expectObject(value, path, {"brightest", "tile"});
    claim.kind = StepClaim::Kind::Brightest;
    claim.threshold = level("brightest");
    claim.a = value.contains("tile") ? readTile(r, value["tile"], path + ".tile", tiles) : -1;
  } else if (value.contains("dim")) {
    r.expectObject(value, path, {"dim"});
    claim.kind = StepClaim::Kind::Dim;
    claim.a = readTile(r, value["dim"], path + ".dim", tiles);
    claim.threshold = kDimBelow;
  } else if (value.contains("brighter")) {
    r.expectObject(value, path, {"brighter"});
    claim.kind = StepClaim::Kind::Brighter;
    std::tie(claim.a, claim.b) = readTilePair(r, value["brighter"], path + ".brighter", tiles);
  } else if (value.contains("map")) {
    r.expectObject(value, path, {"map", "tile", "over", "range"});
    claim.kind = StepClaim::Kind::MapRange;
    claim.map = r.text(value["map"], path + ".map", 40);
    // On a grid, which tile's map is claimed must be said: tile 1 by default would be a guess.
    if (!value.contains("tile") && tiles > 1) {
      r.fail(path, "a map claim on a step of " + std::to_string(tiles) +
                       " tiles needs \"tile\": which one (1 to " + std::to_string(tiles) + ")");
    }
    claim.a = value.contains("tile") ? readTile(r, value["tile"], path + ".tile", tiles) : 0;
    claim.region = value.contains("over") ? readRegion(r, value["over"], path + ".over", true)
                                          : std::string("model");
    const json& range = value.contains("range") ? value["range"] : json();
    if (!range.is_array() || range.size() != 2) r.fail(path + ".range", "must be [LOW, HIGH]");
    claim.low = r.number(range[0], path + ".range[0]");
    claim.high = r.number(range[1], path + ".range[1]");
    if (claim.low > claim.high) r.fail(path + ".range", "LOW is above HIGH");
  } else if (value.contains("differ") || value.contains("same")) {
    const bool differ = value.contains("differ");
    const char* key = differ ? "differ" : "same";
    const char* bound = differ ? "at_least" : "at_most";
    r.expectObject(value, path, {key, "where", bound});
    claim.kind = differ ? StepClaim::Kind::Differs : StepClaim::Kind::Same;
    std::tie(claim.a, claim.b) = readTilePair(r, value[key], path + "." + key, tiles);
    claim.region = value.contains("where") ? readRegion(r, value["where"], path + ".where", false)
                                           : std::string("model");
    if (!value.contains(bound)) r.fail(path, std::string("needs ") + bound + " (out of 255)");
    claim.threshold = level(bound);
  } else {
    r.fail(path, "must be one of brightest, dim, brighter, map, differ, same (docs/lessons.md)");
  }
  return claim;
}

// "code": [{"file": F, "part": NAME, "highlight": [TEXT, ...], "label": L, "model": M}, ...],
// one or two.
std::vector<StepCode> readCode(const LessonReader& r, const json& value, const std::string& path,
                               const std::string& base_dir) {
  if (!value.is_array() || value.empty() || value.size() > kMaxCodeExcerpts) {
    r.fail(path, "must be an array of one or two {file, part, highlight}");
  }
  std::vector<StepCode> out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string where = path + "[" + std::to_string(i) + "]";
    const json& entry = value[i];
    r.expectObject(entry, where, {"file", "part", "highlight", "label", "model"});
    if (!entry.contains("file") || !entry.contains("part"))
      r.fail(where, "needs a file and a part");
    StepCode code;
    code.written = r.text(entry["file"], where + ".file", 4096);
    code.file = (std::filesystem::path(base_dir) / code.written).lexically_normal().string();
    code.part = r.text(entry["part"], where + ".part", kMaxTitleChars);
    static const std::regex name("[A-Za-z_][A-Za-z_0-9]*");
    if (!std::regex_match(code.part, name)) {
      r.fail(where + ".part", "must be a function's or a part's name (letters, digits, _)");
    }
    if (entry.contains("label")) code.label = r.text(entry["label"], where + ".label", 60);
    if (entry.contains("model")) {
      code.model = r.text(entry["model"], where + ".model", 64);
      if (code.model != "report_exact" && code.model != "blinn_phong") {
        r.fail(where + ".model",
               "must be report_exact or blinn_phong (shaders/mistakes.json's models)");
      }
    }
    if (entry.contains("highlight")) {
      const json& marks = entry["highlight"];
      if (!marks.is_array()) r.fail(where + ".highlight", "must be an array of text");
      for (std::size_t k = 0; k < marks.size(); ++k) {
        code.highlight.push_back(
            r.text(marks[k], where + ".highlight[" + std::to_string(k) + "]", kMaxCaptionChars));
      }
    }
    out.push_back(std::move(code));
  }
  return out;
}

LessonStep readStep(const LessonReader& r, const json& value, const std::string& path,
                    const std::string& base_dir, int index, int step_count) {
  r.expectObject(
      value, path,
      {"title", "caption", "scene", "set", "compare", "variants", "difference", "claims", "code"});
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
    step.scene_written = scene;
  } else if (index == 0) {
    r.fail(path, "the first step needs a scene (\"scene\": \"FILE.json\")");
  }
  if (value.contains("set")) step.sets = readSets(r, value["set"], path + ".set");
  if (value.contains("compare")) {
    step.compare = readComparison(r, value["compare"], path + ".compare", step_count, index);
  }
  if (value.contains("variants")) {
    if (step.compare) r.fail(path, "has both compare and variants: a step shows one or the other");
    step.grid = readGrid(r, value, path);
  } else if (value.contains("difference")) {
    r.fail(path + ".difference", "is the difference of two variants: give \"variants\" too");
  }
  if (value.contains("claims")) {
    const json& claims = value["claims"];
    if (!claims.is_array()) r.fail(path + ".claims", "must be an array of claims");
    const int tiles = !step.grid.empty() ? int(step.grid.variants.size()) : step.compare ? 2 : 1;
    for (std::size_t i = 0; i < claims.size(); ++i) {
      step.claims.push_back(
          readClaim(r, claims[i], path + ".claims[" + std::to_string(i) + "]", tiles));
    }
  }
  if (value.contains("code")) step.code = readCode(r, value["code"], path + ".code", base_dir);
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

namespace {

// A title's letters as a file name's: ASCII as it is, Greek letters by their names (α alpha,
// ε epsilon: the report's symbols), accented Latin ones without their accent (ó o, ñ n); "" for
// any other character, which separates words.
std::string fileNameLetters(std::uint32_t c) {
  static const std::map<std::uint32_t, const char*> kNames = {
      {0x3b1, "alpha"},  {0x3b2, "beta"},  {0x3b3, "gamma"}, {0x3b4, "delta"}, {0x3b5, "epsilon"},
      {0x3b6, "zeta"},   {0x3b7, "eta"},   {0x3b8, "theta"}, {0x3b9, "iota"},  {0x3ba, "kappa"},
      {0x3bb, "lambda"}, {0x3bc, "mu"},    {0x3bd, "nu"},    {0x3be, "xi"},    {0x3c0, "pi"},
      {0x3c1, "rho"},    {0x3c3, "sigma"}, {0x3c2, "sigma"}, {0x3c4, "tau"},   {0x3c5, "upsilon"},
      {0x3c6, "phi"},    {0x3c7, "chi"},   {0x3c8, "psi"},   {0x3c9, "omega"}, {0x3a3, "sigma"},
      {0x394, "delta"},  {0x3a9, "omega"}, {0x3a6, "phi"},   {0x398, "theta"}, {0x39b, "lambda"},
      {0x3a0, "pi"},     {0xe1, "a"},      {0xe9, "e"},      {0xed, "i"},      {0xf3, "o"},
      {0xfa, "u"},       {0xf1, "n"},      {0xfc, "u"},      {0xe0, "a"},      {0xe8, "e"},
      {0xe7, "c"},       {0xc1, "a"},      {0xc9, "e"},      {0xcd, "i"},      {0xd3, "o"},
      {0xda, "u"},       {0xd1, "n"}};
  if (c < 0x80) {
    return std::isalnum(int(c)) ? std::string(1, char(std::tolower(int(c)))) : std::string();
  }
  const auto it = kNames.find(c);
  return it == kNames.end() ? std::string() : it->second;
}

}  // namespace

std::string stepFileStem(const Lesson& lesson, int step) {
  char number[16];
  std::snprintf(number, sizeof number, "%02d-", step + 1);
  std::string stem = number;
  const std::string& title = lesson.steps.at(std::size_t(step)).title;
  bool dash = false;
  for (std::size_t i = 0; i < title.size() && stem.size() < 60;) {
    // One UTF-8 character (the title is checked UTF-8 when the lesson is read).
    const unsigned char lead = static_cast<unsigned char>(title[i]);
    const int length = lead < 0x80 ? 1 : lead >= 0xf0 ? 4 : lead >= 0xe0 ? 3 : 2;
    std::uint32_t c = length == 1 ? lead : lead & (0x3f >> (length - 1));
    for (int k = 1; k < length && i + std::size_t(k) < title.size(); ++k)
      c = (c << 6) | (static_cast<unsigned char>(title[i + std::size_t(k)]) & 0x3f);
    i += std::size_t(length);
    const std::string letters = fileNameLetters(c);
    if (letters.empty()) {
      dash = true;
      continue;
    }
    // A Greek name is a word of its own: "α = 32" is alpha-32, "Il4" stays il4.
    if ((dash || letters.size() > 1) && stem.back() != '-') stem += '-';
    stem += letters;
    dash = letters.size() > 1;
  }
  if (stem.size() > 60) stem.resize(60);
  while (stem.back() == '-') stem.pop_back();
  return stem;
}

}  // namespace phong
