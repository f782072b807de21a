// Finding a catalogue mistake's text in phong.frag when the shader's local variables have been
// renamed since the catalogue was written (docs/grading.md, "Adding a known mistake"). Both are
// read as GLSL tokens (whitespace and comments apart); a name of the catalogue's text that is a
// local variable or parameter of the shader, or that the shader no longer has at all, stands for
// whichever local variable sits in its place, the same one wherever it recurs. Everything else
// (uniforms, functions, struct fields after '.', keywords, numbers) must be as written.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>

namespace phong {

struct GlslMatch {
  std::size_t begin = 0, end = 0;            // the span of the source it covers
  std::map<std::string, std::string> names;  // the catalogue's name → the shader's
};

// The one place `pattern` matches in `source`; nothing when it matches nowhere. Throws
// phong::Error(shader, ...) when it matches in more than one place.
std::optional<GlslMatch> findGlslPattern(const std::string& source, const std::string& pattern,
                                         const std::string& shader);

// The names `text` uses, fields (after a '.') apart.
std::set<std::string> glslNames(const std::string& text);

// `text` with each name of `names` (not after a '.') replaced by what it stands for.
std::string renameGlslNames(const std::string& text,
                            const std::map<std::string, std::string>& names);

}  // namespace phong
