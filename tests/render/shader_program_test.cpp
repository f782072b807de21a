// The GLSL files on llvmpipe: every program in shaders/ builds; the C++ side knows every uniform
// phong.frag declares; compile errors name file and line; a failed reload keeps the old program.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

#include <gtest/gtest.h>

#include "gl/gl.h"
#include "render/phong_uniforms.h"
#include "render/renderer.h"
#include "render/shader_program.h"
#include "scene/scene.h"
#include "support/headless_gl.h"
#include "support/temp_path.h"
#include "util/error.h"
#include "util/paths.h"

namespace phong {
namespace {

// The phong rung's two codes: the corrected model and the report's code as written.
constexpr LightingModel kCorrected{Rung::Phong, Code::Corrected};
constexpr LightingModel kReportExact{Rung::Phong, Code::Report};

namespace fs = std::filesystem;

class ShaderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { context_ = test::makeTestContext(16, 16).release(); }
  static void TearDownTestSuite() { delete context_; }
  static HeadlessContext* context_;
};
HeadlessContext* ShaderTest::context_ = nullptr;

// A copy of shaders/ the test may break.
fs::path copyShaders(const std::string& name) {
  const fs::path dir = test::uniqueTempPath(name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy(shaderDirectory(), dir, fs::copy_options::recursive);  // harness/ too
  return dir;
}

// The whole fragment stage as one file, as courses handed it out before the harness: the
// contract, the harness's lights, the exercise file and the harness's main(), written over
// dir/phong.frag (built without the harness: it has a main() of its own).
void writeWholeStage(const fs::path& dir) {
  std::string whole;
  for (const char* part :
       {"contract.glsl", "harness/lights.glsl", "phong.frag", "harness/main.frag"}) {
    std::ifstream in(dir / part);
    whole += std::string(std::istreambuf_iterator<char>(in), {}) + "\n";
  }
  std::ofstream(dir / "phong.frag") << whole;
}

// Replaces `line` (1-based) of a file with `text`.
void replaceLine(const fs::path& file, int line, const std::string& text) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  lines.at(std::size_t(line - 1)) = text;
  std::ofstream out(file);
  for (const std::string& l : lines) out << l << "\n";
}

int lineOf(const fs::path& file, const std::string& needle) {
  std::ifstream in(file);
  int number = 0;
  for (std::string l; std::getline(in, l);) {
    ++number;
    if (l.find(needle) != std::string::npos) return number;
  }
  return -1;
}

// The two fields as the shader takes them, mapped in one place: the numbers students' files and
// phong.frag test (LIGHTING_MODEL == 4 for Gouraud), as they always were.
TEST(ShaderPreamble, TheModelsTwoFieldsGiveTheShadersNumbers) {
  const std::pair<const char*, const char*> expected[] = {
      {"flat", "REPORT_EXACT 0\n#define LIGHTING_MODEL 3"},
      {"gouraud", "REPORT_EXACT 0\n#define LIGHTING_MODEL 4"},
      {"corrected", "REPORT_EXACT 0\n#define LIGHTING_MODEL 0"},
      {"blinn-phong", "REPORT_EXACT 0\n#define LIGHTING_MODEL 2"},
      {"report-exact", "REPORT_EXACT 1\n#define LIGHTING_MODEL 1"}};
  ASSERT_EQ(lightingLadder().size(), std::size(expected));
  for (std::size_t i = 0; i < std::size(expected); ++i) {
    const LightingModel model = lightingLadder()[i];
    EXPECT_STREQ(toString(model), expected[i].first);
    EXPECT_NE(shaderPreamble(model).find(expected[i].second), std::string::npos)
        << toString(model) << ":\n"
        << shaderPreamble(model);
  }
  EXPECT_THROW(shaderPreamble(LightingModel{Rung::Gouraud, Code::Report}), Error);
}

TEST_F(ShaderTest, EveryProgramInShadersBuildsForBothLightingModels) {
  int programs = 0;
  for (const auto& entry : fs::directory_iterator(shaderDirectory())) {
    if (entry.path().extension() != ".vert") continue;
    fs::path fragment = entry.path();
    fragment.replace_extension(".frag");
    ASSERT_TRUE(fs::exists(fragment)) << entry.path() << " has no .frag";
    for (LightingModel model : {kCorrected, kReportExact}) {
      ShaderVariant compiled_in(model);
      compiled_in.light_count = kMaxLights;   // every slot, with and without each term
      compiled_in.spot_lights = 0x00ff0000u;  // the last eight are spots
      compiled_in.specular_lights = 0x00f0f0f0u;
      for (const ShaderVariant& variant : {ShaderVariant(model), compiled_in}) {
        EXPECT_NO_THROW(buildProgram({entry.path().string(), fragment.string()}, variant))
            << entry.path();
      }
    }
    ++programs;
  }
  EXPECT_GE(programs, 1);
  EXPECT_NO_THROW(checkGlError("building every program"));
}

TEST_F(ShaderTest, EveryActiveUniformOfPhongIsOneTheCppSideSets) {
  for (LightingModel model : {kCorrected, kReportExact, LightingModel{Rung::Gouraud}}) {
    const GlProgram program = buildProgram(phongShaderFiles(shaderDirectory()), model);
    const PhongUniforms uniforms = PhongUniforms::lookUp(program.get(), "phong.frag");
    const std::set<std::string> known(uniforms.names.begin(), uniforms.names.end());
    const std::vector<std::string> active = activeUniformNames(program.get());
    EXPECT_GT(active.size(), 20u);
    for (const std::string& name : active) {
      EXPECT_TRUE(known.count(name))
          << "phong shaders declare '" << name << "', which PhongUniforms never sets";
    }
    // The other way: every slot of the light array is reachable (it was not cut short).
    EXPECT_GE(uniforms.lights[kMaxLights - 1].position, 0);
    EXPECT_GE(uniforms.lights[kMaxLights - 1].cos_cutoff, 0);
    EXPECT_GE(uniforms.lights[kMaxLights - 1].direction, 0);
  }
}

TEST_F(ShaderTest, CompileErrorNamesFileAndLine) {
  const fs::path dir = copyShaders("phong_shader_broken");
  const int line = lineOf(dir / "phong.frag", "vec3 V = normalize(-P);");
  ASSERT_GT(line, 0);
  replaceLine(dir / "phong.frag", line, "  vec3 V = normalize(-Q);");
  try {
    buildProgram(phongShaderFiles(dir.string()), kCorrected);
    FAIL() << "a broken shader built";
  } catch (const Error& error) {
    const std::string what = error.what();
    // A file outside the data folder is named as given (a student's), not shortened.
    EXPECT_EQ(what.rfind(dir.string() + "/phong.frag:" + std::to_string(line) + ": ", 0), 0u)
        << what;
    EXPECT_NE(what.find('Q'), std::string::npos) << what;
  }
  fs::remove_all(dir);
}

// Gouraud compiles phong.frag's functions into the vertex stage, before phong.vert: it builds
// with the lights uniform or compiled in, and an error there names the file and line it is in.
TEST_F(ShaderTest, GouraudsVertexStageBuildsAndNamesTheFileOfAnError) {
  ShaderVariant compiled_in(LightingModel{Rung::Gouraud});
  compiled_in.light_count = kMaxLights;
  compiled_in.spot_lights = 0x00ff0000u;
  compiled_in.specular_lights = 0x00f0f0f0u;
  for (const ShaderVariant& variant : {ShaderVariant(LightingModel{Rung::Gouraud}), compiled_in}) {
    EXPECT_NO_THROW(buildProgram(phongShaderFiles(shaderDirectory()), variant));
  }
  const fs::path dir = copyShaders("phong_shader_gouraud");
  const auto expectError = [&](const std::string& file, int line, const std::string& says) {
    try {
      buildProgram(phongShaderFiles(dir.string()), LightingModel{Rung::Gouraud});
      FAIL() << "a broken shader built";
    } catch (const Error& error) {
      const std::string what = error.what();
      EXPECT_EQ(what.rfind((dir / file).string() + ":" + std::to_string(line) + ": ", 0), 0u)
          << what;
      EXPECT_NE(what.find(says), std::string::npos) << what;
    }
  };
  const int vertex_line = lineOf(dir / "phong.vert", "vTexcoord = aTexcoord;");
  ASSERT_GT(vertex_line, 0);
  replaceLine(dir / "phong.vert", vertex_line, "  vTexcoord = aTexcoordQ;");
  expectError("phong.vert", vertex_line, "aTexcoordQ");
  fs::copy_file(shaderDirectory() + "/phong.vert", dir / "phong.vert",
                fs::copy_options::overwrite_existing);
  // A whole stage with a gouraudVertex() of its own that does not know it is compiled into the
  // vertex stage too: its main()'s dFdx is the vertex stage's error, said of phong.frag.
  writeWholeStage(dir);
  std::ofstream(dir / "phong.frag", std::ios::app)
      << "void gouraudVertex(vec3 P, vec3 N, out vec3 diffuseLight, out vec3 specularLight) {\n"
         "  diffuseLight = shade(P, N, vec3(1.0), vec3(0.0));\n"
         "  specularLight = vec3(0.0);\n"
         "}\n";
  expectError("phong.frag", lineOf(dir / "phong.frag", "dFdx"), "GOURAUD_VERTEX_STAGE defined");
  // Without gouraudVertex() at all: said of phong.frag, not of the phong.vert that calls it.
  const int definition = lineOf(dir / "phong.frag", "void gouraudVertex(");
  ASSERT_GT(definition, 0);
  replaceLine(dir / "phong.frag", definition,
              "void sumAtVertex(vec3 P, vec3 N, out vec3 diffuseLight, out vec3 specularLight) {");
  try {
    buildProgram(phongShaderFiles(dir.string()), LightingModel{Rung::Gouraud});
    FAIL() << "a phong.frag without gouraudVertex built for Gouraud";
  } catch (const Error& error) {
    EXPECT_EQ(std::string(error.what())
                  .rfind((dir / "phong.frag").string() + ": has no gouraudVertex(): ", 0),
              0u)
        << error.what();
  }
  fs::remove_all(dir);
}

// An exercise file (a shade() and its helpers, no main) is built inside the harness: what it
// redeclares of the contract, or a missing shade(), is said of its own line and in words; the
// whole stage (a main() of its own) builds without the harness.
TEST_F(ShaderTest, AnExerciseFileAndAWholeStageBothBuild) {
  const fs::path dir = copyShaders("phong_shader_kinds");
  // shaders/phong.frag is an exercise file, drawn through the harness with the lights uniforms
  // and compiled in: both build.
  for (const int light_count : {-1, 2}) {
    ShaderVariant variant;
    variant.light_count = light_count;
    variant.spot_lights = 2;
    variant.enabled_lights = 3;
    EXPECT_NO_THROW(buildProgram(phongShaderFiles(dir.string()), variant));
  }
  const fs::path exercise = dir / "mine.frag";
  fs::copy_file(dir / "phong.frag", exercise);
  const int use = 1;  // a line of the contract's, copied above the file's own
  replaceLine(exercise, use, "uniform vec3 ambient;");
  try {
    buildProgram({(dir / "phong.vert").string(), exercise.string()}, ShaderVariant());
    FAIL() << "an exercise file that redeclares the contract built";
  } catch (const Error& error) {
    const std::string what = error.what();
    EXPECT_EQ(what.rfind(exercise.string() + ":" + std::to_string(use) + ": ", 0), 0u) << what;
    EXPECT_NE(what.find("contract.glsl declares it"), std::string::npos) << what;
  }
  // A `}` missing at its end breaks the harness's first line after it: said of the file.
  {
    std::ifstream in(shaderDirectory() + "/../tests/students/exercise_correct.frag");
    std::string text(std::istreambuf_iterator<char>(in), {});
    text.erase(text.rfind('}'));
    std::ofstream(exercise) << text;
  }
  try {
    buildProgram({(dir / "phong.vert").string(), exercise.string()}, ShaderVariant());
    FAIL() << "an exercise file without its last } built";
  } catch (const Error& error) {
    const std::string what = error.what();
    EXPECT_EQ(what.rfind(exercise.string() + ": does not build with the harness after it: ", 0), 0u)
        << what;
    EXPECT_NE(what.find("is a `}` missing at the end of your file"), std::string::npos) << what;
  }
  // A main() in a comment is no main(), however long the comment (no regex recursion).
  EXPECT_TRUE(isExerciseFile(std::string("// void main() {}\n/* ") + std::string(1 << 20, 'x') +
                             " */\nvec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke) { return P; }"));
  EXPECT_FALSE(isExerciseFile("void main ( void ) { }"));
  std::ofstream(exercise) << "float helper(float x) { return x; }\n";
  try {
    buildProgram({(dir / "phong.vert").string(), exercise.string()}, ShaderVariant());
    FAIL() << "a file with neither main() nor shade() built";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("has neither main() nor vec3 shade("),
              std::string::npos)
        << error.what();
  }
  writeWholeStage(dir);  // phong.frag: the whole stage, main() and all
  EXPECT_NO_THROW(buildProgram(phongShaderFiles(dir.string()), ShaderVariant()));
  fs::remove_all(dir);
}

