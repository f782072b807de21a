// The headless session: a headless context (EGL or OSMesa), the renderer, and a cache of loaded
// models, so that one process can render many scenes (the frame suite) paying for the context and
// shaders once.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "gltf/model_data.h"
#include "image/image.h"
#include "platform/headless_context.h"
#include "scene/scene.h"
#include "shading/false_colour.h"
#include "shading/phong_reference.h"

namespace phong {

class Renderer;

struct StageTimes {
  double context_ms = 0, shader_compile_ms = 0, upload_ms = 0, draw_ms = 0, readback_ms = 0;
  double prewarm_ms = -1;  // prewarmBeforeModel's; -1: not done
};

class HeadlessRenderer {
 public:
  // Context (EGL or OSMesa, as `options` asks) + shaders; throws phong::Error. A
  // `fragment_shader` given is drawn with in place of the data folder's phong.frag (render
  // --shader: a student's file, or the viewer's trial of an edit).
  HeadlessRenderer(int width, int height, const HeadlessOptions& options = {},
                   const std::string& fragment_shader = "");
  // While the inputs are still being read: the driver compiles its code for drawing a model
  // without textures (Renderer::prewarmBeforeModel) into pixel (0, 0) of the context, which the
  // first frame clears.
  void prewarmBeforeModel(LightingModel lighting_model);
  ~HeadlessRenderer();

  // Gives the renderer a model already loaded for `mesh_path`.
  void adoptModel(const std::string& mesh_path, ModelData model);

  // Renders at scene.render.width × height; throws phong::Error on bad meshes or GL errors.
  ImageRGBA8 render(const Scene& scene);

  // The false-colour map drawn on the GPU (Renderer::drawMap), as the viewer shows it; the
  // CPU's, which `render --show` writes, is renderMap (headless/cpu_map.h).
  ImageRGBA8 renderGpuMap(const Scene& scene, const MapSpec& spec);

  // What shade() is given at pixel (x, y) of the scene's frame (the inspector's probe).
  std::optional<SurfaceSample> probeSurface(const Scene& scene, int x, int y);
  // ... and at every pixel, top row first (the false-colour maps).
  std::vector<std::optional<SurfaceSample>> probeSurfaces(const Scene& scene);

  const StageTimes& times() const { return times_; }
  std::string glRenderer() const;
  std::string glVersion() const;
  std::string backendName() const { return context_->backendName(); }
  // Why `auto` passed over EGL for OSMesa; "" when it did not.
  const std::string& fallbackNote() const { return fallback_note_; }

 private:
  void prepare(const Scene& scene);  // the model uploaded, the context at the scene's size

  std::unique_ptr<HeadlessContext> context_;
  std::string fallback_note_;
  std::unique_ptr<Renderer> renderer_;
  std::string uploaded_mesh_;  // mesh_path of the model the renderer holds
  // Shared with the renderer's GpuModel, which may draw from their vectors (gl/static_buffer.h).
  std::map<std::string, std::shared_ptr<const ModelData>> models_;
  StageTimes times_;
};

}  // namespace phong
