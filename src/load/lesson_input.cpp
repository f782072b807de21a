#include "load/lesson_input.h"

#include "scene/scene_overrides.h"
#include "util/error.h"

namespace phong {

std::vector<const Scene*> slideTiles(const LessonSlide& slide) {
  if (!slide.variants.empty()) {
    std::vector<const Scene*> tiles;
    for (const Scene& scene : slide.variants) tiles.push_back(&scene);
    return tiles;
  }
  if (slide.compare) return {&slide.scene, &*slide.compare};
  return {&slide.scene};
}

std::vector<LessonSlide> loadLessonSlides(const Lesson& lesson,
                                          std::map<std::string, ModelData>& models,
                                          const LoadOptions& options) {
  std::vector<LessonSlide> slides;
  for (std::size_t i = 0; i < lesson.steps.size(); ++i) {
    const LessonStep& step = lesson.steps[i];
    LessonSlide slide;
    slide.scene = step.scene_path.empty() ? slides.back().scene
                                          : loadInputShared(step.scene_path, models, options);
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
      } catch (const Error& error) {
        throw Error(lesson.path, "steps[" + std::to_string(i) + "].variants: " + error.message());
      }
    }
    slides.push_back(std::move(slide));
  }
  // Comparisons second: a step may be compared with a later one.
  for (std::size_t i = 0; i < lesson.steps.size(); ++i) {
    const std::optional<Comparison>& compare = lesson.steps[i].compare;
    if (!compare) continue;
    LessonSlide& slide = slides[i];
    slide.label = toString(slide.scene.lighting_model);
    if (compare->lighting_model) {
      slide.compare = slide.scene;
      slide.compare->lighting_model = *compare->lighting_model;
      slide.compare_label = toString(*compare->lighting_model);
    } else {
      slide.compare = slides[std::size_t(compare->step)].scene;
      slide.label = "step " + std::to_string(i + 1);
      slide.compare_label = "step " + std::to_string(compare->step + 1) + ": " +
                            lesson.steps[std::size_t(compare->step)].title;
    }
  }
  return slides;
}

}  // namespace phong
