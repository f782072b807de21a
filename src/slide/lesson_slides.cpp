#include "slide/lesson_slides.h"

#include <cstdio>

#include "glsl/mistake_catalogue.h"
#include "scene/scene_overrides.h"
#include "shading/false_colour.h"
#include "util/error.h"
#include "util/files.h"
#include "util/text.h"

namespace phong {
namespace {

constexpr std::uint64_t kMaxCodeFileBytes = kMiB;  // a shader, as shader files are read

// A claim's map and region must name what its tile's scene has: said when the lesson is read,
// naming the claim, not when `check` first measures it.
void checkClaim(const StepClaim& claim, const Scene& scene, const std::string& where,
                const std::string& file) {
  const int lights = int(scene.lights.size());
  const auto lightIndex = [&](const std::string& text, const std::string& what) {
    const bool digits = !text.empty() && text.size() <= 2 &&
                        text.find_first_not_of("0123456789") == std::string::npos;
    const int k = digits ? std::stoi(text) : -1;
    if (k < 0 || k >= lights) {
      throw Error(file, where + what + ": the step's scene has no lights[" + text + "] (" +
                            std::to_string(lights) + " lights)");
    }
    return k;
  };
  if (claim.kind == StepClaim::Kind::MapRange) {
    if (claim.map.rfind("distance:", 0) == 0) {
      const int k = lightIndex(claim.map.substr(9), ".map");
      if (scene.lights[std::size_t(k)].type == LightType::Directional) {
        throw Error(file, where + ".map: lights[" + std::to_string(k) +
                              "] is directional: it has no distance");
      }
    } else {
      MapSpec spec;
      try {
        spec = parseMapSpec(claim.map);
        checkMapSpec(spec, scene, file);
      } catch (const Error& error) {
        // A claim takes one map more than render --show: distance:K.
        throw Error(file, where + ".map: " +
                              (spec.text.empty() ? printable(claim.map) + " " + error.message() +
                                                       " (or, in a claim, distance:K: d of light K)"
                                                 : error.message()));
      }
      if (!mapRange(spec)) {
        throw Error(file, where + ".map: " + claim.map +
                              " is shown as colours: it has no values to claim a range of");
      }
    }
  }
  const std::size_t colon = claim.region.find(':');
  if (colon == std::string::npos) return;
  const int k = lightIndex(claim.region.substr(colon + 1),
                           claim.kind == StepClaim::Kind::MapRange ? ".over" : ".where");
  if (claim.region.find("cone") != std::string::npos &&
      scene.lights[std::size_t(k)].type != LightType::Spot) {
    throw Error(file, where + ": " + claim.region + ": lights[" + std::to_string(k) +
                          "] is not a spot: it has no cone");
  }
}

// A step's code as its model draws it: the file with the edits that make that model of it
// (the catalogue beside the file, shaders/mistakes.json's "models"), so that Blinn-Phong's
// lobe is shown as it is drawn, from the one solution.
std::string asModelWrites(const std::string& text, const StepCode& code) {
  if (code.model.empty()) return text;
  const std::string catalogue =
      code.file.substr(0, code.file.find_last_of('/') + 1) + "mistakes.json";
  const ModelEdits models = readModelEdits(catalogue);
  std::string out = text;
  for (const Mistake& edit :
       code.model == "blinn_phong" ? models.blinn_phong : models.report_exact) {
    out = applyMistake(edit, out, catalogue, code.written);
  }
  return out;
}

}  // namespace

std::vector<Slide> loadLessonSlides(const Lesson& lesson, std::map<std::string, ModelData>& models,
                                    const LoadOptions& options, StepCodeNeed need) {
  std::vector<Slide> slides;
  for (std::size_t i = 0; i < lesson.steps.size(); ++i) {
    const LessonStep& step = lesson.steps[i];
    Slide slide;
    slide.title = step.title;
    slide.caption = step.caption;
    if (step.scene_path.empty()) {
      slide.scene = slides.back().scene;
    } else {
      try {
        slide.scene = loadInputShared(step.scene_path, models, options);
      } catch (const Error& error) {
        // The step, the field and the path as resolved: a lesson's paths are relative to it.
        const bool resolved = step.scene_written != step.scene_path;
        throw Error(lesson.path,
                    "steps[" + std::to_string(i) + "].scene: " + step.scene_written +
                        (resolved ? " (" + step.scene_path + ", relative to the lesson's folder)"
                                  : std::string()) +
                        ": " + (error.file() == step.scene_path ? error.message() : error.what()));
      }
    }
    SceneOverrides overrides;
    overrides.sets = step.sets;
    try {
      applySceneOverrides(slide.scene, overrides, lesson.path);
    } catch (const Error& error) {
      throw Error(lesson.path, "steps[" + std::to_string(i) + "].set: " + error.message());
    }
    for (const SceneVariant& variant : step.grid.variants) {
      try {
        slide.variants.push_back(variantScene(slide.scene, variant, lesson.path));
        slide.variant_labels.push_back(variant.label);
      } catch (const Error& error) {
        throw Error(lesson.path, "steps[" + std::to_string(i) + "].variants: " + error.message());
      }
    }
    for (std::size_t k = 0; k < step.code.size(); ++k) {
      const StepCode& code = step.code[k];
      try {
        slide.code.push_back(cutCodeExcerpt(
            asModelWrites(readFileText(code.file, kMaxCodeFileBytes, "code files"), code), code));
      } catch (const Error& error) {
        const Error said(lesson.path, "steps[" + std::to_string(i) + "].code[" + std::to_string(k) +
                                          "]: " + error.what());
        if (need == StepCodeNeed::Required) throw said;
        std::fprintf(stderr, "phong-demo: warning: %s (the step shows the rest)\n", said.what());
      }
    }
    slide.difference = step.grid.difference;
    slides.push_back(std::move(slide));
  }
  // Comparisons second: a step may be compared with a later one.
  for (std::size_t i = 0; i < lesson.steps.size(); ++i) {
    const std::optional<Comparison>& compare = lesson.steps[i].compare;
    if (!compare) continue;
    Slide& slide = slides[i];
    if (compare->lighting_model) {
      slide.split_right = slide.scene;
      slide.split_right->lighting_model = *compare->lighting_model;
      slide.left_label = comparisonLabel(slide.scene.lighting_model, *compare->lighting_model);
      slide.right_label = comparisonLabel(*compare->lighting_model, slide.scene.lighting_model);
    } else {
      slide.split_right = slides[std::size_t(compare->step)].scene;
      slide.left_label = "step " + std::to_string(i + 1);
      slide.right_label = "step " + std::to_string(compare->step + 1) + ": " +
                          lesson.steps[std::size_t(compare->step)].title;
    }
  }
  for (std::size_t i = 0; i < lesson.steps.size(); ++i) {
    const Slide& slide = slides[i];
    for (std::size_t j = 0; j < lesson.steps[i].claims.size(); ++j) {
      const StepClaim& claim = lesson.steps[i].claims[j];
      // The tiles as the claims number them: the variants, the two sides, or the scene.
      std::vector<const Scene*> tiles;
      for (const Scene& variant : slide.variants) tiles.push_back(&variant);
      if (tiles.empty()) tiles.push_back(&slide.scene);
      if (slide.variants.empty() && slide.split_right) tiles.push_back(&*slide.split_right);
      const std::string where =
          "steps[" + std::to_string(i) + "].claims[" + std::to_string(j) + "]";
      for (int t : {claim.a, claim.b}) {
        if (t >= 0 && t < int(tiles.size()))
          checkClaim(claim, *tiles[std::size_t(t)], where, lesson.path);
      }
      if (claim.a < 0) {
        for (const Scene* tile : tiles) checkClaim(claim, *tile, where, lesson.path);
      }
    }
  }
  return slides;
}

}  // namespace phong
