// `phong-demo render` without its command line: scenes or models in, PNGs out, all or nothing.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "headless/cpu_map.h"
#include "load/load_input.h"
#include "platform/headless_context.h"
#include "scene/animation.h"
#include "scene/lesson.h"
#include "scene/scene.h"
#include "scene/scene_overrides.h"
#include "scene/variants.h"
#include "slide/lesson_slides.h"
#include "slide/slide.h"

namespace phong {

// `render --animate`: one input, many frames, to numbered PNGs and/or one video or GIF.
struct SequenceOutputs {
  std::vector<AnimationSpec> specs;
  int frames = 0;
  int fps = 30;
  bool pngs = false;  // DIR/0001.png ... into RenderJob::out_dir
  std::string video;  // MP4 (H.264); "" none
  std::string gif;    // animated GIF; "" none
};

struct RenderJob {
  // Scene files (.json), lessons (.json with "steps": one PNG per step into out_dir, named
  // 01-<title>.png ...) or models (.gltf, .glb).
  std::vector<std::string> inputs;
  std::vector<std::string> outputs;             // one PNG path per input (a lesson's is unused)
  std::string out_dir;                          // made first when not empty (the outputs lie in it)
  int width = 0, height = 0;                    // 0: the scene's own size
  std::optional<LightingModel> lighting_model;  // unset: the scene's own
  LoadOptions load;             // a model's own lights and camera, or the default ones
  SceneOverrides overrides;     // --set, --only-light, --terms, --camera-*: on every input
  HeadlessOptions headless;     // which backend, which EGL device
  std::string fragment_shader;  // --shader: in place of the data folder's phong.frag
  std::optional<MapSpec> map;   // set: the false-colour map instead of the shaded frame
  bool map_legend = true;       // the map's title and colour bar burnt in (--no-legend: not)
  std::optional<SequenceOutputs> sequence;  // set: inputs[0] as a sequence, outputs unused
  std::optional<LightingModel> split;       // set: each frame split, this model on the right half
  VariantGrid grid;  // --variant (and --difference): each frame a grid of these variants
  // A lesson's step title and caption burnt into its PNG; a sequence's what it changes and the
  // frame's values.
  bool captions = false;
  bool code = false;     // a lesson step's "code" in a column beside its frame (text/code_view.h)
  bool verbose = false;  // backend, GL_RENDERER, GL_VERSION and each stage's time on stderr
};

// Reads and checks every input (on a second thread, while the context is made and the shaders
// compile), renders each, then writes every PNG through StagedFiles: nothing is written unless
// everything succeeded, and no output may be one of the inputs or their models. Throws
// phong::Error naming the file.
void runRenderJob(const RenderJob& job);

// A scene (already overridden and sized) as a grid of `grid`'s variants, or split with `right`.
void addGrid(Slide& slide, const VariantGrid& grid, const std::string& input);
void addSplit(Slide& slide, LightingModel right);

// Step `step` of a lesson as `render` draws it under `job`'s options (its overrides, size,
// --split, --captions): what `render --out-dir` writes and `check` measures.
Slide lessonSlide(const Lesson& lesson, int step, Slide written, const RenderJob& job);

}  // namespace phong
