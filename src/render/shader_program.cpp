#include "render/shader_program.h"

#include <algorithm>
#include <cctype>
#include <regex>
#include <sstream>
#include <tuple>
#include <utility>

#include "glsl/mistake_catalogue.h"
#include "util/error.h"
#include "util/files.h"
#include "util/paths.h"
#include "util/source_text.h"
#include "util/text.h"

namespace phong {
namespace {

// A shader is a few kilobytes; a megabyte is a file that is not one.
constexpr std::uint64_t kMaxShaderFileBytes = kMiB;

std::string readText(const std::string& path) {
  // A PNG or an archive handed in for a shader: said so, not "syntax error at line 1"; a BOM,
  // CRLF or a Latin-1 comment: taken (util/source_text.h).
  return glslSourceText(readFileText(path, kMaxShaderFileBytes, "shader files"),
                        shaderDisplayName(path));
}

std::string infoLog(GLuint object, bool is_program) {
  GLint length = 0;
  if (is_program) {
    glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  } else {
    glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  }
  std::string log(std::size_t(length > 0 ? length : 0), '\0');
  if (length > 0) {
    if (is_program) {
      glGetProgramInfoLog(object, length, nullptr, log.data());
    } else {
      glGetShaderInfoLog(object, length, nullptr, log.data());
    }
  }
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

bool isWarning(const std::string& message) {
  return message.rfind("warning", 0) == 0 || message.rfind("WARNING", 0) == 0;
}

// The line a message is about. A missing `;` is reported by the driver at the token after it,
// on the next line ("170: syntax error, unexpected BASIC_TYPE_TOK, expecting ',' or ';'" for a
// `;` missing at the end of line 169): where the line before (blank lines and comments aside)
// does not end a statement, that line is the one, and the message says what is missing.
std::pair<int, std::string> aboutLine(int line, const std::string& message,
                                      const std::string& source) {
  if (message.find("syntax error") == std::string::npos ||
      message.find("expecting") == std::string::npos || message.find("';'") == std::string::npos) {
    return {line, message};
  }
  std::vector<std::string> lines;
  std::istringstream in(source);
  for (std::string text; std::getline(in, text);) lines.push_back(text);
  for (int before = line - 1; before >= 1 && before <= int(lines.size()); --before) {
    std::string text = lines[std::size_t(before - 1)];
    const std::size_t comment = text.find("//");
    if (comment != std::string::npos) text.erase(comment);
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
    if (text.find_first_not_of(" \t") == std::string::npos) continue;  // blank: look further up
    const char last = text.back();
    if (last == ';' || last == '{' || last == '}' || text[text.find_first_not_of(" \t")] == '#') {
      return {line, message};
    }
    const std::string driver = message.rfind("error: ", 0) == 0 ? message.substr(7) : message;
    return {before, "a `;` is missing at the end of this line (the driver: " + driver +
                        ", at line " + std::to_string(line) + ")"};
  }
  return {line, message};
}

// The first error of the driver's log, not its first line: warnings may come before it.
// `line_offset`: the lines of the source before the file's line 1 (those errors are not the
// file's).
[[noreturn]] void throwCompileError(const std::string& path, const std::string& log,
                                    const std::string& source, int line_offset = 0) {
  std::istringstream lines(log);
  std::string line_text;
  int first_line = 0;
  std::string first_message;
  while (std::getline(lines, line_text)) {
    int line = 0;
    std::string message;
    if (!parseShaderLogLine(line_text, &line, &message) || line <= line_offset) continue;
    line -= line_offset;
    if (!isWarning(message)) {
      const auto [about, said] = aboutLine(line, message, source);
      throw Error(shaderDisplayName(path) + ":" + std::to_string(about), said);
    }
    if (first_line == 0) {
      first_line = line;
      first_message = message;
    }
  }
  if (first_line > 0)
    throw Error(shaderDisplayName(path) + ":" + std::to_string(first_line), first_message);
  const auto newline = log.find('\n');
  throw Error(shaderDisplayName(path), log.empty() ? "does not compile" : log.substr(0, newline));
}

// The file's own `#version` line, which the preamble's would make a second one ("#version must
// appear on the first line"): `#version 330` and `#version 330 core`, what the preamble says,
// are blanked (the line numbers stay); any other is refused in words a student can act on.
std::string withoutOwnVersion(std::string text, const std::string& path) {
  std::size_t at = 0;
  while (at < text.size()) {  // skip blank lines and // comments before it
    const std::size_t end = std::min(text.find('\n', at), text.size());
    const std::size_t first = text.find_first_not_of(" \t\r", at);
    if (first >= end) {
      at = end + 1;
      continue;
    }
    if (text.compare(first, 2, "//") == 0) {
      at = end + 1;
      continue;
    }
    if (text.compare(first, 8, "#version") != 0) return text;
    std::string line = text.substr(first, end - first);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    static const std::regex ours(R"(^#version\s+330(\s+core)?$)");
    if (!std::regex_match(line, ours)) {
      const int number = int(std::count(text.begin(), text.begin() + std::ptrdiff_t(first), '\n'));
      throw Error(shaderDisplayName(path) + ":" + std::to_string(number + 1),
                  "remove the `" + line + "` line: phong-demo adds `#version 330 core` itself");
    }
    text.replace(first, end - first, std::string(end - first, ' '));
    return text;
  }
  return text;
}

}  // namespace

namespace {

// `text` with each comment a space, scanned by hand: std::regex recurses once per character it
// matches, and a student's comment may be a megabyte long.
std::string withoutComments(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    if (text.compare(i, 2, "//") == 0) {
      i = std::min(text.find('\n', i), text.size());
      out += ' ';
    } else if (text.compare(i, 2, "/*") == 0) {
      const std::size_t end = text.find("*/", i + 2);
      i = end == std::string::npos ? text.size() : end + 2;
      out += ' ';
    } else {
      out += text[i++];
    }
  }
  return out;
}

}  // namespace

bool isExerciseFile(const std::string& text) {
  static const std::regex defines_main(R"(\bvoid\s+main\s*\(\s*(void\s*)?\))");
  return !std::regex_search(withoutComments(text), defines_main);
}

namespace {

GlShader compileSource(GLenum stage, const std::string& source) {
  GlShader shader(glCreateShader(stage));
  const char* text = source.c_str();
  glShaderSource(shader.get(), 1, &text, nullptr);
  glCompileShader(shader.get());
  return shader;
}

bool compiled(const GlShader& shader) {
  GLint ok = GL_FALSE;
  glGetShaderiv(shader.get(), GL_COMPILE_STATUS, &ok);
  return ok == GL_TRUE;
}

GlShader compileStage(GLenum stage, const std::string& path, const ShaderVariant& variant) {
  const std::string own = withoutOwnVersion(readText(path), path);
  GlShader shader = compileSource(stage, shaderPreamble(variant) + own);
  if (!compiled(shader)) throwCompileError(path, infoLog(shader.get(), false), own);
  return shader;
}

// One file of a stage put together from several, numbered from its own `#line` (Mesa does not
// report the source number of `#line L S`: each part's lines are a range of their own instead).
struct StagePart {
  std::string path;  // as errors name it
  std::string text;
  int first_line;  // the number its line 1 has
};

// An exercise file's stage: the preamble, contract.glsl and harness/lights.glsl, `before` (the
// harness's that must precede the file), the file (its line 1 is line 1), then `after` (what
// calls it: harness/main.frag, or phong.vert for Gouraud's vertex stage). Each part is numbered
// from a range of its own.
std::vector<StagePart> exerciseParts(const std::string& harness_dir, const std::string& path,
                                     const std::string& own, const std::vector<std::string>& before,
                                     const std::vector<std::string>& after) {
  int first_line = 1000001;
  const auto part = [&](const std::string& file) {
    StagePart out{file, withoutOwnVersion(readText(file), file) + "\n", first_line};
    first_line += 1000000;
    return out;
  };
  std::vector<StagePart> parts = {part(harness_dir + "/contract.glsl"),
                                  part(harness_dir + "/harness/lights.glsl")};
  for (const std::string& file : before) parts.push_back(part(file));
  parts.push_back(StagePart{path, own + "\n", 1});
  for (const std::string& file : after) parts.push_back(part(file));
  return parts;
}

// The exercise file as the model draws it: the report's code as written and Blinn-Phong are the
// solution with the mistake catalogue's edits (shaders/mistakes.json, "models"; docs/lighting.md,
// "The ladder"). Gouraud sums the corrected model at its vertices, as the CPU reference does.
// Another file (a student's) is drawn as it is written in every model: a report-exact case then
// asks whether its shade() is the report's, as a whole file's REPORT_EXACT branch would.
std::string asModelDraws(const std::string& own, const std::string& path,
                         const std::string& harness_dir, const LightingModel& model) {
  if (model.rung == Rung::Gouraud || path != harness_dir + "/phong.frag") return own;
  std::vector<Mistake> edits;
  const bool report = model.code == Code::Report, blinn = model.rung == Rung::BlinnPhong;
  if (!report && !blinn) return own;
  const std::string catalogue = harness_dir + "/mistakes.json";
  const ModelEdits models = readModelEdits(catalogue);
  if (report) edits = models.report_exact;
  if (blinn) edits.insert(edits.end(), models.blinn_phong.begin(), models.blinn_phong.end());
  std::string text = own;
  try {
    for (const Mistake& edit : edits) {
      const std::string edited = applyMistake(edit, text, catalogue, path);
      // The same lines: an error's line number stays the file's own.
      if (std::count(edited.begin(), edited.end(), '\n') !=
          std::count(text.begin(), text.end(), '\n'))
        throw Error(catalogue, "models: " + edit.name + " adds or removes a line");
      text = edited;
    }
  } catch (const Error& error) {
    throw Error(shaderDisplayName(path), std::string("cannot be drawn as ") +
                                             (report ? "the report's code" : "Blinn-Phong") +
                                             ": that model is this file with the edits of " +
                                             shaderDisplayName(catalogue) + "'s \"models\", and " +
                                             error.message());
  }
  return text;
}

std::string joinedParts(const ShaderVariant& variant, const std::vector<StagePart>& parts,
                        const std::string& extra_defines) {
  std::string preamble = shaderPreamble(variant);
  preamble.erase(preamble.rfind("#line 1\n"));
  std::string source = preamble + extra_defines;
  for (const StagePart& part : parts) {
    source += "#line " + std::to_string(part.first_line) + "\n" + part.text;
  }
  return source;
}

// The first error of a stage put together from parts, at the part and line it is in. An error
// in the exercise file that redeclares what the contract declares says so.
[[noreturn]] void throwPartsCompileError(const std::vector<StagePart>& parts,
                                         const std::string& log, const std::string& exercise) {
  std::istringstream lines(log);
  for (std::string text; std::getline(lines, text);) {
    int line = 0;
    std::string message;
    if (!parseShaderLogLine(text, &line, &message) || isWarning(message)) continue;
    const StagePart* in = nullptr;  // the part whose range holds the line
    for (const StagePart& part : parts) {
      if (part.first_line <= line && (in == nullptr || part.first_line > in->first_line)) {
        in = &part;
      }
    }
    if (in == nullptr) break;  // the preamble's: not a file's
    const auto [about, said] = aboutLine(line - in->first_line + 1, message, in->text);
    const bool harness = in->path.find("/harness/") != std::string::npos ||
                         (in->path.size() >= 14 &&
                          in->path.compare(in->path.size() - 14, 14, "/contract.glsl") == 0);
    if (harness) {
      // The harness's own lines are right: what breaks them is the file before them (a `}`
      // missing at its end, another shade(), a name of the harness's taken).
      throw Error(shaderDisplayName(exercise),
                  "does not build with the harness after it: " + said + " (at " +
                      shaderDisplayName(in->path) + ":" + std::to_string(about) +
                      "): is a `}` missing at the end of your file, or is your shade() not vec3 "
                      "shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke)? (contract.glsl)");
    }
    std::string hint;
    if (in->path == exercise &&
        (said.find("redeclar") != std::string::npos || said.find("redefin") != std::string::npos ||
         said.find("previously") != std::string::npos ||
         said.find("already") != std::string::npos)) {
      hint = " (contract.glsl declares it before your file: remove the line)";
    }
    throw Error(shaderDisplayName(in->path) + ":" + std::to_string(about), said + hint);
  }
  throw Error(shaderDisplayName(exercise),
              log.empty() ? "does not compile" : log.substr(0, log.find('\n')));
}

// COMPILE_IN_LIGHTS (harness/lights.glsl) where the scene's lights are compiled in and the file
// does not read their masks itself.
std::string exerciseDefines(const ShaderVariant& variant, const std::string& own) {
  static const std::regex reads_masks(R"(\bLIGHT_COUNT\b)");
  return variant.fixedCounts() && !std::regex_search(own, reads_masks)
             ? "#define COMPILE_IN_LIGHTS 1\n"
             : "";
}

GlShader compileExerciseFragment(const ShaderFiles& files, const std::string& own,
                                 const ShaderVariant& variant) {
  static const std::regex defines_shade(R"(\bvec3\s+shade\s*\()");
  if (!std::regex_search(own, defines_shade)) {
    throw Error(shaderDisplayName(files.fragment_path),
                "has neither main() nor vec3 shade(vec3 P, vec3 N, vec3 Kd, vec3 Ke): the "
                "exercise is to write shade() (contract.glsl says what it is given)");
  }
  const std::string harness = parentDirectory(files.vertex_path);
  // (Three searches: std::regex recurses once per character a [\s\S]* between them matches.)
  static const std::regex map_helpers[] = {std::regex(R"(\bvec3\s+toLight\s*\()"),
                                           std::regex(R"(\bfloat\s+lightAttenuation\s*\()"),
                                           std::regex(R"(\bfloat\s+lightSpot\s*\()")};
  if (variant.map != 0 &&
      !std::all_of(std::begin(map_helpers), std::end(map_helpers),
                   [&](const std::regex& r) { return std::regex_search(own, r); })) {
    throw Error(shaderDisplayName(files.fragment_path),
                "has no vec3 toLight(Light, vec3), float lightAttenuation(Light, vec3) and float "
                "lightSpot(Light, vec3): a false-colour map shows what these helpers of the "
                "solution's compute (docs/inspector.md)");
  }
  std::vector<std::string> after;
  if (variant.map != 0) after.push_back(harness + "/harness/maps.glsl");
  after.push_back(harness + "/harness/main.frag");
  const std::vector<StagePart> parts = exerciseParts(
      harness, files.fragment_path,
      asModelDraws(own, files.fragment_path, harness, variant.lighting_model), {}, after);
  GlShader shader =
      compileSource(GL_FRAGMENT_SHADER, joinedParts(variant, parts, exerciseDefines(variant, own)));
  if (!compiled(shader)) {
    throwPartsCompileError(parts, infoLog(shader.get(), false), files.fragment_path);
  }
  return shader;
}

// Gouraud's vertex stage (GOURAUD_VERTEX_STAGE defined): an exercise file's shade(), called by
// harness/gouraud.glsl, then phong.vert; or a whole file's functions, its gouraudVertex() among
// them, then phong.vert numbered on from the file's last line (Mesa does not report the source
// number of `#line L S`): an error names the file and line it is in.
GlShader compileGouraudVertexStage(const ShaderFiles& files, const ShaderVariant& variant) {
  const std::string vertex = withoutOwnVersion(readText(files.vertex_path), files.vertex_path);
  const std::string fragment =
      withoutOwnVersion(readText(files.fragment_path), files.fragment_path) + "\n";
  const int fragment_lines = int(std::count(fragment.begin(), fragment.end(), '\n'));
  if (isExerciseFile(fragment)) {
    // The harness's contract and lights, gouraud.glsl, the file's functions, then phong.vert.
    const std::string harness = parentDirectory(files.vertex_path);
    const std::vector<StagePart> parts =
        exerciseParts(harness, files.fragment_path, fragment, {harness + "/harness/gouraud.glsl"},
                      {files.vertex_path});
    // No COMPILE_IN_LIGHTS: phong.vert's main() fills no compiled-in lights.
    GlShader shader = compileSource(
        GL_VERTEX_SHADER, joinedParts(variant, parts, "#define GOURAUD_VERTEX_STAGE 1\n"));
    if (compiled(shader)) return shader;
    try {
      throwPartsCompileError(parts, infoLog(shader.get(), false), files.fragment_path);
    } catch (const Error& error) {
      throw Error(error.file(), error.message() + " (the Gouraud model's vertex stage)");
    }
  }
  // A whole file of its own (a course's older handout): its gouraudVertex(), which phong.vert
  // calls; without it the driver's error would name phong.vert, a file the student did not touch.
  static const std::regex defines_it(R"(\bvoid\s+gouraudVertex\s*\()");
  if (!std::regex_search(fragment, defines_it)) {
    throw Error(shaderDisplayName(files.fragment_path),
                "has no gouraudVertex(): the Gouraud model sums the light at the vertices with "
                "it, this file compiled into the vertex stage (docs/lighting.md, \"Gouraud\")");
  }
  std::string source = shaderPreamble(variant);
  source.insert(source.rfind("#line 1\n"), "#define GOURAUD_VERTEX_STAGE 1\n");
  GlShader shader = compileSource(GL_VERTEX_SHADER, source + fragment + vertex);
  if (compiled(shader)) return shader;
  const std::string log = infoLog(shader.get(), false);
  bool in_vertex_file = false;  // where the first error is
  std::istringstream lines(log);
  for (std::string text; std::getline(lines, text);) {
    int line = 0;
    std::string message;
    if (parseShaderLogLine(text, &line, &message) && !isWarning(message)) {
      in_vertex_file = line > fragment_lines;
      break;
    }
  }
  try {
    if (in_vertex_file) throwCompileError(files.vertex_path, log, vertex, fragment_lines);
    throwCompileError(files.fragment_path, log, fragment);
  } catch (const Error& error) {
    // A phong.frag of its own (a student's) may not know that Gouraud compiles it twice.
    throw Error(
        error.file(),
        error.message() +
            (in_vertex_file ? " (the Gouraud model's vertex stage)"
                            : " (the Gouraud model compiles this file into the vertex stage too, "
                              "with GOURAUD_VERTEX_STAGE defined: docs/lighting.md, \"Gouraud\")"));
  }
}

}  // namespace

std::string shaderDisplayName(const std::string& path) {
  // The data folder's own shaders as "shaders/phong.frag"; any other file (a student's) as given.
  try {
    const std::string data = dataDirectory() + "/";
    return path.rfind(data, 0) == 0 ? path.substr(data.size()) : path;
  } catch (const Error&) {
    return path;  // no data folder: nothing to shorten against
  }
}

std::string wholeFragmentStage(const std::string& shader_dir, const std::string& exercise_text) {
  std::string whole;
  for (const char* part : {"/contract.glsl", "/harness/lights.glsl"}) {
    whole += readText(shader_dir + part) + "\n";
  }
  return whole + exercise_text + "\n" + readText(shader_dir + "/harness/main.frag");
}

ShaderFiles phongShaderFiles(const std::string& shader_dir) {
  return {shader_dir + "/phong.vert", shader_dir + "/phong.frag"};
}

bool ShaderVariant::operator<(const ShaderVariant& other) const {
  return std::tie(lighting_model, encoding, light_count, spot_lights, directional_lights,
                  specular_lights, enabled_lights, specular_intensity_lights, color_texture,
                  emissive_texture, map) <
         std::tie(other.lighting_model, other.encoding, other.light_count, other.spot_lights,
                  other.directional_lights, other.specular_lights, other.enabled_lights,
                  other.specular_intensity_lights, other.color_texture, other.emissive_texture,
                  other.map);
}

namespace {

// LIGHTING_MODEL: the shader's one number for both fields (the report's code is a Phong model).
int shaderLightingModel(LightingModel model) {
  if (!isDefined(model)) throw Error("lighting_model", lightingModelProblem(model));
  switch (model.rung) {
    case Rung::Flat:
      return 3;
    case Rung::Gouraud:
      return 4;
    case Rung::BlinnPhong:
      return 2;
    case Rung::Phong:
      break;
  }
  return model.code == Code::Report ? 1 : 0;
}

}  // namespace

std::string shaderPreamble(const ShaderVariant& variant) {
#ifdef __EMSCRIPTEN__
  // The web edition's WebGL 2: the same sources as GLSL ES 3.00, floats and ints at full
  // precision as on the desktop (the difference is these lines only: docs/web.md).
  std::string text = "#version 300 es\nprecision highp float;\nprecision highp int;\n";
#else
  std::string text = "#version 330 core\n";
#endif
  text += "#define MAX_LIGHTS " + std::to_string(kMaxLights) + "\n";
  text += std::string("#define REPORT_EXACT ") +
          (variant.lighting_model.code == Code::Report ? "1" : "0") + "\n";
  text += "#define LIGHTING_MODEL " + std::to_string(shaderLightingModel(variant.lighting_model)) +
          "\n";
  if (variant.encoding == OutputEncoding::Srgb) text += "#define SRGB_OUTPUT 1\n";
  if (variant.fixedCounts()) {
    text += "#define LIGHT_COUNT " + std::to_string(variant.light_count) + "\n";
    text += "#define SPOT_LIGHTS " + std::to_string(variant.spot_lights) + "\n";
    text += "#define DIRECTIONAL_LIGHTS " + std::to_string(variant.directional_lights) + "\n";
    text += "#define SPECULAR_LIGHTS " + std::to_string(variant.specular_lights) + "\n";
    text += "#define SPECULAR_INTENSITY_LIGHTS " +
            std::to_string(variant.specular_intensity_lights) + "\n";
    text += "#define ENABLED_LIGHTS " + std::to_string(variant.enabled_lights) + "\n";
    if (!variant.color_texture) text += "#define NO_COLOR_TEXTURE 1\n";
    if (!variant.emissive_texture) text += "#define NO_EMISSIVE_TEXTURE 1\n";
  }
  if (variant.map != 0) text += "#define SHOW_MAP " + std::to_string(variant.map) + "\n";
  return text + "#line 1\n";
}

GlProgram buildProgram(const ShaderFiles& files, const ShaderVariant& variant) {
  // The fragment stage first: an error in phong.frag is its own, also under Gouraud.
  const std::string own = withoutOwnVersion(readText(files.fragment_path), files.fragment_path);
  const GlShader fragment = isExerciseFile(own)
                                ? compileExerciseFragment(files, own, variant)
                                : compileStage(GL_FRAGMENT_SHADER, files.fragment_path, variant);
  const GlShader vertex = variant.lighting_model.rung == Rung::Gouraud
                              ? compileGouraudVertexStage(files, variant)
                              : compileStage(GL_VERTEX_SHADER, files.vertex_path, variant);
  GlProgram program(glCreateProgram());
  glAttachShader(program.get(), vertex.get());
  glAttachShader(program.get(), fragment.get());
  glLinkProgram(program.get());
  GLint ok = GL_FALSE;
  glGetProgramiv(program.get(), GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = infoLog(program.get(), true);
    throw Error(shaderDisplayName(files.fragment_path),
                "does not link: " + log.substr(0, log.find('\n')));
  }
  glDetachShader(program.get(), vertex.get());
  glDetachShader(program.get(), fragment.get());
  return program;
}

ReloadableProgram::ReloadableProgram(const std::string& shader_dir, const std::string& name,
                                     std::string uniform_name)
    : files_{shader_dir + "/" + name + ".vert", shader_dir + "/" + name + ".frag"},
      uniform_name_(std::move(uniform_name)),
      program_(buildProgram(files_, ShaderVariant())),
      uniform_(glGetUniformLocation(program_.get(), uniform_name_.c_str())) {}

std::string ReloadableProgram::reload() {
  try {
    GlProgram rebuilt = buildProgram(files_, ShaderVariant());
    uniform_ = glGetUniformLocation(rebuilt.get(), uniform_name_.c_str());
    program_ = std::move(rebuilt);  // the old program is deleted here, exactly once
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}

std::vector<std::pair<std::string, GLenum>> activeUniforms(GLuint program) {
  GLint count = 0;
  glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &count);
  std::vector<std::pair<std::string, GLenum>> uniforms;
  for (GLint i = 0; i < count; ++i) {
    char name[256];
    GLsizei length = 0;
    GLint size = 0;
    GLenum type = 0;
    glGetActiveUniform(program, GLuint(i), sizeof name, &length, &size, &type, name);
    uniforms.emplace_back(std::string(name, std::size_t(length)), type);
  }
  return uniforms;
}

std::vector<std::string> activeUniformNames(GLuint program) {
  std::vector<std::string> names;
  for (const auto& uniform : activeUniforms(program)) names.push_back(uniform.first);
  return names;
}

bool parseShaderLogLine(const std::string& log_line, int* line, std::string* message) {
  // Mesa: "0:12(5): error: ..."; NVIDIA: "0(12) : error C0000: ..."; others: "ERROR: 0:12: ...".
  static const std::regex mesa(R"(^\s*\d+:(\d+)\(\d+\):\s*(.*)$)");
  static const std::regex nvidia(R"(^\s*\d+\((\d+)\)\s*:\s*(.*)$)");
  static const std::regex generic(R"(^\s*(?:ERROR|WARNING):\s*\d+:(\d+):\s*(.*)$)");
  std::smatch match;
  if (std::regex_match(log_line, match, mesa) || std::regex_match(log_line, match, nvidia) ||
      std::regex_match(log_line, match, generic)) {
    *line = std::stoi(match[1]);
    *message = match[2];
    return true;
  }
  return false;
}

}  // namespace phong
