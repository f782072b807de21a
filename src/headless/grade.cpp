#include "headless/grade.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>

#include <nlohmann/json.hpp>

#include "assets/image_diff.h"
#include "gl/gl.h"
#include "gl/read_pixels.h"
#include "headless/mistake_catalogue.h"
#include "input/lesson_input.h"
#include "input/load_input.h"
#include "render/renderer.h"
#include "scene/lesson.h"
#include "scene/strict_json.h"
#include "util/error.h"
#include "util/files.h"
#include "util/paths.h"
#include "util/text.h"

namespace phong {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

std::vector<std::string> caseFiles(const std::string& folder) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    if (entry.path().extension() == ".json") files.push_back(entry.path().string());
  }
  if (ec) throw Error(folder, "cannot list the cases: " + ec.message());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw Error(folder, "holds no scene files (*.json)");
  return files;
}

struct GradeCase {
  std::string name;  // the scene file's stem, or the lesson step's "01-<title>"
  std::string file;  // the file it was read from
  Scene scene;
};

// `cases` is a folder of scene files, or a lesson whose every step is a case.
std::vector<GradeCase> loadCases(const std::string& cases, const GradeJob& job,
                                 std::map<std::string, ModelData>& models,
                                 std::vector<std::string>* not_graded) {
  const LoadOptions quiet{true, true, -1, false};
  std::vector<GradeCase> out;
  std::error_code ec;
  if (!fs::is_directory(cases, ec) && isLessonFile(cases)) {
    const Lesson lesson = loadLesson(cases);
    std::vector<LessonSlide> slides = loadLessonSlides(lesson, models, quiet);
    for (std::size_t i = 0; i < slides.size(); ++i) {
      out.push_back({stepFileStem(lesson, int(i)), cases, std::move(slides[i].scene)});
    }
  } else {
    if (!fs::is_directory(cases, ec)) {
      throw Error(cases, "is neither a folder of scene files nor a lesson (docs/lessons.md)");
    }
    for (const std::string& file : caseFiles(cases)) {
      out.push_back({fs::path(file).stem().string(), file, loadInputShared(file, models, quiet)});
    }
  }
  for (GradeCase& c : out) {
    c.scene.render.width = job.width;
    c.scene.render.height = job.height;
  }
  if (!job.report_exact_cases) {
    for (const GradeCase& c : out) {
      if (c.scene.lighting_model == LightingModel::ReportExact) not_graded->push_back(c.name);
    }
    out.erase(std::remove_if(out.begin(), out.end(),
                             [](const GradeCase& c) {
                               return c.scene.lighting_model == LightingModel::ReportExact;
                             }),
              out.end());
    if (out.empty()) {
      throw Error(cases,
                  "every case is drawn with the report's code as written; "
                  "--report-exact-cases grades them");
    }
  }
  return out;
}

std::string defaultCases() {
  const std::string suite = dataDirectory() + "/tests/frames/scenes";
  return fs::is_directory(suite) ? suite : dataDirectory() + "/assets/scenes";
}

// On a terminal, one line redrawn in place: which case or mistake is being drawn, so that a
// student's shader that takes minutes (or never ends) shows where it is. Elsewhere, nothing.
class GradeProgress {
 public:
  explicit GradeProgress(const std::function<void(const std::string&)>& tell)
      : terminal_(::isatty(STDERR_FILENO) == 1), tell_(tell) {}
  ~GradeProgress() { clear(); }
  GradeProgress(const GradeProgress&) = delete;
  GradeProgress& operator=(const GradeProgress&) = delete;

  void show(const char* stage, std::size_t done, std::size_t total, const std::string& name) {
    if (tell_) tell_(std::string(stage) + " " + printable(name, false));
    if (!terminal_) return;
    std::fprintf(stderr, "\r\033[Kgrading: %s %zu/%zu (%s)", stage, done + 1, total,
                 printable(name, false).c_str());
    std::fflush(stderr);
    shown_ = true;
  }
  void clear() {
    if (shown_) std::fprintf(stderr, "\r\033[K");
    shown_ = false;
  }

 private:
  bool terminal_;
  const std::function<void(const std::string&)>& tell_;
  bool shown_ = false;
};

