#include "headless/headless_renderer.h"

#include <chrono>

#include "gl/gl.h"
#include "gl/read_pixels.h"
#include "render/renderer.h"
#include "util/error.h"
#include "util/paths.h"

namespace phong {
namespace {

class Stopwatch {
 public:
  double lapMs() {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - start_).count();
    start_ = now;
    return ms;
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace

void HeadlessRenderer::adoptModel(const std::string& mesh_path, ModelData model) {
  models_[mesh_path] = std::make_shared<const ModelData>(std::move(model));
}

HeadlessRenderer::HeadlessRenderer(int width, int height, const HeadlessOptions& options,
                                   const std::string& fragment_shader) {
  Stopwatch watch;
  context_ = makeHeadlessContext(width, height, options, &fallback_note_);
  times_.context_ms = watch.lapMs();
  renderer_ = fragment_shader.empty()
                  ? std::make_unique<Renderer>(shaderDirectory())
                  : std::make_unique<Renderer>(ShaderFiles{
                        phongShaderFiles(shaderDirectory()).vertex_path, fragment_shader});
  times_.shader_compile_ms = watch.lapMs();
}

void HeadlessRenderer::prewarmBeforeModel(LightingModel lighting_model) {
  Stopwatch watch;
  renderer_->prewarmBeforeModel(lighting_model, context_->width(), context_->height());
  glFinish();
  times_.prewarm_ms = watch.lapMs();
}

HeadlessRenderer::~HeadlessRenderer() {
  renderer_.reset();  // GL objects go before their context
}

void HeadlessRenderer::prepare(const Scene& scene) {
  const int width = scene.render.width, height = scene.render.height;
  if (width > context_->maxWidth() || height > context_->maxHeight()) {
    throw Error(context_->backendName(), std::to_string(width) + "x" + std::to_string(height) +
                                             " is beyond what this context can render (at most " +
                                             std::to_string(context_->maxWidth()) + "x" +
                                             std::to_string(context_->maxHeight()) + ")");
  }
  Stopwatch watch;
  // Every file is read before anything is drawn (render_job.cpp reads them all first): a model
  // the session was not given is a caller's mistake, not a file to read in the middle of drawing.
  const auto model = models_.find(scene.mesh_path);
  if (model == models_.end()) {
    throw Error(scene.mesh_path, "was not loaded before drawing (HeadlessRenderer::adoptModel)");
  }
  if (uploaded_mesh_ != scene.mesh_path) {
    renderer_->setModel(model->second);
    uploaded_mesh_ = scene.mesh_path;
  }
  times_.upload_ms = watch.lapMs();
  if (width != context_->width() || height != context_->height()) context_->resize(width, height);
}

std::optional<SurfaceSample> HeadlessRenderer::probeSurface(const Scene& scene, int x, int y) {
  prepare(scene);
  return renderer_->probeSurface(scene, scene.render.width, scene.render.height, x, y);
}

std::vector<std::optional<SurfaceSample>> HeadlessRenderer::probeSurfaces(const Scene& scene) {
  prepare(scene);
  return renderer_->probeSurfaces(scene, scene.render.width, scene.render.height);
}

ImageRGBA8 HeadlessRenderer::render(const Scene& scene) {
  const int width = scene.render.width, height = scene.render.height;
  prepare(scene);
  Stopwatch watch;
  renderer_->draw(scene, width, height);
  glFinish();
  times_.draw_ms = watch.lapMs();
  ImageRGBA8 image = readPixels(width, height);
  checkGlError("drawing the frame");
  times_.readback_ms = watch.lapMs();
  return image;
}

ImageRGBA8 HeadlessRenderer::renderGpuMap(const Scene& scene, const MapSpec& spec) {
  prepare(scene);
  renderer_->drawMap(scene, scene.render.width, scene.render.height, spec);
  glFinish();
  ImageRGBA8 image = readPixels(scene.render.width, scene.render.height);
  checkGlError("drawing the map");
  return image;
}

std::string HeadlessRenderer::glRenderer() const { return glRendererName(); }
std::string HeadlessRenderer::glVersion() const { return glVersionName(); }

}  // namespace phong
