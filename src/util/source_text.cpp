#include "util/source_text.h"

#include <cstdio>

#include "util/error.h"
#include "util/text.h"

namespace phong {
namespace {

// Control characters no text editor writes (tab, LF, VT, FF and CR aside): a file holding them
// is not text.
bool binaryByte(unsigned char c) { return c == 0 || (c < 0x20 && (c < 0x09 || c > 0x0D)); }

std::string lineEndsAsLf(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\r') {
      out += text[i];
    } else if (i + 1 >= text.size() || text[i + 1] != '\n') {
      out += '\n';  // an old Mac line end; CRLF's CR is dropped
    }
  }
  return out;
}

// How many bytes the character at `at` takes: its UTF-8 sequence, or one Latin-1 byte.
std::size_t characterLength(const std::string& text, std::size_t at, bool utf8) {
  const unsigned char lead = static_cast<unsigned char>(text[at]);
  if (!utf8 || lead < 0x80) return 1;
  return lead < 0xE0 ? 2 : lead < 0xF0 ? 3 : 4;
}

// The character as the terminal shows it (UTF-8), and its code point.
std::string describe(const std::string& text, std::size_t at, std::size_t length, bool utf8) {
  unsigned int code = static_cast<unsigned char>(text[at]);
  std::string shown = text.substr(at, length);
  if (utf8) {
    code = length == 2 ? code & 0x1Fu : length == 3 ? code & 0x0Fu : code & 0x07u;
    for (std::size_t k = 1; k < length; ++k) {
      code = (code << 6) | (static_cast<unsigned char>(text[at + k]) & 0x3Fu);
    }
  } else {
    shown = std::string(1, char(0xC0 | (code >> 6))) + char(0x80 | (code & 0x3F));  // Latin-1
  }
  char text_code[16];
  std::snprintf(text_code, sizeof text_code, "U+%04X", code);
  return "'" + shown + "' (" + text_code + ")";
}

}  // namespace

std::string glslSourceText(const std::string& bytes, const std::string& name) {
  if (bytes.size() >= 2 &&
      ((bytes[0] == '\xFF' && bytes[1] == '\xFE') || (bytes[0] == '\xFE' && bytes[1] == '\xFF'))) {
    throw Error(name, "is UTF-16 text, which GLSL compilers do not read: save it as UTF-8");
  }
  for (const char c : bytes) {
    if (binaryByte(static_cast<unsigned char>(c))) {
      throw Error(name, "is not a GLSL shader: it holds binary data, not text");
    }
  }
  std::string text = bytes.rfind("\xEF\xBB\xBF", 0) == 0 ? bytes.substr(3) : bytes;
  text = lineEndsAsLf(text);
  // Not UTF-8: a Western single-byte encoding (Latin-1, Windows-1252), a byte a character.
  const bool utf8 = validUtf8(text);
  std::string out;
  out.reserve(text.size());
  enum class In { Code, LineComment, BlockComment } in = In::Code;
  int line = 1, column = 1;
  for (std::size_t at = 0; at < text.size();) {
    const char c = text[at];
    const char next = at + 1 < text.size() ? text[at + 1] : '\0';
    if (static_cast<unsigned char>(c) >= 0x80) {
      const std::size_t length = characterLength(text, at, utf8);
      if (in == In::Code) {
        throw Error(name, "line " + std::to_string(line) + ", column " + std::to_string(column) +
                              ": " + describe(text, at, length, utf8) +
                              " is not ASCII: GLSL code is ASCII (a comment may hold any text)");
      }
      out += '?';
      at += length;
      ++column;
      continue;
    }
    if (in == In::Code && c == '/' && next == '/') in = In::LineComment;
    if (in == In::Code && c == '/' && next == '*') {
      in = In::BlockComment;
      out += "/*";
      at += 2;
      column += 2;
      continue;
    }
    if (in == In::BlockComment && c == '*' && next == '/') {
      in = In::Code;
      out += "*/";
      at += 2;
      column += 2;
      continue;
    }
    if (c == '\n') {
      if (in == In::LineComment) in = In::Code;
      ++line;
      column = 0;
    }
    out += c;
    ++at;
    ++column;
  }
  return out;
}

}  // namespace phong