ImageRGBA8 draw(Renderer& renderer, const Scene& scene) {
  renderer.draw(scene, scene.render.width, scene.render.height);
  ImageRGBA8 image = readPixels(scene.render.width, scene.render.height);
  checkGlError("grading");
  return image;
}

// The failing cases drawn again by both shaders with one light alone and one term alone: which
// light types and which terms differ, in one sentence ("only spot lights differ, in their
// diffuse term; point and directional lights, and the specular term, match").
// `draw_both` draws a scene with the project's shader and the student's, its model uploaded.
std::string isolateDifference(
    const std::function<std::pair<ImageRGBA8, ImageRGBA8>(const Scene&)>& draw_both,
    const std::vector<Scene>& scenes, const std::vector<std::size_t>& failing,
    const GradeJob& job) {
  // [type][term]: 0 not seen, 1 matches, 2 differs. Terms: diffuse, specular; and the two that
  // need no light (ambient, emissive) under "no light".
  enum Term { kDiffuse, kSpecular, kAmbient, kEmissive, kTerms };
  int seen[3][kTerms] = {};
  bool unlit_seen[kTerms] = {}, unlit_differs[kTerms] = {};
  const auto differs = [&](const Scene& scene) {
    const auto [expected, actual] = draw_both(scene);
    return !compareImages(expected, actual, job.tolerance).passes(job.max_bad_percent);
  };
  for (std::size_t i : failing) {
    const Scene& base = scenes[i];
    for (int term : {kAmbient, kEmissive}) {
      Scene scene = base;
      for (Light& light : scene.lights) light.enabled = false;
      scene.terms = Terms{term == kAmbient, false, false, term == kEmissive};
      if (!(term == kAmbient ? base.terms.ambient : base.terms.emissive)) continue;
      unlit_seen[term] = true;
      unlit_differs[term] = unlit_differs[term] || differs(scene);
    }
    for (std::size_t k = 0; k < base.lights.size(); ++k) {
      if (!base.lights[k].enabled) continue;
      for (int term : {kDiffuse, kSpecular}) {
        if (!(term == kDiffuse ? base.terms.diffuse : base.terms.specular)) continue;
        Scene scene = base;
        for (std::size_t j = 0; j < scene.lights.size(); ++j) scene.lights[j].enabled = j == k;
        scene.terms = Terms{false, term == kDiffuse, term == kSpecular, false};
        int& cell = seen[int(base.lights[k].type)][term];
        cell = std::max(cell, differs(scene) ? 2 : 1);
      }
    }
  }
  const char* type_names[] = {"point", "directional", "spot"};
  const char* term_names[] = {"diffuse", "specular", "ambient", "emissive"};
  std::vector<std::string> differing_types, matching_types, differing_terms, matching_terms;
  for (int type = 0; type < 3; ++type) {
    bool any = false, bad = false;
    for (int term : {kDiffuse, kSpecular}) {
      any = any || seen[type][term] != 0;
      bad = bad || seen[type][term] == 2;
    }
    if (any) (bad ? differing_types : matching_types).push_back(type_names[type]);
  }
  for (int term : {kDiffuse, kSpecular}) {
    bool any = false, bad = false;
    for (int type = 0; type < 3; ++type) {
      any = any || seen[type][term] != 0;
      bad = bad || seen[type][term] == 2;
    }
    if (any) (bad ? differing_terms : matching_terms).push_back(term_names[term]);
  }
  for (int term : {kAmbient, kEmissive}) {
    if (unlit_seen[term]) {
      (unlit_differs[term] ? differing_terms : matching_terms).push_back(term_names[term]);
    }
  }
  const auto list = [](const std::vector<std::string>& words) {
    std::string out;
    for (std::size_t i = 0; i < words.size(); ++i) {
      out += (i == 0 ? "" : i + 1 == words.size() ? " and " : ", ") + words[i];
    }
    return out;
  };
  if (differing_types.empty() && differing_terms.empty()) {
    return "each light and each term alone matches: the difference is in how they add up";
  }
  std::string out;
  if (!differing_types.empty()) {
    out += (matching_types.empty() ? "" : "only ") + list(differing_types) + " lights differ";
  }
  if (!differing_terms.empty()) {
    out += std::string(out.empty() ? "the " : ", in the ") + list(differing_terms) +
           (differing_terms.size() == 1 ? " term" : " terms") + (out.empty() ? " differs" : "");
  }
  std::vector<std::string> matching;
  if (!matching_types.empty()) matching.push_back(list(matching_types) + " lights");
  if (!matching_terms.empty()) {
    matching.push_back("the " + list(matching_terms) +
                       (matching_terms.size() == 1 ? " term" : " terms"));
  }
  if (!matching.empty()) out += "; " + list(matching) + " match";
  return out;
}

}  // namespace