// A missing `;` is reported by the driver at the next line's first token: the message names the
// line that lacks it, and what is missing.
TEST_F(ShaderTest, AMissingSemicolonIsNamedAtItsOwnLine) {
  const fs::path dir = copyShaders("phong_shader_semicolon");
  const int line = lineOf(dir / "phong.frag", "vec3 V = normalize(-P);");
  ASSERT_GT(line, 0);
  replaceLine(dir / "phong.frag", line, "  vec3 V = normalize(-P)");
  try {
    buildProgram(phongShaderFiles(dir.string()), kCorrected);
    FAIL() << "a shader without its ; built";
  } catch (const Error& error) {
    const std::string what = error.what();
    EXPECT_EQ(what.rfind(dir.string() + "/phong.frag:" + std::to_string(line) +
                             ": a `;` is missing at the end of this line",
                         0),
              0u)
        << what;
  }
  fs::remove_all(dir);
}

// A student's own `#version 330 core` is what the preamble says: taken, line numbers kept. Any
// other version is refused in one sentence saying what to do, at its line.
TEST_F(ShaderTest, AStudentsVersionLineIsTakenOrRefusedInWords) {
  const fs::path dir = copyShaders("phong_shader_version");
  const fs::path frag = dir / "phong.frag";
  std::string source;
  {
    std::ifstream in(frag);
    source.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto write = [&](const std::string& text) { std::ofstream(frag) << text; };
  write("// a student's header comment\n#version 330 core\n" + source);
  EXPECT_NO_THROW(buildProgram(phongShaderFiles(dir.string()), kCorrected));
  write("#version 450\n" + source);
  try {
    buildProgram(phongShaderFiles(dir.string()), kCorrected);
    FAIL() << "#version 450 built";
  } catch (const Error& error) {
    EXPECT_EQ(std::string(error.what()),
              dir.string() +
                  "/phong.frag:1: remove the `#version 450` line: phong-demo adds `#version 330 "
                  "core` itself");
  }
  fs::remove_all(dir);
}

// A uniform of the contract declared with another type compiles, but the program would set it
// with the wrong call: the renderer refuses it by name and type.
TEST_F(ShaderTest, AUniformOfAnotherTypeIsNamedWithBothTypes) {
  const fs::path dir = copyShaders("phong_shader_uniform_type");
  writeWholeStage(dir);  // a file that declares the contract's uniforms itself
  const int line = lineOf(dir / "phong.frag", "uniform vec3 ambient;");
  ASSERT_GT(line, 0);
  replaceLine(dir / "phong.frag", line, "uniform vec4 ambient;");
  const int use = lineOf(dir / "phong.frag", "color += ambient * Kd;");
  ASSERT_GT(use, 0);
  replaceLine(dir / "phong.frag", use, "  if (useAmbient) color += ambient.rgb * Kd;");
  try {
    Renderer renderer(phongShaderFiles(dir.string()));
    FAIL() << "a vec4 ambient was taken";
  } catch (const Error& error) {
    EXPECT_EQ(std::string(error.what()),
              dir.string() +
                  "/phong.frag: `ambient` is vec4 in your shader; the program sets it as vec3");
  }
  fs::remove_all(dir);
}

// The viewer builds a lesson's next steps ahead (Renderer::prewarm). A program that does not
// build there is not reported there, and not remembered either: the step's own draw then
// compiles it, reports its error once, and falls back to the last program that built.
TEST_F(ShaderTest, APrewarmThatFailsLeavesTheErrorToTheDraw) {
  const fs::path dir = copyShaders("phong_shader_prewarm");
  const int line = lineOf(dir / "phong.frag", "float attenuation(vec3 C, float d) {");
  ASSERT_GT(line, 0);
  replaceLine(dir / "phong.frag", line,
              "#if REPORT_EXACT == 1\nbroken_in_report_exact;\n#endif\n"
              "float attenuation(vec3 C, float d) {");
  Renderer renderer(phongShaderFiles(dir.string()), LightCounts::CompiledIn);  // corrected: builds
  Scene scene;
  scene.lighting_model = kReportExact;
  EXPECT_FALSE(renderer.prewarm(scene, 16, 16));
  std::string error;
  EXPECT_FALSE(renderer.drawOrFallBack(scene, 16, 16, &error));
  EXPECT_NE(error.find("phong.frag:"), std::string::npos) << error;
  EXPECT_FALSE(renderer.drawOrFallBack(scene, 16, 16, &error));
  EXPECT_EQ(error, "") << "said once per variant";
  scene.lighting_model = kCorrected;
  EXPECT_TRUE(renderer.prewarm(scene, 16, 16));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  fs::remove_all(dir);
}

TEST_F(ShaderTest, CompileErrorNamesTheErrorNotAnEarlierWarning) {
  const fs::path dir = copyShaders("phong_shader_warning");
  // An uninitialised variable is a warning on Mesa; the undeclared Q below it is the error.
  const int warning_line = lineOf(dir / "phong.frag", "float attenuation(vec3 C, float d) {");
  ASSERT_GT(warning_line, 0);
  replaceLine(dir / "phong.frag", warning_line,
              "float warnMe() { float q; return q; } float attenuation(vec3 C, float d) {");
  const int error_line = lineOf(dir / "phong.frag", "vec3 V = normalize(-P);");
  replaceLine(dir / "phong.frag", error_line, "  vec3 V = normalize(-Q);");
  try {
    buildProgram(phongShaderFiles(dir.string()), kCorrected);
    FAIL() << "a broken shader built";
  } catch (const Error& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("phong.frag:" + std::to_string(error_line) + ": "), std::string::npos)
        << what;
  }
  fs::remove_all(dir);
}

