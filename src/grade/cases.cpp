#include "grade/cases.h"

#include <unistd.h>

#include <algorithm>

#include "gl/gl.h"
#include "gl/read_pixels.h"
#include "grade/grade.h"
#include "load/load_input.h"
#include "scene/lesson.h"
#include "slide/lesson_slides.h"
#include "util/error.h"
#include "util/files.h"
#include "util/paths.h"

namespace phong {
namespace {

namespace fs = std::filesystem;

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

}  // namespace

const char kReportExactName[] = "report_exact";
const char kReportExactSays[] =
    "the report's code as written: d from the eye, N·L unclamped, the directional light "
    "attenuated, the spot without N·L or attenuation and its axis from the eye";

std::string defaultGradeCases() {
  const std::string suite = dataDirectory() + "/tests/frames/scenes";
  return fs::is_directory(suite) ? suite : dataDirectory() + "/assets/scenes";
}

std::vector<GradeCase> loadGradeCases(const GradeJob& job, std::map<std::string, ModelData>& models,
                                      std::vector<std::string>* not_graded,
                                      std::vector<std::string>* other_models) {
  const std::string cases = job.cases_dir.empty() ? defaultGradeCases() : job.cases_dir;
  const LoadOptions quiet{true, true, -1, false};
  std::vector<GradeCase> out;
  std::error_code ec;
  if (!fs::is_directory(cases, ec) && isLessonFile(cases)) {
    const Lesson lesson = loadLesson(cases);
    std::vector<Slide> slides = loadLessonSlides(lesson, models, quiet, StepCodeNeed::Optional);
    for (std::size_t i = 0; i < slides.size(); ++i) {
      const std::string stem = stepFileStem(lesson, int(i));
      if (slides[i].variants.empty()) {
        out.push_back({stem, cases, std::move(slides[i].scene), true});
        continue;
      }
      // A grid step: each variant in the step's own model is a case ("03-...-2"); a variant in
      // the report's code shows what the exercise asks the student not to write.
      for (std::size_t v = 0; v < slides[i].variants.size(); ++v) {
        Scene& variant = slides[i].variants[v];
        if (variant.lighting_model != slides[i].scene.lighting_model) continue;
        out.push_back({stem + "-" + std::to_string(v + 1), cases, std::move(variant), true});
      }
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
  // The exercise is Phong's sum written linear: a case of another rung of the ladder (Blinn-
  // Phong, flat, sRGB output) is the suite's, not the student's, and never graded.
  const auto other_model = [](const GradeCase& c) {
    return c.scene.lighting_model.rung != Rung::Phong ||
           c.scene.render.encoding != OutputEncoding::Linear;
  };
  for (const GradeCase& c : out) {
    if (!other_model(c) || other_models == nullptr) continue;
    other_models->push_back(c.name + ": " +
                            (c.scene.render.encoding == OutputEncoding::Linear
                                 ? std::string(toString(c.scene.lighting_model))
                                 : std::string(toString(c.scene.lighting_model)) + ", srgb"));
  }
  out.erase(std::remove_if(out.begin(), out.end(), other_model), out.end());
  if (!job.report_exact_cases) {
    const auto report_exact = [](const GradeCase& c) {
      return c.scene.lighting_model.code == Code::Report;
    };
    for (const GradeCase& c : out) {
      if (report_exact(c)) not_graded->push_back(c.name);
    }
    out.erase(std::remove_if(out.begin(), out.end(), report_exact), out.end());
    if (out.empty()) {
      throw Error(cases,
                  "every case is drawn with the report's code as written; "
                  "--report-exact-cases grades them");
    }
  }
  return out;
}

void CaseDrawer::upload(const Scene& scene) {
  if (uploaded_ == scene.mesh_path) return;
  renderer_.setModel(models_.at(scene.mesh_path));
  uploaded_ = scene.mesh_path;
}

ImageRGBA8 CaseDrawer::draw(const Scene& scene) {
  upload(scene);
  renderer_.draw(scene, scene.render.width, scene.render.height);
  ImageRGBA8 image = readPixels(scene.render.width, scene.render.height);
  checkGlError("grading");
  return image;
}

std::vector<std::optional<SurfaceSample>> CaseDrawer::probe(const Scene& scene) {
  upload(scene);
  return renderer_.probeSurfaces(scene, scene.render.width, scene.render.height);
}

MistakeShaders::MistakeShaders()
    : project_(phongShaderFiles(shaderDirectory())),
      catalogue_path_(shaderDirectory() + "/mistakes.json"),
      // The whole stage: a mistake may be in the harness's main() (the normal not renormalised).
      source_(wholeFragmentStage(shaderDirectory(),
                                 readFileText(project_.fragment_path, kMiB, "shader files"))),
      mistakes_(readMistakeCatalogue(catalogue_path_)) {}

MistakeShaders::~MistakeShaders() = default;

std::unique_ptr<Renderer> MistakeShaders::build(const std::vector<const Mistake*>& made) {
  // Every mistake placed in the project's shader as it is (an error there is the catalogue's);
  // two that replace the same text, or overlapping texts, cannot be made together.
  std::vector<MistakeEdit> edits;
  std::string name;
  for (const Mistake* mistake : made) {
    for (MistakeEdit& edit :
         locateMistake(*mistake, source_, catalogue_path_, project_.fragment_path)) {
      for (const MistakeEdit& other : edits) {
        if (edit.begin < other.end && other.begin < edit.end) return nullptr;
      }
      edits.push_back(std::move(edit));
    }
    name += (name.empty() ? "" : "+") + mistake->name;
  }
  const std::string text = applyEdits(std::move(edits), source_, project_.fragment_path);
  return std::make_unique<Renderer>(ShaderFiles{project_.vertex_path, folder_.write(name, text)});
}

}  // namespace phong
