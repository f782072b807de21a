#include "util/text.h"

namespace phong {

std::string printable(std::string_view text, bool quoted) {
  constexpr std::size_t kMaxShown = 80;
  std::string out = quoted ? "'" : "";
  for (std::size_t i = 0; i < text.size() && i < kMaxShown; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    out += (c < 0x20 || c == 0x7f) ? '?' : char(c);
  }
  if (text.size() > kMaxShown) out += "...";
  return quoted ? out + "'" : out;
}

std::string messageShape(std::string_view text) {
  std::string out;
  char closing = 0;  // inside a quoted or parenthesised part: the character that ends it
  for (const char c : text) {
    if (closing != 0) {
      if (c == closing) closing = 0;
      continue;
    }
    if (c == '(' || c == '\'') {
      closing = c == '(' ? ')' : '\'';
      out += "(…)";
    } else if (c >= '0' && c <= '9') {
      if (out.empty() || out.back() != '#') out += '#';
    } else if (!(c == '.' && !out.empty() && out.back() == '#')) {
      out += c;  // "1.5" is one number
    }
  }
  return out;
}

std::string markupEscaped(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace phong
