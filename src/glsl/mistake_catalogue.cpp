#include "glsl/mistake_catalogue.h"

#include <algorithm>
#include <cctype>
#include <set>

#include <nlohmann/json.hpp>

#include "glsl/glsl_pattern.h"
#include "scene/strict_json.h"
#include "util/error.h"
#include "util/files.h"
#include "util/text.h"

namespace phong {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxMistakes = 256;

const std::string& stringAt(const json& object, const char* key, const std::string& where,
                            const std::string& file) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_string()) {
    throw Error(file, where + "." + key + ": must be a string");
  }
  return it->get_ref<const std::string&>();
}

bool isIdentifier(const std::string& name) {
  return !name.empty() && name.size() <= 64 &&
         std::all_of(name.begin(), name.end(), [](unsigned char c) {
           return std::islower(c) || std::isdigit(c) || c == '_';
         });
}

// "models": {"report_exact": [NAME, ...], "blinn_phong": [NAME, ...]}: each rung the
// mistakes of those names, applied in that order.
ModelEdits modelsIn(const json& doc, const std::vector<Mistake>& mistakes,
                    const std::string& file) {
  ModelEdits out;
  const auto models = doc.find("models");
  if (models == doc.end()) return out;
  if (!models->is_object()) throw Error(file, "models: must be an object");
  for (const auto& [key, names] : models->items()) {
    std::vector<Mistake>* rung = key == "report_exact"  ? &out.report_exact
                                 : key == "blinn_phong" ? &out.blinn_phong
                                                        : nullptr;
    if (rung == nullptr) {
      throw Error(
          file, "models." + printable(key, false) + ": unknown model (report_exact, blinn_phong)");
    }
    if (!names.is_array() || names.empty()) {
      throw Error(file, "models." + key + ": must be a non-empty array of mistake names");
    }
    for (const json& name : names) {
      const auto it = std::find_if(mistakes.begin(), mistakes.end(), [&](const Mistake& m) {
        return name.is_string() && m.name == name.get_ref<const std::string&>();
      });
      if (it == mistakes.end()) {
        throw Error(file, "models." + key + ": " + printable(name.dump(), false) +
                              " is not a mistake's name");
      }
      rung->push_back(*it);
    }
  }
  return out;
}

}  // namespace

std::vector<Mistake> parseMistakeCatalogue(const std::string& text, const std::string& file) {
  const json doc = parseStrictJson(text, file);
  if (!doc.is_object()) throw Error(file, "must be a JSON object with \"mistakes\"");
  for (const auto& [key, value] : doc.items()) {
    if (key != "about" && key != "mistakes" && key != "models") {
      throw Error(file, printable(key, false) + ": unknown key (about, mistakes, models)");
    }
  }
  const auto mistakes = doc.find("mistakes");
  if (mistakes == doc.end() || !mistakes->is_array()) {
    throw Error(file, "mistakes: must be an array");
  }
  if (mistakes->size() > kMaxMistakes) {
    throw Error(file, "mistakes: at most " + std::to_string(kMaxMistakes));
  }
  std::vector<Mistake> out;
  for (std::size_t i = 0; i < mistakes->size(); ++i) {
    const std::string where = "mistakes[" + std::to_string(i) + "]";
    const json& entry = (*mistakes)[i];
    if (!entry.is_object()) throw Error(file, where + ": must be an object");
    Mistake m{stringAt(entry, "name", where, file), stringAt(entry, "says", where, file), {}};
    if (!isIdentifier(m.name)) {
      throw Error(file, where + ".name: " + printable(m.name) +
                            " must be lower-case letters, digits and _ (at most 64)");
    }
    for (const Mistake& earlier : out) {
      if (earlier.name == m.name) throw Error(file, where + ".name: " + m.name + " given twice");
    }
    const auto replace = entry.find("replace");
    if (replace == entry.end() || !replace->is_array() || replace->empty()) {
      throw Error(file, where + ".replace: must be a non-empty array of [FROM, TO]");
    }
    for (std::size_t k = 0; k < replace->size(); ++k) {
      const json& pair = (*replace)[k];
      const std::string at = where + ".replace[" + std::to_string(k) + "]";
      if (!pair.is_array() || pair.size() != 2 || !pair[0].is_string() || !pair[1].is_string()) {
        throw Error(file, at + ": must be [FROM, TO], two strings");
      }
      if (pair[0].get_ref<const std::string&>().empty()) {
        throw Error(file, at + ": FROM must not be empty");
      }
      m.replace.emplace_back(pair[0].get<std::string>(), pair[1].get<std::string>());
    }
    out.push_back(std::move(m));
  }
  modelsIn(doc, out, file);  // checked here too: a wrong "models" is the catalogue's error
  return out;
}

