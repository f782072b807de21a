// The mistake catalogue against a phong.frag whose local variables were renamed since it was
// written: each mistake still applies, and makes the same change it makes to the shader as it
// is (docs/grading.md). The renaming here is the test's own (a regular expression), not the
// matcher's.
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "glsl/glsl_pattern.h"
#include "glsl/mistake_catalogue.h"
#include "render/shader_program.h"
#include "util/error.h"
#include "util/files.h"
#include "util/paths.h"

namespace phong {
namespace {

// Local variables and parameters of shaders/phong.frag (and of the harness's main(), which the
// catalogue patches with it), and new names for them.
const std::vector<std::pair<std::string, std::string>> kRenames = {
    {"Pl", "lightAt"},        {"R", "reflected"}, {"color", "total"},    {"V", "toEye"},
    {"N", "normal"},          {"d", "dist"},      {"C", "coefficients"}, {"cosTheta", "cosAt"},
    {"cosCutoff", "cosEdge"}, {"n", "falloff"},   {"L", "towardsLight"}, {"D", "axis"},
    {"terms", "lit"},         {"light", "lamp"}};

// Every whole word `from` not after a '.' (a field), as a careful editor's rename would.
std::string renamed(std::string text) {
  for (const auto& [from, to] : kRenames) {
    text = std::regex_replace(text, std::regex("(^|[^.\\w])" + from + "\\b"), "$1" + to);
  }
  return text;
}

TEST(MistakeCatalogue, EachMistakeStillAppliesAfterLocalsAreRenamed) {
  const std::string shader = shaderDirectory() + "/phong.frag";
  const std::string catalogue = shaderDirectory() + "/mistakes.json";
  const std::string source =
      wholeFragmentStage(shaderDirectory(), readFileText(shader, kMiB, "shaders"));
  const std::string source_renamed = renamed(source);
  ASSERT_NE(source_renamed, source);
  for (const auto& [from, to] : kRenames) {
    ASSERT_EQ(source_renamed.find(" " + from + " = "), std::string::npos) << from;
  }
  const std::vector<Mistake> mistakes = readMistakeCatalogue(catalogue);
  ASSERT_FALSE(mistakes.empty());
  for (const Mistake& mistake : mistakes) {
    const std::string made = applyMistake(mistake, source, catalogue, shader);
    std::string made_renamed;
    ASSERT_NO_THROW(made_renamed = applyMistake(mistake, source_renamed, catalogue, shader))
        << mistake.name;
    EXPECT_EQ(made_renamed, renamed(made)) << mistake.name;
  }
}

// Two mistakes can be made at once only where their texts do not overlap in the shader as it
// is: the grader's pairs (grade/cases.h) are built from these places.
TEST(MistakeCatalogue, PairsThatTouchTheSameTextOverlap) {
  const std::string shader = shaderDirectory() + "/phong.frag";
  const std::string catalogue = shaderDirectory() + "/mistakes.json";
  const std::string source =
      wholeFragmentStage(shaderDirectory(), readFileText(shader, kMiB, "shaders"));
  const std::vector<Mistake> mistakes = readMistakeCatalogue(catalogue);
  const auto place = [&](const std::string& name) {
    for (const Mistake& m : mistakes) {
      if (m.name == name) return locateMistake(m, source, catalogue, shader).front();
    }
    throw std::logic_error("no mistake " + name);
  };
  const auto overlap = [&](const std::string& a, const std::string& b) {
    const MistakeEdit x = place(a), y = place(b);
    return x.begin < y.end && y.begin < x.end;
  };
  EXPECT_TRUE(overlap("blinn_phong", "specular_times_n_dot_l"));   // the same return line
  EXPECT_TRUE(overlap("fixed_function_spot", "hard_edged_spot"));  // the same line
  EXPECT_FALSE(overlap("blinn_phong", "hard_edged_spot"));
  EXPECT_FALSE(overlap("ambient_without_kd", "attenuation_d_for_d_squared"));
}

// A shader that renamed a local to a name a replacement declares for itself: the mistake is
// refused, not made with the two names captured into one.
TEST(MistakeCatalogue, AReplacementDoesNotCaptureARenamedLocal) {
  const std::string shader = shaderDirectory() + "/phong.frag";
  const std::string catalogue = shaderDirectory() + "/mistakes.json";
  const std::string source = std::regex_replace(readFileText(shader, kMiB, "shaders"),
                                                std::regex("(^|[^.\\w])V\\b"), "$1H");
  for (const Mistake& m : readMistakeCatalogue(catalogue)) {
    if (m.name != "blinn_phong") continue;
    try {
      applyMistake(m, source, catalogue, shader);
      ADD_FAILURE() << "blinn_phong was made on a shader whose V is called H";
    } catch (const Error& error) {
      EXPECT_NE(std::string(error.what()).find("uses the name H"), std::string::npos)
          << error.what();
    }
  }
}

TEST(GlslPattern, NamesOutsideTheLocalsMustBeAsWritten) {
  const std::string source = "in vec3 vNormal;\nvoid f() {\n  vec3 n = normalize(vNormal);\n}\n";
  // vNormalEye is gone and was no local: it could stand for a local, and n is one, but
  // vNormal is a global, so the pattern fits nowhere.
  const auto match = findGlslPattern(source, "vec3 N = normalize(vNormalEye);", "s.frag");
  EXPECT_FALSE(match.has_value());
  // A name the shader uses as a global is matched as written.
  const auto fitting = findGlslPattern(source, "vec3 N = normalize(vNormal);", "s.frag");
  ASSERT_TRUE(fitting.has_value());
  EXPECT_EQ(fitting->names.at("N"), "n");
  EXPECT_EQ(source.substr(fitting->begin, fitting->end - fitting->begin),
            "vec3 n = normalize(vNormal);");
}

TEST(GlslPattern, TwoPlacesThatFitAreSaid) {
  const std::string source =
      "void f(vec3 a, vec3 b) {\n  vec3 x = normalize(a);\n  vec3 y = normalize(b);\n}\n";
  EXPECT_THROW(findGlslPattern(source, "vec3 L = normalize(toLight);", "s.frag"), Error);
}

TEST(GlslPattern, OneNameStandsForOneLocalThroughout) {
  const std::string source = "void f(float a, float b) {\n  float c = a * b;\n}\n";
  // "d * d" needs the same local twice: a * b is not it.
  EXPECT_FALSE(findGlslPattern(source, "float e = d * d;", "s.frag").has_value());
  const std::map<std::string, std::string> names = {{"d", "a"}, {"L", "dir"}};
  EXPECT_EQ(renameGlslNames("return d + light.L + L;", names), "return a + light.L + dir;");
}

}  // namespace
}  // namespace phong
