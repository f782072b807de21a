#include "viewer/scene_view.h"

#include <algorithm>
#include <cstdio>

#include "gl/gl.h"
#include "image/grid_layout.h"
#include "render/shader_program.h"
#include "scene/lesson.h"
#include "shading/false_colour.h"
#include "util/error.h"
#include "util/paths.h"
#include "viewer/frame_capture.h"
#include "viewer/view_regions.h"
#include "viewer/viewer_state.h"

namespace phong {

SceneView::SceneView(const std::string& shader, ModelData model, const std::string& mesh_path)
    // Many frames of one scene: the light counts compiled in make each frame about twice as
    // fast. A student's own file (--shader) in place of phong.frag.
    : renderer_(shader.empty()
                    ? std::make_unique<Renderer>(shaderDirectory(), LightCounts::CompiledIn)
                    : std::make_unique<Renderer>(
                          ShaderFiles{phongShaderFiles(shaderDirectory()).vertex_path, shader},
                          LightCounts::CompiledIn)) {
  setModel(std::move(model), mesh_path);
}

namespace {

void addWarnings(const std::string& mesh_path, const ModelData& model,
                 std::vector<std::string>& out) {
  const std::string file = mesh_path.substr(mesh_path.find_last_of('/') + 1);
  for (const std::string& warning : model.warnings) out.push_back(file + ": " + warning);
}

}  // namespace

void SceneView::setModel(ModelData model, const std::string& mesh_path) {
  model_radius_ = std::max(model.bounds.radius(), 1e-3f);
  file_warnings_.clear();
  addWarnings(mesh_path, model, file_warnings_);
  // Shared, not copied: where the driver reads our memory (llvmpipe), it reads these vectors.
  renderer_->setModel(std::make_shared<const ModelData>(std::move(model)));
  uploaded_mesh_ = mesh_path;
  models_.clear();
}

void SceneView::setModels(std::map<std::string, ModelData> models) {
  models_ = std::move(models);
  file_warnings_.clear();
  for (const auto& [path, model] : models_) addWarnings(path, model, file_warnings_);
  uploaded_mesh_.clear();  // uploaded again from the new models
  warm_steps_.clear();     // other steps, perhaps other lights
}

void SceneView::useModelOf(const Scene& scene) {
  if (scene.mesh_path == uploaded_mesh_) return;
  const auto found = models_.find(scene.mesh_path);
  if (found == models_.end()) return;  // not a lesson: the one model was uploaded at start
  renderer_->setModel(found->second);
  uploaded_mesh_ = scene.mesh_path;
}

const ImageRGBA8& SceneView::differenceOf(const Scene& a, const Scene& b, int width, int height,
                                          const MapSpec* map) {
  const std::string map_text = map != nullptr ? map->text : "";
  if (!difference_ || difference_->left != a || difference_->right != b ||
      difference_->width != width || difference_->height != height ||
      difference_->map_text != map_text) {
    // Of what the tiles show: their frames, or their false-colour maps (as render's grid).
    useModelOf(a);
    const ImageRGBA8 left = captureSceneOffscreen(*renderer_, a, width, height, map);
    useModelOf(b);
    const ImageRGBA8 right = captureSceneOffscreen(*renderer_, b, width, height, map);
    difference_ = Difference{a, b, width, height, map_text, differenceBetween(left, right)};
    ++difference_version_;
  }
  return difference_->map.image;
}

const ImageRGBA8& SceneView::splitDifference(const ViewerState& state, PixelSize size) {
  const ImageRGBA8& image =
      differenceOf(state.scene, splitRightScene(state), size.width, size.height);
  useModelOf(state.scene);
  return image;
}

void SceneView::drawImage(const ImageRGBA8& image, int x, int y, int view_height) {
  // Uploaded once per new image into a texture-backed framebuffer, then blitted flipped (the
  // image's top row first) into the default framebuffer each frame.
  if (&image != image_shown_ || image_version_ != difference_version_) {
    image_texture_ = GlTexture(genTexture());
    glBindTexture(GL_TEXTURE_2D, image_texture_.get());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, image.pixels.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
    GLuint name = 0;
    glGenFramebuffers(1, &name);
    image_framebuffer_ = GlFramebuffer(name);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, name);
    glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D,
                           image_texture_.get(), 0);
    image_shown_ = &image;
    image_version_ = difference_version_;
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, image_framebuffer_.get());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  // (x, y) is the image's top-left corner from the view's top-left; GL counts from the bottom.
  const int bottom = view_height - y - image.height;
  glBlitFramebuffer(0, 0, image.width, image.height, x, bottom + image.height, x + image.width,
                    bottom, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

DrawReport SceneView::draw(ViewerState& state, PixelSize area) {
  DrawReport report;
  const PixelSize size = frameSize(state, area);  // the 3-D view: the slide's frame
  // The frame stands at the area's top, the caption's band under it: GL counts rows from the
  // bottom, so the frame's first row is the band's height up. A single frame's clear is not
  // scissored (llvmpipe clears a whole framebuffer fast, a scissored part pixel by pixel): the
  // band, the code column and the panel's strip it clears are written again before they are
  // presented (the chrome, the overlay cache), or not presented at all.
  const int bottom = area.height - size.height;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  renderer_->setViewportOrigin(0, bottom);
  struct Restore {
    Renderer& renderer;
    ~Restore() {
      renderer.setViewportOrigin(0, 0);
      glDisable(GL_SCISSOR_TEST);
    }
  } restore{*renderer_};
  useModelOf(state.scene);
  std::string shader_error;
  bool drawn = true;
  if (state.map && !gridShown(state)) {
    // The map of the scene as it is, on the GPU; a program that does not build (a student's
    // phong.frag without showMap) turns the map off, said once.
    try {
      if (state.split) {
        // Both sides' maps, each through the scissor, as render --split --show composes them.
        const int split = int(state.split_divider * float(size.width) + 0.5f);
        glEnable(GL_SCISSOR_TEST);
        glScissor(0, bottom, split, size.height);
        renderer_->drawMap(state.scene, size.width, size.height, *state.map);
        const Scene right = splitRightScene(state);
        useModelOf(right);
        glScissor(split, bottom, size.width - split, size.height);
        renderer_->drawMap(right, size.width, size.height, *state.map);
        glDisable(GL_SCISSOR_TEST);
        useModelOf(state.scene);
      } else {
        renderer_->drawMap(state.scene, size.width, size.height, *state.map);
      }
      return report;
    } catch (const Error& error) {
      glDisable(GL_SCISSOR_TEST);
      state.map.reset();
      report.message = std::string("no false-colour map: ") + error.what();
    }
  }
  if (state.split && state.split_difference) {
    drawImage(splitDifference(state, size), 0, 0, area.height);
    return report;
  }
  if (gridShown(state)) {
    renderer_->setViewportOrigin(0, 0);
    drawn = drawGrid(state, area, &shader_error);
  } else if (state.split) {
    // Each half through the scissor: the renderer's clear and draw stay inside it.
    const int split = int(state.split_divider * float(size.width) + 0.5f);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, bottom, split, size.height);
    drawn = renderer_->drawOrFallBack(state.scene, size.width, size.height, &shader_error);
    const Scene right = splitRightScene(state);
    useModelOf(right);
    glScissor(split, bottom, size.width - split, size.height);
    std::string right_error;
    drawn = renderer_->drawOrFallBack(right, size.width, size.height, &right_error) && drawn;
    if (shader_error.empty()) shader_error = right_error;
    glDisable(GL_SCISSOR_TEST);
  } else {
    drawn = renderer_->drawOrFallBack(state.scene, size.width, size.height, &shader_error);
  }
  if (!drawn) {
    // A program not built before (another lighting model, light count or specular mask) does
    // not build from the phong.frag on disk: the last good program drew this frame. The error
    // is said once per variant; it is not compiled again before the next reload.
    report.shader_log = shader_error;
    // (In a grid the program last used is a tile's: the scene's own model is not in question.)
    if (!gridShown(state) && state.scene.lighting_model != renderer_->currentLightingModel()) {
      // M: the switch is refused, so that the panel shows the model that is drawn.
      state.scene.lighting_model = renderer_->currentLightingModel();
      report.status = "this lighting model's program does not build: see Shaders";
    } else {
      report.status = "this scene's program does not build: the last good one draws";
    }
  }
  return report;
}