std::vector<std::string> gradeInputs(const GradeJob& job) {
  const std::string shaders = shaderDirectory();
  const ShaderFiles project = phongShaderFiles(shaders);
  const std::string cases = job.cases_dir.empty() ? defaultCases() : job.cases_dir;
  std::vector<std::string> inputs = {job.student, cases, project.vertex_path, project.fragment_path,
                                     shaders + "/mistakes.json"};
  std::error_code ec;
  if (fs::is_directory(cases, ec)) {
    for (const auto& entry : fs::directory_iterator(cases, ec)) {
      if (entry.path().extension() == ".json") inputs.push_back(entry.path().string());
    }
  }
  return inputs;
}

GradeReport gradeShader(const GradeJob& job) {
  const std::string shaders = shaderDirectory();
  const ShaderFiles project = phongShaderFiles(shaders);
  // The cases, their meshes loaded once (each uploaded once per renderer when it changes).
  std::map<std::string, ModelData> models;
  std::vector<std::string> not_graded;
  const std::vector<GradeCase> cases =
      loadCases(job.cases_dir.empty() ? defaultCases() : job.cases_dir, job, models, &not_graded);
  checkReadable(job.student, kMiB, "shader files");

  std::unique_ptr<HeadlessContext> context =
      makeHeadlessContext(job.width, job.height, job.headless);
  Renderer reference(project);
  std::unique_ptr<Renderer> built;
  try {
    built = std::make_unique<Renderer>(ShaderFiles{project.vertex_path, job.student});
  } catch (const Error& error) {
    throw StudentShaderError(error.file(), error.message());
  }
  Renderer& student = *built;

  std::vector<Scene> scenes;
  for (const GradeCase& c : cases) scenes.push_back(c.scene);
  const auto render = [&](Renderer& renderer, const Scene& scene, std::string* uploaded) {
    if (*uploaded != scene.mesh_path) {
      renderer.setModel(models.at(scene.mesh_path));
      *uploaded = scene.mesh_path;
    }
    return draw(renderer, scene);
  };

  GradeReport report;
  report.not_graded = not_graded;
  std::string reference_mesh, student_mesh;
  std::vector<std::size_t> failing;
  std::vector<ImageRGBA8> student_frames(scenes.size());
  GradeProgress progress(job.on_progress);
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    progress.show("case", i, scenes.size(), cases[i].name);
    ImageRGBA8 expected = render(reference, scenes[i], &reference_mesh);
    student_frames[i] = render(student, scenes[i], &student_mesh);
    const ImageDiff diff = compareImages(expected, student_frames[i], job.tolerance);
    CaseGrade grade;
    grade.name = cases[i].name;
    grade.file = cases[i].file;
    grade.passed = diff.passes(job.max_bad_percent);
    grade.bad_pixels = diff.bad_pixels;
    grade.max_difference = diff.max_channel_diff;
    grade.box_x0 = diff.box_x0;
    grade.box_y0 = diff.box_y0;
    grade.box_x1 = diff.box_x1;
    grade.box_y1 = diff.box_y1;
    report.passed += grade.passed;
    if (!grade.passed) failing.push_back(i);
    if (!grade.passed && job.keep_frames) {
      grade.expected = std::move(expected);
      grade.actual = student_frames[i];  // the diagnosis below still needs its own
    }
    report.cases.push_back(std::move(grade));
  }
  report.failing = int(failing.size());
  if (failing.empty()) return report;

  // The known mistakes, rendered for the failing cases only: the catalogue's, then the report's.
  const std::string catalogue = shaders + "/mistakes.json";
  const std::string source = readFileText(project.fragment_path, kMiB, "shader files");
  const fs::path folder = fs::temp_directory_path() / ("phong_grade_" + std::to_string(::getpid()));
  fs::create_directories(folder);
  struct Cleanup {
    fs::path folder;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(folder, ec);
    }
  } cleanup{folder};
  const auto match = [&](Renderer& renderer, bool report_exact, MistakeMatch result) {
    std::string uploaded;
    for (std::size_t i : failing) {
      Scene scene = scenes[i];
      if (report_exact) scene.lighting_model = LightingModel::ReportExact;
      const ImageDiff diff =
          compareImages(render(renderer, scene, &uploaded), student_frames[i], job.tolerance);
      result.matched += diff.passes(job.max_bad_percent);
    }
    if (result.matched > 0) report.matches.push_back(result);
  };
  const std::vector<Mistake> mistakes = readMistakeCatalogue(catalogue);
  for (const Mistake& mistake : mistakes) {
    progress.show("mistake", std::size_t(&mistake - mistakes.data()), mistakes.size(),
                  mistake.name);
    const std::string text = applyMistake(mistake, source, catalogue, project.fragment_path);
    const std::string path = (folder / (mistake.name + ".frag")).string();
    writeFileAtomic(path, std::vector<std::uint8_t>(text.begin(), text.end()));
    Renderer variant(ShaderFiles{project.vertex_path, path});
    match(variant, false, {mistake.name, mistake.says, 0});
  }
  match(reference, true,
        {"report_exact",
         "the report's code as written: d from the eye, N·L unclamped, the directional light "
         "attenuated, the spot without N·L or attenuation and its axis from the eye",
         0});
  std::stable_sort(
      report.matches.begin(), report.matches.end(),
      [](const MistakeMatch& a, const MistakeMatch& b) { return a.matched > b.matched; });
  if (report.matches.empty() || report.matches.front().matched < report.failing) {
    progress.show("isolating", 0, 1, "lights and terms");
    // Fresh upload trackers: the mistakes' draws have moved the reference's model.
    std::string reference_uploaded, student_uploaded;
    report.isolated = isolateDifference(
        [&](const Scene& scene) {
          return std::pair<ImageRGBA8, ImageRGBA8>{render(reference, scene, &reference_uploaded),
                                                   render(student, scene, &student_uploaded)};
        },
        scenes, failing, job);
  }
  return report;
}

