// What grading draws, shared by `grade` (grade/grade.h) and the catalogue's confusion matrix
// (grade/mistake_matrix.h): the cases, and the project's shader with known mistakes made in it.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "glsl/mistake_catalogue.h"
#include "gltf/model_data.h"
#include "grade/variant_folder.h"
#include "image/image.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace phong {

struct GradeJob;

struct GradeCase {
  std::string name;  // the scene file's stem, or the lesson step's "01-<title>"
  std::string file;  // the file it was read from
  Scene scene;
  bool lesson_step = false;  // file is a lesson, not the case's own scene file
};

// The frame suite's scenes where the data folder has them, else assets/scenes.
std::string defaultGradeCases();

// job.cases_dir (or the default) read: a folder of scene files, or a lesson whose every step is a
// case, at the job's size; their models into `models`. Report-exact cases are left out, their
// names in `not_graded`, unless the job asks for them. Cases of another rung of the ladder
// (blinn-phong, flat, sRGB output) are always left out, "name: model" in `other_models`.
// Throws phong::Error.
std::vector<GradeCase> loadGradeCases(const GradeJob& job, std::map<std::string, ModelData>& models,
                                      std::vector<std::string>* not_graded,
                                      std::vector<std::string>* other_models = nullptr);

// Draws scenes with one renderer, uploading a case's model only when it changes.
class CaseDrawer {
 public:
  CaseDrawer(Renderer& renderer, const std::map<std::string, ModelData>& models)
      : renderer_(renderer), models_(models) {}
  ImageRGBA8 draw(const Scene& scene);
  std::vector<std::optional<SurfaceSample>> probe(const Scene& scene);
  Renderer& renderer() { return renderer_; }

 private:
  void upload(const Scene& scene);
  Renderer& renderer_;
  const std::map<std::string, ModelData>& models_;
  std::string uploaded_;  // mesh_path of the model the renderer holds
};

// shaders/phong.frag with catalogue mistakes made in it, each variant written to a private
// temporary folder (removed with this) and built as a Renderer.
class MistakeShaders {
 public:
  MistakeShaders();  // reads the project's shader and shaders/mistakes.json; throws phong::Error
  ~MistakeShaders();
  MistakeShaders(const MistakeShaders&) = delete;
  MistakeShaders& operator=(const MistakeShaders&) = delete;

  const std::vector<Mistake>& catalogue() const { return mistakes_; }
  // The shader with every mistake of `made` in it, in order; nullptr where two of them replace
  // the same text (they cannot be made together).
  std::unique_ptr<Renderer> build(const std::vector<const Mistake*>& made);

 private:
  ShaderFiles project_;
  std::string catalogue_path_, source_;
  std::vector<Mistake> mistakes_;
  VariantFolder folder_;
};

// The report's code as written, as the grader names it beside the catalogue's mistakes.
extern const char kReportExactName[];
extern const char kReportExactSays[];

}  // namespace phong
