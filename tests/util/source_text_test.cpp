// A shader's bytes as the compiler takes them (util/source_text.h): what editors save is taken,
// lines keep their numbers; binary data, UTF-16 and non-ASCII code are refused with the reason.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "util/error.h"
#include "util/source_text.h"

namespace phong {
namespace {

const std::string kShader = "void main() {\n  // light\n  float x = 1.0;\n}\n";

std::string refusal(const std::string& bytes) {
  try {
    glslSourceText(bytes, "student.frag");
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}

TEST(GlslSourceText, PlainAsciiIsAsItIs) { EXPECT_EQ(glslSourceText(kShader, "s"), kShader); }

TEST(GlslSourceText, AByteOrderMarkIsDropped) {
  EXPECT_EQ(glslSourceText("\xEF\xBB\xBF" + kShader, "s"), kShader);
}

TEST(GlslSourceText, CrlfAndCrLineEndsAreLfAndKeepTheLines) {
  std::string crlf, cr;
  for (const char c : kShader) {
    crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    cr += c == '\n' ? '\r' : c;
  }
  EXPECT_EQ(glslSourceText(crlf, "s"), kShader);
  EXPECT_EQ(glslSourceText(cr, "s"), kShader);
}

TEST(GlslSourceText, NonAsciiInCommentsIsTakenInUtf8AndLatin1) {
  const std::string utf8 = "// direcci\xC3\xB3n\n/* \xC2\xB2 */ float x;\n";
  const std::string latin1 = "// direcci\xF3n\n/* \xB2 */ float x;\n";
  EXPECT_EQ(glslSourceText(utf8, "s"), "// direcci?n\n/* ? */ float x;\n");
  EXPECT_EQ(glslSourceText(latin1, "s"), "// direcci?n\n/* ? */ float x;\n");
  const std::string taken = glslSourceText(utf8, "s");
  EXPECT_EQ(std::count(taken.begin(), taken.end(), '\n'),
            std::count(utf8.begin(), utf8.end(), '\n'));
}

TEST(GlslSourceText, NonAsciiInCodeIsNamedAtItsLineAndColumn) {
  const std::string said = refusal("float a;\n  float \xC3\xA9 = 1.0;\n");
  EXPECT_NE(said.find("student.frag: line 2, column 9: '\xC3\xA9' (U+00E9) is not ASCII"),
            std::string::npos)
      << said;
  const std::string latin1 = refusal("float \xE9;\n");
  EXPECT_NE(latin1.find("line 1, column 7: '\xC3\xA9' (U+00E9)"), std::string::npos) << latin1;
  // After a block comment closes, code again.
  EXPECT_NE(refusal("/* ok \xC3\xA9 */ \xC3\xA9").find("line 1, column 12"), std::string::npos);
}

TEST(GlslSourceText, BinaryAndUtf16AreRefusedAsSuch) {
  EXPECT_NE(refusal(std::string("\x89PNG\r\n\x1a\n\0\0", 10)).find("holds binary data"),
            std::string::npos);
  EXPECT_NE(refusal(std::string("\xFF\xFEv\0o\0i\0d\0", 10)).find("is UTF-16 text"),
            std::string::npos);
  EXPECT_NE(refusal(std::string("\xFE\xFF\0v\0o", 6)).find("is UTF-16 text"), std::string::npos);
}

}  // namespace
}  // namespace phong
