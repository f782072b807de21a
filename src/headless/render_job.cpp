#include "headless/render_job.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <future>
#include <map>
#include <memory>

#include "assets/image.h"
#include "headless/headless_renderer.h"
#include "headless/sequence.h"
#include "input/load_input.h"
#include "util/error.h"
#include "util/files.h"

namespace phong {
namespace {

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

// Everything the inputs need before GL: scenes, meshes, decoded textures and their mipmaps.
struct PreparedInputs {
  std::vector<Scene> scenes;
  std::map<std::string, ModelData> models;  // by mesh path, each loaded once
};

PreparedInputs prepareInputs(const RenderJob& job) {
  PreparedInputs prepared;
  for (const std::string& input : job.inputs) {
    const auto start = std::chrono::steady_clock::now();
    Scene scene = loadInputShared(input, prepared.models, job.load);
    applySceneOverrides(scene, job.overrides, input);
    if (job.map) checkMapSpec(*job.map, scene, input);
    if (job.width > 0) scene.render.width = job.width;
    if (job.height > 0) scene.render.height = job.height;
    if (job.lighting_model) scene.lighting_model = *job.lighting_model;
    if (job.verbose) {
      std::fprintf(stderr,
                   "%s: mesh load %.1f ms (scene, glTF, textures, mipmaps; on a second thread, "
                   "beside context and shader compile)\n",
                   input.c_str(), msSince(start));
    }
    prepared.scenes.push_back(std::move(scene));
  }
  return prepared;
}

// Every file an output must not overwrite: the inputs and the models they name.
void refuseOutputsOverInputs(const RenderJob& job, const PreparedInputs& prepared) {
  std::vector<std::string> read = job.inputs;
  for (const Scene& scene : prepared.scenes) read.push_back(scene.mesh_path);
  for (const std::string& output : job.outputs) refuseOverwritingInputs(output, read);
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
                                                  job.height > 0 ? job.height : 1, job.headless);
  } catch (...) {
    preparing.wait();  // a bad input is the more useful error; report it first
    preparing.get();
    throw;
  }
  PreparedInputs prepared = preparing.get();
  refuseOutputsOverInputs(job, prepared);
  if (!job.out_dir.empty()) {
    std::error_code error;
    std::filesystem::create_directories(job.out_dir, error);
    if (error) throw Error(job.out_dir, "cannot create the output folder: " + error.message());
  }
  if (job.verbose) {
    if (!headless->fallbackNote().empty()) {
      std::fprintf(stderr, "backend: EGL passed over: %s\n", headless->fallbackNote().c_str());
    }
    std::fprintf(stderr, "backend: %s\nGL_RENDERER: %s\nGL_VERSION: %s\n",
                 headless->backendName().c_str(), headless->glRenderer().c_str(),
                 headless->glVersion().c_str());
    // llvmpipe compiles GLSL to machine code only at the first draw that uses a program: the
    // compile stage here is the front end, the JIT is in the first scene's draw.
    std::fprintf(stderr, "context: %.1f ms\nshader compile: %.1f ms (GLSL front end)\n",
                 headless->times().context_ms, headless->times().shader_compile_ms);
  }
  for (auto& [mesh_path, model] : prepared.models) {
    headless->adoptModel(mesh_path, std::move(model));
  }
  if (job.sequence) {
    renderSequence(*headless, prepared.scenes.front(), job);
    return;
  }
  // All or nothing: a failure at the last input leaves no PNG of the first ones either.
  StagedFiles pngs;
  for (std::size_t i = 0; i < prepared.scenes.size(); ++i) {
    const ImageRGBA8 image = job.map ? renderMap(*headless, prepared.scenes[i], *job.map)
                                     : headless->render(prepared.scenes[i]);
    const auto start = std::chrono::steady_clock::now();
    pngs.add(job.outputs[i], encodePngChecked(image, job.outputs[i]));
    if (job.verbose) {
      const StageTimes& t = headless->times();
      std::fprintf(stderr,
                   "%s: upload %.1f ms, draw %.1f ms (the first includes the driver's JIT of "
                   "the shaders), readback %.1f ms, PNG encode+write %.1f ms -> %s\n",
                   job.inputs[i].c_str(), t.upload_ms, t.draw_ms, t.readback_ms, msSince(start),
                   job.outputs[i].c_str());
    }
  }
  pngs.commit();
}

}  // namespace phong