TEST_F(ShaderTest, FailedReloadKeepsTheLastGoodProgram) {
  const fs::path dir = copyShaders("phong_shader_reload");
  Renderer renderer(dir.string());
  const GLuint good = renderer.program(kCorrected);
  const int line = lineOf(dir / "phong.frag", "vec3 V = normalize(-P);");
  replaceLine(dir / "phong.frag", line, "  vec3 V = normalize(-P) +;");
  const std::string error = renderer.reloadShaders();
  EXPECT_NE(error.find("phong.frag:" + std::to_string(line) + ":"), std::string::npos) << error;
  EXPECT_EQ(renderer.program(kCorrected), good);
  EXPECT_TRUE(glIsProgram(good));

  replaceLine(dir / "phong.frag", line, "  vec3 V = normalize(-P);");
  EXPECT_EQ(renderer.reloadShaders(), "");
  EXPECT_NE(renderer.program(kCorrected), good);
  EXPECT_FALSE(glIsProgram(good)) << "the replaced program must be deleted";
  EXPECT_NO_THROW(checkGlError("reloading"));
  fs::remove_all(dir);
}

// The viewer's case: the scene needs a program not built yet (here a second light) while
// phong.frag is broken. The last good program draws, the error is given once, the failed variant
// is not compiled again before a reload, and the strict draw() still refuses.
TEST_F(ShaderTest, AVariantThatDoesNotBuildFallsBackToTheLastGoodProgram) {
  const fs::path dir = copyShaders("phong_shader_fallback");
  Renderer renderer(dir.string(), LightCounts::CompiledIn);
  Scene one_light;
  one_light.lights = {Light{}};
  std::string error = "not cleared";
  ASSERT_TRUE(renderer.drawOrFallBack(one_light, 16, 16, &error));
  EXPECT_EQ(error, "");
  const GLuint good = renderer.program(one_light);

  const int line = lineOf(dir / "phong.frag", "vec3 V = normalize(-P);");
  replaceLine(dir / "phong.frag", line, "  vec3 V = normalize(-Q);");
  Scene two_lights = one_light;
  two_lights.lights.push_back(Light{});
  two_lights.lighting_model = kReportExact;
  EXPECT_FALSE(renderer.drawOrFallBack(two_lights, 16, 16, &error));
  EXPECT_NE(error.find("phong.frag:" + std::to_string(line) + ":"), std::string::npos) << error;
  EXPECT_FALSE(renderer.drawOrFallBack(two_lights, 16, 16, &error));
  EXPECT_EQ(error, "") << "said again, or compiled again";
  EXPECT_EQ(renderer.currentLightingModel(), kCorrected);  // what drew
  EXPECT_THROW(renderer.draw(two_lights, 16, 16), Error);
  EXPECT_NE(renderer.reloadShaders(), "");
  EXPECT_EQ(renderer.program(one_light), good);
  EXPECT_NO_THROW(checkGlError("falling back"));

  replaceLine(dir / "phong.frag", line, "  vec3 V = normalize(-P);");
  EXPECT_EQ(renderer.reloadShaders(), "");
  EXPECT_TRUE(renderer.drawOrFallBack(two_lights, 16, 16, &error));
  EXPECT_EQ(renderer.currentLightingModel(), kReportExact);
  fs::remove_all(dir);
}

