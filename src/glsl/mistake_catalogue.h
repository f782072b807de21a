// The mistake catalogue (shaders/mistakes.json, docs/grading.md): each known mistake is the
// project's phong.frag with texts replaced. Read strictly, every malformed entry named.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace phong {

struct Mistake {
  std::string name, says;
  std::vector<std::pair<std::string, std::string>> replace;  // (from, to), applied in order
};

// Throws phong::Error(file, "mistakes[3].replace[0]: ...") on anything but
// {"mistakes": [{"name", "says", "replace": [[FROM, TO], ...]}, ...]} ("about" and "models"
// allowed), with names that are identifiers, unique, and FROM texts that are not empty.
std::vector<Mistake> parseMistakeCatalogue(const std::string& text, const std::string& file);
std::vector<Mistake> readMistakeCatalogue(const std::string& path);

// The ladder's rungs that are the solution edited (docs/lighting.md, "The ladder"): the
// catalogue's "models", each a list of its mistakes applied in order. The report's code as
// written is the solution with the report's slips; Blinn-Phong, with its half vector.
struct ModelEdits {
  std::vector<Mistake> report_exact, blinn_phong;
};
ModelEdits parseModelEdits(const std::string& text, const std::string& file);
ModelEdits readModelEdits(const std::string& path);

// One replacement placed in a source: [begin, end) becomes `text`.
struct MistakeEdit {
  std::size_t begin = 0, end = 0;
  std::string text;
};

// Where each of the mistake's replacements goes in `source` (as written, else as GLSL whose
// local names were renamed: glsl/glsl_pattern.h). Throws phong::Error(catalogue, "<name>:
// its text is no longer in <shader>") when a FROM text is not there, and when a replacement would
// use a name the shader now gives one of its own locals.
std::vector<MistakeEdit> locateMistake(const Mistake& mistake, const std::string& source,
                                       const std::string& catalogue, const std::string& shader);

// `source` with the edits made (they must not overlap; throws phong::Error(shader, ...) if they
// do): one mistake's, or two mistakes' at once.
std::string applyEdits(std::vector<MistakeEdit> edits, std::string source,
                       const std::string& shader);

// `source` with the mistake's replacements made (locateMistake, then applyEdits).
std::string applyMistake(const Mistake& mistake, std::string source, const std::string& catalogue,
                         const std::string& shader);

}  // namespace phong
