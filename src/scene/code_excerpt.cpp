#include "scene/code_excerpt.h"

#include <cctype>
#include <regex>
#include <sstream>
#include <tuple>
#include <utility>

#include "util/error.h"

namespace phong {
namespace {

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

bool blank(const std::string& line) { return line.find_first_not_of(" \t") == std::string::npos; }

std::string trimmed(const std::string& line) {
  const std::size_t first = line.find_first_not_of(" \t");
  return first == std::string::npos ? "" : line.substr(first);
}

// [begin, end) of a `// part: NAME` section, or {0, 0}.
std::pair<std::size_t, std::size_t> partSection(const std::vector<std::string>& lines,
                                                const std::string& name) {
  const std::string marker = "// part: ";
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (trimmed(lines[i]) != marker + name) continue;
    std::size_t end = i + 1;
    while (end < lines.size() && trimmed(lines[end]).rfind(marker, 0) != 0) ++end;
    while (end > i + 1 && blank(lines[end - 1])) --end;
    return {i + 1, end};
  }
  return {0, 0};
}

// [begin, end) of the function `name` with the comment lines above it, or {0, 0}.
std::pair<std::size_t, std::size_t> functionSection(const std::vector<std::string>& lines,
                                                    const std::string& name) {
  // A definition at the top level: a return type, the name, its parameters, its body's brace.
  const std::regex signature("^[A-Za-z_][A-Za-z_0-9]*\\s+" + name + "\\s*\\(.*");
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (!std::regex_match(lines[i], signature)) continue;
    int depth = 0;
    bool opened = false;
    std::size_t end = i;
    for (; end < lines.size(); ++end) {
      for (char c : lines[end]) {
        if (c == '{') ++depth, opened = true;
        if (c == '}') --depth;
      }
      if (opened && depth <= 0) break;
      if (!opened && lines[end].find(';') != std::string::npos) break;  // a declaration
    }
    if (!opened || end == lines.size()) continue;
    std::size_t begin = i;
    while (begin > 0 && trimmed(lines[begin - 1]).rfind("//", 0) == 0) --begin;
    return {begin, end + 1};
  }
  return {0, 0};
}

}  // namespace

CodeExcerpt cutCodeExcerpt(const std::string& text, const StepCode& code) {
  const std::vector<std::string> lines = splitLines(text);
  bool is_function = false;
  auto [begin, end] = partSection(lines, code.part);
  if (begin == end) {
    std::tie(begin, end) = functionSection(lines, code.part);
    is_function = true;
  }
  if (begin == end) {
    throw Error(code.written,
                "has no function " + code.part + "() and no `// part: " + code.part + "` section");
  }
  CodeExcerpt out;
  const std::string file_name = code.written.substr(code.written.find_last_of('/') + 1);
  out.title =
      (code.label.empty() ? file_name : code.label) + ": " + code.part + (is_function ? "()" : "");
  out.first_line = int(begin) + 1;
  out.lines.assign(lines.begin() + std::ptrdiff_t(begin), lines.begin() + std::ptrdiff_t(end));
  out.highlighted.assign(out.lines.size(), false);
  for (const std::string& mark : code.highlight) {
    bool found = false;
    for (std::size_t i = 0; i < out.lines.size(); ++i) {
      if (out.lines[i].find(mark) == std::string::npos) continue;
      out.highlighted[i] = found = true;
    }
    if (!found) {
      throw Error(code.written, "no line of " + code.part + " holds `" + mark + "` (highlight)");
    }
  }
  return out;
}

}  // namespace phong