// A reload rebuilds the program in use; every old program is deleted, others built on demand.
TEST_F(ShaderTest, ReloadDeletesEveryOldProgramAndBuildsOthersOnDemand) {
  Renderer renderer(shaderDirectory());
  const GLuint report = renderer.program(kReportExact);
  const GLuint corrected = renderer.program(kCorrected);  // now in use
  ASSERT_EQ(renderer.reloadShaders(), "");
  EXPECT_FALSE(glIsProgram(report) && report != renderer.program(kCorrected));
  EXPECT_FALSE(glIsProgram(corrected) && corrected != renderer.program(kCorrected));
  EXPECT_EQ(renderer.currentLightingModel(), kCorrected);
  EXPECT_NE(renderer.program(kReportExact), 0u);  // built again on demand
}

TEST_F(ShaderTest, RepeatedReloadsDeleteEveryReplacedProgram) {
  Renderer renderer(shaderDirectory());
  std::vector<GLuint> replaced;
  for (int i = 0; i < 50; ++i) {
    replaced.push_back(renderer.program(kCorrected));
    ASSERT_EQ(renderer.reloadShaders(), "");
  }
  // Gone, or handed again to the program now in use: Mesa 25 reuses freed names, Mesa 22 not.
  const GLuint current = renderer.program(kCorrected);
  for (GLuint name : replaced) EXPECT_FALSE(glIsProgram(name) && name != current) << name;
}

TEST(ShaderLog, ParsesDriverLineFormats) {
  int line = 0;
  std::string message;
  ASSERT_TRUE(parseShaderLogLine("0:12(5): error: `Q' undeclared", &line, &message));
  EXPECT_EQ(line, 12);
  EXPECT_EQ(message, "error: `Q' undeclared");
  ASSERT_TRUE(parseShaderLogLine("0(7) : error C1008: undefined variable", &line, &message));
  EXPECT_EQ(line, 7);
  ASSERT_TRUE(parseShaderLogLine("ERROR: 0:3: 'x' : undeclared identifier", &line, &message));
  EXPECT_EQ(line, 3);
  EXPECT_FALSE(parseShaderLogLine("error: linking failed", &line, &message));
}

}  // namespace
}  // namespace phong
