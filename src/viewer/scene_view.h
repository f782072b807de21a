// The viewer's scene view: the 3-D view left of the panel. It owns the renderer and the models it
// draws (a lesson's, by mesh path), and draws the scene as the state asks: whole, split in two
// through the scissor, the split's difference (both sides offscreen, |left − right| on the CPU),
// or a false-colour map. It builds a lesson's neighbour steps ahead while the viewer rests, and
// captures what it shows for F12. It says what went wrong as text; the app shows it.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "gl/gl_objects.h"
#include "gltf/model_data.h"
#include "image/image.h"
#include "platform/glfw_window.h"
#include "render/renderer.h"
#include "shading/difference_map.h"

namespace phong {

struct ViewerState;

// What a frame's drawing has to say: nothing, mostly.
struct DrawReport {
  std::string message;     // for the status line and stderr (a map that could not be drawn)
  std::string shader_log;  // a program that does not build (the panel's Shaders section)
  std::string status;      // for the status line only
};

class SceneView {
 public:
  // `shader` is a student's fragment shader in place of phong.frag ("" none); `model` is the one
  // loaded for `mesh_path`.
  SceneView(const std::string& shader, ModelData model, const std::string& mesh_path);

  Renderer& renderer() { return *renderer_; }
  // A scene file's one model, or a lesson's every model by mesh path: uploaded when drawn.
  void setModel(ModelData model, const std::string& mesh_path);
  void setModels(std::map<std::string, ModelData> models);
  void useModelOf(const Scene& scene);
  float modelRadius() const { return model_radius_; }
  // What the loaded model files hold that is not drawn as written (gltf/model_data.h's
  // warnings), each after its file's name: the panel shows them, as `render` says them.
  const std::vector<std::string>& fileWarnings() const { return file_warnings_; }

  // Draws into the default framebuffer's `size` (bottom-left); may change state (a map that does
  // not build is turned off; a lighting model whose program does not build is refused).
  DrawReport draw(ViewerState& state, PixelSize size);
  // The split view's difference image, made again only when a side changed.
  const ImageRGBA8& splitDifference(const ViewerState& state, PixelSize size);
  // What F12 writes: the view as shown (the split's two halves labelled, its difference, or the
  // map), drawn offscreen at `size`.
  ImageRGBA8 capture(const ViewerState& state, PixelSize size);
  // The largest value of the difference image last made ("" before one).
  int differenceLargest() const { return difference_ ? difference_->map.largest : 0; }
  bool hasDifference() const { return difference_.has_value(); }

  // One neighbour step of the lesson built ahead (Renderer::prewarm), if any is left.
  void prewarmNeighbourStep(const ViewerState& state, PixelSize size);
  // The programs built ahead are gone (shaders reloaded, another lesson opened).
  void forgetPrewarm() { warm_steps_.clear(); }

 private:
  // Into the default framebuffer, its top-left corner at (x, y) of a view `view_height` high.
  void drawImage(const ImageRGBA8& image, int x, int y, int view_height);
  // The grid of variants, each tile at its place; false when a tile's program did not build.
  bool drawGrid(const ViewerState& state, PixelSize size, std::string* shader_error);
  // |a − b| of two scenes' frames at width × height, made again only when one changed.
  // Of their false-colour maps when `map` is set.
  const ImageRGBA8& differenceOf(const Scene& a, const Scene& b, int width, int height,
                                 const MapSpec* map = nullptr);

  std::unique_ptr<Renderer> renderer_;
  std::map<std::string, ModelData> models_;  // a lesson's meshes, by path ("" otherwise)
  std::string uploaded_mesh_;                // the mesh_path the renderer holds
  float model_radius_ = 1.0f;
  std::vector<std::string> file_warnings_;
  std::set<int> warm_steps_;  // the lesson steps whose programs were built ahead
  struct Difference {
    Scene left, right;
    int width = 0, height = 0;
    std::string map_text;  // the false-colour map it is of ("" the frames)
    DifferenceMap map;
  };
  std::optional<Difference> difference_;
  long difference_version_ = 0;
  GlTexture image_texture_;  // drawImage's upload of the image last shown
  GlFramebuffer image_framebuffer_;
  const ImageRGBA8* image_shown_ = nullptr;
  long image_version_ = -1;
};

}  // namespace phong
