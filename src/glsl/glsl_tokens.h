// GLSL read as tokens, whitespace and comments apart: what the catalogue's pattern matcher
// (glsl/glsl_pattern.h) and the mutant generator (grade/mutants.h) work on.
#pragma once

#include <string>
#include <vector>

namespace phong {

struct GlslToken {
  std::string text;
  std::size_t begin = 0, end = 0;  // [begin, end) of the source
  bool name = false;               // an identifier or keyword
  bool number = false;             // a literal: 1.0, 1e-3, 0x1F
  bool after_dot = false;          // a struct field or swizzle
};

// Operators of two characters (">=", "&&", "+=", ...) are one token; preprocessor lines are
// read as any other text.
std::vector<GlslToken> tokenizeGlsl(const std::string& source);

// The index of the token that closes the bracket opened at `open` ("(", "[" or "{"); the
// token count when it is never closed.
std::size_t closingToken(const std::vector<GlslToken>& tokens, std::size_t open);

}  // namespace phong
