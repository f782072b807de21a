#include "glsl/glsl_tokens.h"

#include <array>
#include <cctype>

namespace phong {
namespace {

bool nameStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool nameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

constexpr std::array<const char*, 16> kTwoCharacterOperators = {
    ">=", "<=", "==", "!=", "&&", "||", "^^", "+=", "-=", "*=", "/=", "++", "--", "<<", ">>", "%="};

}  // namespace

std::vector<GlslToken> tokenizeGlsl(const std::string& s) {
  std::vector<GlslToken> out;
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (s.compare(i, 2, "//") == 0) {
      while (i < s.size() && s[i] != '\n') ++i;
    } else if (s.compare(i, 2, "/*") == 0) {
      const std::size_t close = s.find("*/", i + 2);
      i = close == std::string::npos ? s.size() : close + 2;
    } else {
      GlslToken t;
      t.begin = i;
      if (nameStart(c)) {
        while (i < s.size() && nameChar(s[i])) ++i;
        t.name = true;
      } else if (std::isdigit(static_cast<unsigned char>(c)) ||
                 (c == '.' && i + 1 < s.size() &&
                  std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
        while (i < s.size() && (nameChar(s[i]) || s[i] == '.')) ++i;
        t.number = true;
      } else {
        ++i;
        for (const char* op : kTwoCharacterOperators) {
          if (s.compare(t.begin, 2, op) == 0) {
            i = t.begin + 2;
            break;
          }
        }
      }
      t.end = i;
      t.text = s.substr(t.begin, t.end - t.begin);
      t.after_dot = t.name && !out.empty() && out.back().text == ".";
      out.push_back(std::move(t));
    }
  }
  return out;
}

std::size_t closingToken(const std::vector<GlslToken>& tokens, std::size_t open) {
  const std::string& o = tokens[open].text;
  const std::string c = o == "(" ? ")" : o == "[" ? "]" : "}";
  int depth = 0;
  for (std::size_t i = open; i < tokens.size(); ++i) {
    if (tokens[i].text == o) ++depth;
    if (tokens[i].text == c && --depth == 0) return i;
  }
  return tokens.size();
}

}  // namespace phong