bool SceneView::drawGrid(const ViewerState& state, PixelSize area, std::string* shader_error) {
  // The gutters white; then each tile through the scissor at its place, the renderer's clear
  // and draw inside it. The difference tile is an image: its two variants drawn offscreen at the
  // tile's size, |a − b| on the CPU, made again only when one of them changed.
  const Slide slide = viewSlide(state, area);
  const std::vector<ViewRegion> regions = slideTiles(slide);
  const PixelSize size{slide.scene.render.width, slide.scene.render.height};
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, size.width, size.height);
  glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  // A cell no tile fills is black, as in the PNG (text/grid_view.h), and so is the caption's
  // band under the grid.
  const int band = slideCaptionBand(slide);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glScissor(0, 0, size.width, band);
  glClear(GL_COLOR_BUFFER_BIT);
  for (const TileRect& cell :
       gridEmptyCells(int(regions.size()), size.width, std::max(1, size.height - band))) {
    glScissor(cell.x, size.height - cell.y - cell.height, cell.width, cell.height);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  bool drawn = true;
  for (const ViewRegion& region : regions) {
    const TileRect& tile = region.frame;
    const int bottom = size.height - tile.y - tile.height;
    if (region.difference) {
      renderer_->setViewportOrigin(0, 0);  // its two frames are drawn offscreen, whole
      glDisable(GL_SCISSOR_TEST);
      const ViewRegion& a = regions[std::size_t(region.difference_of[0])];
      const ViewRegion& b = regions[std::size_t(region.difference_of[1])];
      try {
        drawImage(differenceOf(a.scene, b.scene, tile.width, tile.height,
                               state.map ? &*state.map : nullptr),
                  tile.x, tile.y, size.height);
      } catch (const Error& error) {
        // One of the two programs does not build: the tile stays black, the error is said.
        glEnable(GL_SCISSOR_TEST);
        glScissor(tile.x, bottom, tile.width, tile.height);
        glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        if (shader_error->empty()) *shader_error = error.what();
        drawn = false;
      }
      glEnable(GL_SCISSOR_TEST);
      continue;
    }
    glScissor(tile.x, bottom, tile.width, tile.height);
    renderer_->setViewportOrigin(tile.x, bottom);
    useModelOf(region.scene);
    std::string error;
    if (state.map) {
      try {
        renderer_->drawMap(region.scene, tile.width, tile.height, *state.map);
        continue;
      } catch (const Error& map_error) {
        error = std::string("no false-colour map: ") + map_error.what();
      }
    }
    drawn = renderer_->drawOrFallBack(region.scene, tile.width, tile.height, &error) && drawn;
    if (shader_error->empty()) *shader_error = error;
  }
  renderer_->setViewportOrigin(0, 0);
  glDisable(GL_SCISSOR_TEST);
  useModelOf(state.scene);
  return drawn;
}

