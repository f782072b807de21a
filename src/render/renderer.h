// The one renderer: draws a Scene into whatever framebuffer is bound in the current context.
// It never creates a context or a window (platform/ does that); the headless `render` command and
// the viewer both drive this class.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gl/static_buffer.h"
#include "gltf/model_data.h"
#include "render/phong_uniforms.h"
#include "render/shader_program.h"
#include "scene/scene.h"
#include "shading/false_colour.h"
#include "shading/phong_reference.h"

namespace phong {

class GpuModel;

// How the program learns the scene's light counts (see ShaderVariant).
enum class LightCounts {
  Uniform,     // one program for every scene: the shortest first frame (`render`)
  CompiledIn,  // one program per count: faster per pixel (the viewer's many frames)
};

class Renderer {
 public:
  // Compiles shaders/phong.{vert,frag} from `shader_dir` (the corrected variant). Needs a current
  // GL 3.3 core context with loadGlFunctions() done. Throws phong::Error on a compile or link
  // error.
  explicit Renderer(const std::string& shader_dir, LightCounts counts = LightCounts::Uniform);
  // The same with other files for the Phong program (the grader builds a student's phong.frag).
  explicit Renderer(ShaderFiles files, LightCounts counts = LightCounts::Uniform);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Copied (`upload`: how, gl/static_buffer.h): `model` may go afterwards.
  void setModel(const ModelData& model, BufferUpload upload = BufferUpload::Auto);
  // Shared: where the driver can read the model's own vectors, it does (render/gpu_model.h).
  void setModel(std::shared_ptr<const ModelData> model);

  // Where the frames drawn from now on start in the bound framebuffer (bottom-left, GL's pixels;
  // default 0, 0): the viewer's grid draws each tile at its place. The caller's scissor keeps the
  // clear inside the tile.
  void setViewportOrigin(int x, int y) { viewport_origin_ = glm::ivec2(x, y); }

  // Viewport (origin, width, height), clear to the background, draw the model lit by the scene.
  // Throws phong::Error when the scene's program does not build.
  void draw(const Scene& scene, int width, int height);

  // As draw(), for the viewer: when the scene's program does not build (phong.frag is broken and
  // this variant was not built before), draws with the last program that did and returns false.
  // `*new_error` is the compile error the first time a variant fails, "" otherwise: a variant
  // that failed is not compiled again until the next reload.
  bool drawOrFallBack(const Scene& scene, int width, int height, std::string* new_error);
  // Builds the scene's program and has the driver compile it for drawing (llvmpipe generates a
  // program's machine code at its first draw: 100–250 ms) by drawing into one pixel, (0, 0), of
  // the bound framebuffer: a later draw of that scene starts at once. The program in use and the
  // rest of the framebuffer stay as they were; a program that does not build is left for the
  // real draw to report. False when it did not build.
  bool prewarm(const Scene& scene, int width, int height);
  // The same before any model is there (`render` while its input is still being read): a
  // triangle of a placeholder model without textures is drawn into pixel (0, 0) with the
  // program of `lighting_model`. The driver's code for the vertex layout, and for any model
  // without textures, is then ready; a model with textures still has its own compiled at its
  // first draw. Does nothing once a model is set.
  void prewarmBeforeModel(LightingModel lighting_model, int width, int height);
  // The lighting model of the program last built or drawn with.
  LightingModel currentLightingModel() const;

  // The false-colour map `spec` of the frame (shading/false_colour.h) instead of the shaded
  // colour, on the GPU: N·L, f_att, s, R·V and the normals from phong.frag's own functions
  // (SHOW_MAP) through the CPU's colour table; light:K and term:T are the frame with only that
  // light or term summed. What `render --show` writes from the CPU reference, within 3/255.
  // Throws phong::Error when the map's program does not build (a student's phong.frag without
  // showMap) or the spec does not fit the scene.
  void drawMap(const Scene& scene, int width, int height, const MapSpec& spec);

  // What shade() is given at pixel (x, y) of a width × height frame of `scene` (x, y from the
  // top-left corner, as image viewers count): P and N in eye space, Kd and Ke; nullopt where
  // the pixel shows the background. Draws into its own float framebuffer (shaders/surface.frag)
  // and leaves the bound one as it was. Throws phong::Error when the probe does not build.
  std::optional<SurfaceSample> probeSurface(const Scene& scene, int width, int height, int x,
                                            int y);
  // The same for every pixel, top row first (the false-colour maps).
  std::vector<std::optional<SurfaceSample>> probeSurfaces(const Scene& scene, int width,
                                                          int height);

  // Rebuilds the program in use (the one last drawn or asked for) from the files; the others are
  // dropped and built again from the new files when next needed, so a reload costs one compile
  // however many variants the viewer went through. On failure every old program stays in use and
  // the error ("shaders/phong.frag:LINE: message") is returned; on success "".
  std::string reloadShaders();

  // The program that draws `scene`, built on first use: the lighting model is a compile-time
  // switch (one shader with both paths costs llvmpipe twice the JIT time of a frame), and so are
  // the light counts under LightCounts::CompiledIn.
  GLuint program(const Scene& scene);
  GLuint program(LightingModel model);  // for a scene with no lights

 private:
  struct Variant {
    GlProgram program;
    PhongUniforms uniforms;
  };
  ShaderVariant variantFor(const Scene& scene) const;
  Variant& variant(const ShaderVariant& key);  // throws when it does not build
  // nullptr when it does not build; `*new_error` set on its first failure only.
  Variant* tryVariant(const ShaderVariant& key, std::string* new_error);
  // `clear_alpha`: the background's alpha (the probe clears to 0 to tell it from the surface).
  void drawWith(Variant& v, const Scene& scene, int width, int height, float clear_alpha = 1.0f,
                const MapSpec* map = nullptr);
  // The probe drawn, and the samples of the region (image coordinates, top row first) read back.
  std::vector<std::optional<SurfaceSample>> probeRegion(const Scene& scene, int width, int height,
                                                        int x0, int y0, int region_width,
                                                        int region_height);
  // current_, or before anything was built the default scene's variant.
  ShaderVariant currentVariant() const;

  ShaderFiles files_;
  LightCounts counts_;
  std::map<ShaderVariant, Variant> variants_;
  std::map<ShaderVariant, std::string> failed_;  // since the last reload, with their errors
  std::optional<ShaderVariant> current_;         // the variant last built or used
  std::unique_ptr<GpuModel> model_;
  glm::ivec2 viewport_origin_{0};
  // shaders/surface.frag, built on first use: [0] every model's, [1] the flat model's.
  std::unique_ptr<Variant> probes_[2];
  GlTexture map_colours_;  // viridis from shading/false_colour.h, made on first use
};

}  // namespace phong