std::string changedRegionText(const CaseGrade& c) {
  if (c.box_x1 < 0) return "";
  return "x " + std::to_string(c.box_x0) + ".." + std::to_string(c.box_x1) + ", y " +
         std::to_string(c.box_y0) + ".." + std::to_string(c.box_y1);
}

std::string formatGradeReport(const GradeReport& r) {
  std::string out;
  char line[512];
  int name_width = 28;  // the frame suite's names fit; a lesson's step names may be longer
  for (const CaseGrade& c : r.cases) name_width = std::max(name_width, int(c.name.size()));
  name_width = std::min(name_width, 200);
  std::snprintf(line, sizeof line, "%-*s %-6s %12s %9s  %s\n", name_width, "case", "result",
                "over tol.", "max diff", "where");
  out += line;
  for (const CaseGrade& c : r.cases) {
    const std::string where = changedRegionText(c);
    std::snprintf(line, sizeof line, "%-*s %-6s %12lld %5d/255  %s\n", name_width, c.name.c_str(),
                  c.passed ? "pass" : "FAIL", c.bad_pixels, c.max_difference, where.c_str());
    out += line;
  }
  out += "score: " + std::to_string(r.passed) + "/" + std::to_string(r.cases.size()) + "\n";
  if (!r.not_graded.empty()) {
    out += "not graded: " + std::to_string(r.not_graded.size()) +
           " case(s) drawn with the report's code as written (";
    for (std::size_t i = 0; i < r.not_graded.size(); ++i) {
      out += (i > 0 ? ", " : "") + r.not_graded[i];
    }
    out += "); --report-exact-cases grades them\n";
  }
  const std::vector<std::string> sentences = diagnosisSentences(r);
  for (std::size_t i = 0; i < sentences.size(); ++i) {
    out += std::string(i == 0 ? "diagnosis: " : "     also: ") + sentences[i] + "\n";
  }
  return out;
}