std::vector<Mistake> readMistakeCatalogue(const std::string& path) {
  return parseMistakeCatalogue(readFileText(path, kMiB, "mistake catalogues"), path);
}

ModelEdits parseModelEdits(const std::string& text, const std::string& file) {
  const std::vector<Mistake> mistakes = parseMistakeCatalogue(text, file);
  return modelsIn(parseStrictJson(text, file), mistakes, file);
}

ModelEdits readModelEdits(const std::string& path) {
  return parseModelEdits(readFileText(path, kMiB, "mistake catalogues"), path);
}

namespace {

// Whether `at` is inside a comment of `source` (GLSL has no strings to hide one in).
bool insideComment(const std::string& source, std::size_t at) {
  for (std::size_t i = 0; i < source.size() && i <= at;) {
    if (source.compare(i, 2, "//") == 0) {
      const std::size_t end = std::min(source.find('\n', i), source.size());
      if (at < end) return true;
      i = end;
    } else if (source.compare(i, 2, "/*") == 0) {
      const std::size_t end = std::min(source.find("*/", i + 2), source.size());
      if (at < end + 2) return true;
      i = end + 2;
    } else {
      ++i;
    }
  }
  return false;
}

// The first place `from` is written in code, not in a comment (contract.glsl's comments quote
// shade()'s signature); npos where none.
std::size_t findInCode(const std::string& source, const std::string& from) {
  const bool is_comment = from.rfind("//", 0) == 0 || from.rfind("/*", 0) == 0;
  for (std::size_t at = source.find(from); at != std::string::npos;
       at = source.find(from, at + 1)) {
    if (is_comment || !insideComment(source, at)) return at;
  }
  return std::string::npos;
}

}  // namespace

std::vector<MistakeEdit> locateMistake(const Mistake& mistake, const std::string& source,
                                       const std::string& catalogue, const std::string& shader) {
  std::vector<MistakeEdit> edits;
  for (const auto& [from, to] : mistake.replace) {
    // As written first; else as GLSL whose local names may have been renamed since.
    const std::size_t at = findInCode(source, from);
    if (at != std::string::npos) {
      edits.push_back({at, at + from.size(), to});
      continue;
    }
    const std::optional<GlslMatch> match = findGlslPattern(source, from, shader);
    if (!match) throw Error(catalogue, mistake.name + ": its text is no longer in " + shader);
    // A name the replacement keeps as written must not be one the shader now gives a local of
    // its own ("V" renamed "H", and Blinn-Phong's replacement declaring an H of its own).
    std::set<std::string> taken;
    for (const auto& [name, local] : match->names) taken.insert(local);
    for (const std::string& name : glslNames(to)) {
      if (!match->names.count(name) && taken.count(name)) {
        throw Error(catalogue, mistake.name + ": its replacement uses the name " + name +
                                   ", which " + shader + " now gives one of its own locals");
      }
    }
    edits.push_back({match->begin, match->end, renameGlslNames(to, match->names)});
  }
  return edits;
}

std::string applyEdits(std::vector<MistakeEdit> edits, std::string source,
                       const std::string& shader) {
  // From the last place to the first: each replacement leaves the places before it where they
  // were found.
  std::sort(edits.begin(), edits.end(),
            [](const MistakeEdit& a, const MistakeEdit& b) { return a.begin > b.begin; });
  for (std::size_t i = 0; i < edits.size(); ++i) {
    if (i > 0 && edits[i].end > edits[i - 1].begin) {
      throw Error(shader, "two replacements of the mistake catalogue overlap");
    }
    source.replace(edits[i].begin, edits[i].end - edits[i].begin, edits[i].text);
  }
  return source;
}

std::string applyMistake(const Mistake& mistake, std::string source, const std::string& catalogue,
                         const std::string& shader) {
  std::vector<MistakeEdit> edits = locateMistake(mistake, source, catalogue, shader);
  return applyEdits(std::move(edits), std::move(source), shader);
}

}  // namespace phong
