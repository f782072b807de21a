#include "glsl/glsl_pattern.h"

#include <set>
#include <vector>

#include "glsl/glsl_tokens.h"
#include "util/error.h"

namespace phong {
namespace {

// The shader's local variables and function parameters: a name declared after a type (GLSL's
// own or a struct of the shader) inside a function body or a parameter list; not a struct's
// field, not a global.
std::set<std::string> localNames(const std::vector<GlslToken>& tokens) {
  std::set<std::string> types = {"void",  "bool",  "int",   "uint",     "float", "double",
                                 "vec2",  "vec3",  "vec4",  "ivec2",    "ivec3", "ivec4",
                                 "bvec2", "bvec3", "bvec4", "uvec2",    "uvec3", "uvec4",
                                 "mat2",  "mat3",  "mat4",  "sampler2D"};
  for (std::size_t i = 0; i + 1 < tokens.size(); ++i) {
    if (tokens[i].text == "struct" && tokens[i + 1].name) types.insert(tokens[i + 1].text);
  }
  std::set<std::string> locals;
  int braces = 0, parens = 0;
  std::vector<int> struct_bodies;  // brace depths that open a struct
  bool struct_next = false;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::string& t = tokens[i].text;
    if (t == "struct") struct_next = true;
    if (t == "{") {
      ++braces;
      if (struct_next) struct_bodies.push_back(braces);
      struct_next = false;
    } else if (t == "}") {
      if (!struct_bodies.empty() && struct_bodies.back() == braces) struct_bodies.pop_back();
      --braces;
    } else if (t == "(") {
      ++parens;
    } else if (t == ")") {
      --parens;
    }
    if (i + 2 >= tokens.size() || !types.count(t) || !tokens[i + 1].name) continue;
    const std::string& next = tokens[i + 2].text;
    const bool declares = next == "=" || next == ";" || next == "," || next == ")" || next == "[";
    const bool in_struct = !struct_bodies.empty();
    if (declares && !in_struct && (braces > 0 || parens > 0)) locals.insert(tokens[i + 1].text);
  }
  return locals;
}

}  // namespace

std::optional<GlslMatch> findGlslPattern(const std::string& source, const std::string& pattern,
                                         const std::string& shader) {
  const std::vector<GlslToken> text = tokenizeGlsl(source), want = tokenizeGlsl(pattern);
  if (want.empty()) return std::nullopt;
  const std::set<std::string> locals = localNames(text);
  std::set<std::string> present;  // names the shader uses, not as a field
  for (const GlslToken& t : text) {
    if (t.name && !t.after_dot) present.insert(t.text);
  }
  // A name of the pattern stands for a local when it is one, or when the shader lost it.
  const auto stands_for_a_local = [&](const GlslToken& t) {
    return t.name && !t.after_dot && (locals.count(t.text) || !present.count(t.text));
  };
  std::optional<GlslMatch> found;
  int places = 0;
  for (std::size_t at = 0; at + want.size() <= text.size(); ++at) {
    GlslMatch match;
    std::set<std::string> taken;
    bool same = true;
    for (std::size_t k = 0; k < want.size() && same; ++k) {
      const GlslToken& w = want[k];
      const GlslToken& s = text[at + k];
      if (stands_for_a_local(w)) {
        if (!s.name || s.after_dot || !locals.count(s.text)) {
          same = false;
        } else if (const auto bound = match.names.find(w.text); bound != match.names.end()) {
          same = bound->second == s.text;
        } else {
          same = taken.insert(s.text).second;  // two names of the pattern are two locals
          match.names[w.text] = s.text;
        }
      } else {
        same = w.text == s.text && w.after_dot == s.after_dot;
      }
    }
    if (!same) continue;
    match.begin = text[at].begin;
    match.end = text[at + want.size() - 1].end;
    if (++places == 1) found = match;
  }
  if (places > 1) {
    throw Error(shader, "the text \"" + pattern.substr(0, 60) + "\" fits " +
                            std::to_string(places) + " places once its local names are set aside");
  }
  return found;
}

std::set<std::string> glslNames(const std::string& text) {
  std::set<std::string> out;
  for (const GlslToken& t : tokenizeGlsl(text)) {
    if (t.name && !t.after_dot) out.insert(t.text);
  }
  return out;
}

std::string renameGlslNames(const std::string& text,
                            const std::map<std::string, std::string>& names) {
  std::string out;
  std::size_t copied = 0;
  for (const GlslToken& t : tokenizeGlsl(text)) {
    const auto renamed = names.find(t.text);
    if (!t.name || t.after_dot || renamed == names.end()) continue;
    out += text.substr(copied, t.begin - copied) + renamed->second;
    copied = t.end;
  }
  return out + text.substr(copied);
}

}  // namespace phong
