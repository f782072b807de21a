#include "headless/render_job.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <future>
#include <map>
#include <memory>

#include "headless/headless_renderer.h"
#include "headless/sequence.h"
#include "headless/slide_render.h"
#include "image/grid_layout.h"
#include "image/image.h"
#include "load/load_input.h"
#include "render/shader_program.h"
#include "scene/lesson.h"
#include "shading/false_colour.h"
#include "slide/lesson_slides.h"
#include "text/burned_text.h"
#include "text/code_view.h"
#include "util/error.h"
#include "util/files.h"
#include "util/paths.h"

namespace phong {
namespace {

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

// One PNG to make: a slide, from a file.
struct Frame {
  std::string input;  // the file it comes from, for messages
  std::string output;
  Slide slide;
};

// Everything the inputs need before GL: scenes, meshes, decoded textures and their mipmaps.
struct PreparedInputs {
  std::vector<Frame> frames;
  std::map<std::string, ModelData> models;  // by mesh path, each loaded once
  // Of several inputs, each that cannot be read or drawn, said in one line: the others are
  // still written (a suite of scenes is not all or nothing when one scene is wrong).
  std::vector<std::string> failed;
};

// The job's command-line changes, on one scene of an input.
void adjust(Scene& scene, const RenderJob& job, const std::string& input) {
  applySceneOverrides(scene, job.overrides, input);
  if (job.map) checkMapSpec(*job.map, scene, input);
  if (job.width > 0) scene.render.width = job.width;
  if (job.height > 0) scene.render.height = job.height;
  if (job.lighting_model) scene.lighting_model = *job.lighting_model;
}

}  // namespace

void addGrid(Slide& slide, const VariantGrid& grid, const std::string& input) {
  const int width = slide.scene.render.width, height = slide.scene.render.height;
  if (!gridFits(grid.tileCount(), width, height)) {
    throw Error(input, std::to_string(width) + "x" + std::to_string(height) + " is too small for " +
                           std::to_string(grid.tileCount()) + " tiles of at least " +
                           std::to_string(kMinTileSide) + " px: give a larger --width/--height");
  }
  for (const SceneVariant& variant : grid.variants) {
    Scene scene = variantScene(slide.scene, variant, input);
    // Tiles of one frame; a variant keeps its own background.
    scene.render.width = width;
    scene.render.height = height;
    slide.variants.push_back(std::move(scene));
    slide.variant_labels.push_back(variant.label);
  }
  slide.difference = grid.difference;
}

void addSplit(Slide& slide, LightingModel right) {
  slide.split_right = slide.scene;
  slide.split_right->lighting_model = right;
  slide.left_label = comparisonLabel(slide.scene.lighting_model, right);
  slide.right_label = comparisonLabel(right, slide.scene.lighting_model);
}

Slide lessonSlide(const Lesson& lesson, int step, Slide written, const RenderJob& job) {
  const LessonStep& step_written = lesson.steps[std::size_t(step)];
  Slide slide;
  slide.scene = std::move(written.scene);
  adjust(slide.scene, job, lesson.path);
  if (job.code && !written.code.empty()) {
    // The code takes a column at the right; the frame, or the grid, the rest.
    slide.code = std::move(written.code);
    slide.code_width = codeColumnWidth(slide.scene.render.width);
    slide.scene.render.width -= slide.code_width;
  }
  if (!step_written.grid.empty()) {
    // The variants' changes over the command line's: a variant says what its tile is about.
    addGrid(slide, step_written.grid, lesson.path);
  } else if (written.split_right) {
    slide.split_right = std::move(written.split_right);
    adjust(*slide.split_right, job, lesson.path);
    // The other model is the comparison itself: --lighting-model sets the left side only.
    // (A step against a step keeps each side's own model, or the command line's.)
    if (step_written.compare->lighting_model) {
      slide.split_right->lighting_model = *step_written.compare->lighting_model;
    }
    slide.split_right->render = slide.scene.render;  // the halves of one image: one size
    slide.left_label = std::move(written.left_label);
    slide.right_label = std::move(written.right_label);
  } else if (!job.grid.empty()) {
    addGrid(slide, job.grid, lesson.path);
  } else if (job.split) {
    addSplit(slide, *job.split);
  }
  if (job.captions) {
    slide.title = std::move(written.title);
    slide.caption = std::move(written.caption);
  }
  return slide;
}

namespace {

// A lesson: one frame per step, DIR/01-<title>.png ...; its comparisons split the frame, its
// variants make a grid.
void addLessonFrames(const RenderJob& job, const std::string& input, PreparedInputs& prepared) {
  if (job.sequence) {
    // What was given is a sequence (--animate): a lesson's steps are its own slides.
    throw Error(input,
                "a lesson is a series of slides, not one scene to animate: render its steps "
                "with --out-dir DIR, or animate one step's scene file");
  }
  if (job.out_dir.empty()) {
    throw Error(input, job.outputs.empty() || job.outputs.front().empty()
                           ? "a lesson makes one PNG per step: give --out-dir DIR"
                           : "a lesson makes one PNG per step: give --out-dir DIR, not -o");
  }
  const Lesson lesson = loadLesson(input);
  std::vector<Slide> slides =
      loadLessonSlides(lesson, prepared.models, job.load,
                       job.code ? StepCodeNeed::Required : StepCodeNeed::Optional);
  for (std::size_t i = 0; i < slides.size(); ++i) {
    Frame frame;
    frame.input = input;
    frame.output = job.out_dir + "/" + stepFileStem(lesson, int(i)) + ".png";
    frame.slide = lessonSlide(lesson, int(i), slides[i], job);
    prepared.frames.push_back(std::move(frame));
  }
}

// Several inputs (not a sequence): each one's own failure is kept, not thrown.
bool eachOnItsOwn(const RenderJob& job) { return job.inputs.size() > 1 && !job.sequence; }

void prepareInput(const RenderJob& job, std::size_t i, PreparedInputs& prepared);

PreparedInputs prepareInputs(const RenderJob& job) {
  PreparedInputs prepared;
  for (std::size_t i = 0; i < job.inputs.size(); ++i) {
    if (!eachOnItsOwn(job)) {
      prepareInput(job, i, prepared);
      continue;
    }
    const std::size_t frames = prepared.frames.size();
    try {
      prepareInput(job, i, prepared);
    } catch (const Error& error) {
      prepared.frames.resize(frames);  // none of its frames (a lesson's steps)
      prepared.failed.push_back(error.what());
    }
  }
  // Two frames of one name would silently overwrite each other.
  std::map<std::string, std::string> input_of;
  for (const Frame& frame : prepared.frames) {
    const auto [it, fresh] = input_of.emplace(frame.output, frame.input);
    if (!fresh) {
      throw Error(frame.input, "writes " + frame.output + ", as " + it->second + " does");
    }
  }
  return prepared;
}

void prepareInput(const RenderJob& job, std::size_t i, PreparedInputs& prepared) {
  {
    const std::string& input = job.inputs[i];
    const auto start = std::chrono::steady_clock::now();
    if (isLessonFile(input)) {
      addLessonFrames(job, input, prepared);
    } else {
      if (job.code) {
        throw Error(input,
                    "--code shows a lesson step's \"code\": this is not a lesson "
                    "(docs/lessons.md)");
      }
      Frame frame;
      frame.input = input;
      frame.output = i < job.outputs.size() ? job.outputs[i] : "";  // a sequence has none
      frame.slide.scene = loadInputShared(input, prepared.models, job.load);
      adjust(frame.slide.scene, job, input);
      if (!job.grid.empty()) {
        addGrid(frame.slide, job.grid, input);
      } else if (job.split) {
        addSplit(frame.slide, *job.split);
      }
      prepared.frames.push_back(std::move(frame));
    }
    if (job.verbose) {
      std::fprintf(stderr,
                   "%s: mesh load %.1f ms (scene, glTF, textures, mipmaps; on a second thread, "
                   "beside context and shader compile)\n",
                   input.c_str(), msSince(start));
    }
  }
}

// Every file an output must not overwrite: the inputs and the models they name.
void refuseOutputsOverInputs(const RenderJob& job, const PreparedInputs& prepared) {
  std::vector<std::string> read = job.inputs;
  for (const Frame& frame : prepared.frames) read.push_back(frame.slide.scene.mesh_path);
  for (const Frame& frame : prepared.frames) refuseOverwritingInputs(frame.output, read);
  if (job.sequence) {
    for (const std::string& output : {job.sequence->video, job.sequence->gif}) {
      if (!output.empty()) refuseOverwritingInputs(output, read);
    }
  }
}

}  // namespace

void runRenderJob(const RenderJob& job) {
  // The inputs are read on a second thread while this one makes the GL context and compiles the
  // shaders: both take tens of milliseconds, and render's whole budget is a few hundred. Nothing
  // is written before every input has been read and checked.
  std::future<PreparedInputs> preparing =
      std::async(std::launch::async, prepareInputs, std::cref(job));
  std::unique_ptr<HeadlessRenderer> headless;
  try {
    headless = std::make_unique<HeadlessRenderer>(job.width > 0 ? job.width : 1,
                                                  job.height > 0 ? job.height : 1, job.headless,
                                                  job.fragment_shader);
  } catch (...) {
    preparing.wait();  // a bad input is the more useful error; report it first
    preparing.get();
    throw;
  }
  // Time this thread would spend waiting: the driver compiles what the first draw of a model
  // without textures needs (a big model is the one whose reading takes longest).
  if (preparing.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
    headless->prewarmBeforeModel(job.lighting_model.value_or(LightingModel{}));
  }
  PreparedInputs prepared = preparing.get();
  refuseOutputsOverInputs(job, prepared);
  // An output folder this run makes is removed again if the run fails: nothing half-made stays.
  MadeFolders made_out_dir("the frames");
  if (!job.out_dir.empty()) made_out_dir.make(job.out_dir);
  if (job.verbose) {
    if (!headless->fallbackNote().empty()) {
      std::fprintf(stderr, "backend: EGL passed over: %s\n", headless->fallbackNote().c_str());
    }
    std::fprintf(stderr, "backend: %s\nGL_RENDERER: %s\nGL_VERSION: %s\n",
                 headless->backendName().c_str(), headless->glRenderer().c_str(),
                 headless->glVersion().c_str());
    // What was drawn with: the frame suite says it, so that a run never tests other shaders
    // than the ones it names.
    std::fprintf(stderr, "data folder: %s\nfragment shader: %s\n", dataDirectory().c_str(),
                 job.fragment_shader.empty()
                     ? phongShaderFiles(shaderDirectory()).fragment_path.c_str()
                     : job.fragment_shader.c_str());
    // llvmpipe compiles GLSL to machine code only at the first draw that uses a program: the
    // compile stage here is the front end, the JIT is in the first scene's draw.
    std::fprintf(stderr, "context: %.1f ms\nshader compile: %.1f ms (GLSL front end)\n",
                 headless->times().context_ms, headless->times().shader_compile_ms);
    if (headless->times().prewarm_ms >= 0) {
      std::fprintf(stderr,
                   "driver code for a model without textures: %.1f ms (compiled while the "
                   "inputs were still being read)\n",
                   headless->times().prewarm_ms);
    }
  }
  for (auto& [mesh_path, model] : prepared.models) {
    headless->adoptModel(mesh_path, std::move(model));
  }
  if (job.sequence) {
    if (prepared.frames.size() != 1) {
      throw Error(job.inputs.front(), "a lesson has several steps: it cannot be a sequence");
    }
    renderSequence(*headless, prepared.frames.front().slide, job);
    made_out_dir.keep();
    return;
  }
  // The PNGs are written together, when every frame is made: a file that cannot be written
  // leaves none of the others. Of several inputs, one that cannot be drawn (its lighting
  // model's program does not build) is said and left out; the others are written.
  StagedFiles pngs;
  for (const Frame& frame : prepared.frames) {
    ImageRGBA8 image;
    try {
      image = renderSlide(*headless, frame.slide, job.map ? &*job.map : nullptr, job.map_legend);
    } catch (const Error& error) {
      if (!eachOnItsOwn(job)) throw;
      prepared.failed.push_back(frame.input + ": not drawn: " + error.what());
      continue;
    }
    const auto start = std::chrono::steady_clock::now();
    pngs.add(frame.output, encodePngChecked(image, frame.output));
    if (job.verbose) {
      const StageTimes& t = headless->times();
      std::fprintf(stderr,
                   "%s: upload %.1f ms, draw %.1f ms (the first includes the driver's JIT of "
                   "the shaders), readback %.1f ms, PNG encode+write %.1f ms -> %s\n",
                   frame.input.c_str(), t.upload_ms, t.draw_ms, t.readback_ms, msSince(start),
                   frame.output.c_str());
    }
  }
  pngs.commit();
  made_out_dir.keep();
  if (!prepared.failed.empty()) {
    for (std::size_t i = 0; i + 1 < prepared.failed.size(); ++i) {
      std::fprintf(stderr, "phong-demo: error: %s\n", prepared.failed[i].c_str());
    }
    throw Error("", prepared.failed.back() + " (" + std::to_string(prepared.failed.size()) +
                        " of " + std::to_string(job.inputs.size()) +
                        " inputs failed, each said; the others were written)");
  }
}

}  // namespace phong