std::vector<std::string> diagnosisSentences(const GradeReport& r) {
  if (r.failing == 0) return {};
  if (r.matches.empty()) {
    std::string out = "no known mistake matches";
    if (!r.isolated.empty())
      return {out + "; drawn one light and one term at a time: " + r.isolated};
    out += "; the failing cases say which terms differ:";
    for (const CaseGrade& c : r.cases) {
      if (!c.passed) out += " " + c.name;
    }
    return {out};
  }
  std::vector<std::string> out;
  for (std::size_t i = 0; i < r.matches.size() && i < 3; ++i) {
    const MistakeMatch& m = r.matches[i];
    out.push_back("your frames match " + m.name + " (" + m.says + ") in " +
                  std::to_string(m.matched) + " of " + std::to_string(r.failing) +
                  " failing cases");
  }
  if (!r.isolated.empty()) out.push_back("drawn one light and one term at a time: " + r.isolated);
  return out;
}

std::string formatGradeReportJson(const GradeReport& r) {
  json cases = json::array();
  for (const CaseGrade& c : r.cases) {
    cases.push_back(
        {{"name", c.name},
         {"passed", c.passed},
         {"bad_pixels", c.bad_pixels},
         {"max_difference", c.max_difference},
         {"changed_region",
          c.box_x1 < 0 ? json(nullptr) : json::array({c.box_x0, c.box_y0, c.box_x1, c.box_y1})}});
  }
  json matches = json::array();
  for (const MistakeMatch& m : r.matches) {
    matches.push_back({{"mistake", m.name}, {"says", m.says}, {"matched", m.matched}});
  }
  const json out = {
      {"score", {r.passed, r.cases.size()}}, {"failing", r.failing},   {"cases", cases},
      {"not_graded", r.not_graded},          {"isolated", r.isolated}, {"diagnosis", matches}};
  return out.dump() + "\n";
}

std::string formatGradeReportJunit(const GradeReport& r) {
  std::string diagnosis = r.matches.empty()
                              ? "no known mistake matches the failing cases"
                              : "your frames match " + r.matches.front().name + " (" +
                                    r.matches.front().says + ") in " +
                                    std::to_string(r.matches.front().matched) + " of " +
                                    std::to_string(r.failing) + " failing cases";
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<testsuite name=\"phong-demo grade\" tests=\"" + std::to_string(r.cases.size()) +
         "\" failures=\"" + std::to_string(r.failing) + "\">\n";
  for (const CaseGrade& c : r.cases) {
    out += "  <testcase classname=\"grade\" name=\"" + markupEscaped(c.name) + "\"";
    if (c.passed) {
      out += "/>\n";
      continue;
    }
    out += ">\n    <failure message=\"" + markupEscaped(diagnosis) + "\">" +
           std::to_string(c.bad_pixels) + " pixels over the tolerance, at most " +
           std::to_string(c.max_difference) + "/255</failure>\n  </testcase>\n";
  }
  return out + "</testsuite>\n";
}

std::string formatGradeReportGradescope(const GradeReport& r) {
  json tests = json::array();
  for (const CaseGrade& c : r.cases) {
    std::string output = c.passed ? "passes"
                                  : std::to_string(c.bad_pixels) +
                                        " pixels over the tolerance, at most " +
                                        std::to_string(c.max_difference) + "/255";
    if (!c.passed && c.box_x1 >= 0) output += ", in " + changedRegionText(c);
    tests.push_back({{"name", c.name},
                     {"score", c.passed ? 1 : 0},
                     {"max_score", 1},
                     {"status", c.passed ? "passed" : "failed"},
                     {"output", output},
                     {"visibility", "visible"}});
  }
  std::string output = "score: " + std::to_string(r.passed) + "/" + std::to_string(r.cases.size());
  for (const std::string& sentence : diagnosisSentences(r)) output += "\n" + sentence;
  if (!r.not_graded.empty()) {
    output += "\nnot graded (the report's code as written): ";
    for (std::size_t i = 0; i < r.not_graded.size(); ++i) {
      output += (i > 0 ? ", " : "") + r.not_graded[i];
    }
  }
  const json out = {{"score", r.passed},       {"max_score", r.cases.size()},   {"output", output},
                    {"visibility", "visible"}, {"stdout_visibility", "hidden"}, {"tests", tests}};
  return out.dump(2) + "\n";
}

std::string formatGradescopeNotGraded(const std::string& why) {
  const json out = {{"score", 0},
                    {"output", why},
                    {"visibility", "visible"},
                    {"stdout_visibility", "hidden"},
                    {"tests", json::array()}};
  return out.dump(2) + "\n";
}

}  // namespace phong
