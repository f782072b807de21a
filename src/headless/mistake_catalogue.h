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
// {"mistakes": [{"name", "says", "replace": [[FROM, TO], ...]}, ...]} ("about" allowed), with
// names that are identifiers, unique, and FROM texts that are not empty.
std::vector<Mistake> parseMistakeCatalogue(const std::string& text, const std::string& file);
std::vector<Mistake> readMistakeCatalogue(const std::string& path);

// `source` with the mistake's replacements made; throws phong::Error(catalogue, "<name>: its
// text is no longer in <shader>") when a FROM text is not there.
std::string applyMistake(const Mistake& mistake, std::string source, const std::string& catalogue,
                         const std::string& shader);

}  // namespace phong