ImageRGBA8 SceneView::capture(const ViewerState& state, PixelSize area) {
  const MapSpec* map = state.map ? &*state.map : nullptr;
  if (state.split && state.split_difference && map == nullptr && !gridShown(state)) {
    Slide slide = viewSlide(state, area);  // Shift+B: the difference where the halves were
    slide.split_right.reset();
    const ImageRGBA8& difference = splitDifference(state, frameSize(state, area));
    return composeSlide(
        slide, [&](const Scene&) { return difference; }, viewLegend(state, differenceLargest()));
  }
  // The slide the view shows, composed as `render` composes it (slide/slide.h): the tiles drawn
  // offscreen, labelled, the map's legend, the caption.
  const TileDrawer draw = [&](const Scene& scene) {
    useModelOf(scene);
    return captureSceneOffscreen(*renderer_, scene, scene.render.width, scene.render.height, map);
  };
  const std::optional<MapLegend> legend = viewLegend(state, differenceLargest());
  const Slide slide = viewSlide(state, area);
  ImageRGBA8 image = composeSlide(slide, draw, legend);
  useModelOf(state.scene);
  return image;
}

void SceneView::prewarmNeighbourStep(const ViewerState& state, PixelSize size) {
  // llvmpipe generates a program's machine code at its first draw: a step whose lights differ
  // in kind or number from every step shown before took up to 250 ms to show. While the viewer
  // rests on a step, the programs of the steps either side of it are built and drawn once into
  // one pixel of the back buffer (Renderer::prewarm), one step a pass; the next frame draws the
  // whole view again before it is shown.
  if (!state.lesson) return;
  const int count = int(state.lesson->slides.size());
  for (int step : {state.step + 1, state.step - 1}) {
    if (step < 0 || step >= count || !warm_steps_.insert(step).second) continue;
    const Slide& slide = state.lesson->slides[std::size_t(step)];
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    for (const Scene* scene : {&slide.scene, slide.split_right ? &*slide.split_right : nullptr}) {
      // Another model decides its own program (its textures): built when it is shown.
      if (scene != nullptr && scene->mesh_path == uploaded_mesh_) {
        renderer_->prewarm(*scene, size.width, size.height);
      }
    }
    return;
  }
}

}  // namespace phong
