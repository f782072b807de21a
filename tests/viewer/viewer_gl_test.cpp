// The viewer's GL parts on a headless context (no window): a thousand shader reloads (Phong,
// gizmo and panel programs) leak no programs and raise no GL errors, the gizmo shaders build with
// the shared preamble and draw, and the F12 path (offscreen framebuffer) gives the same pixels as
// the headless renderer.
#include <algorithm>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "gl/gl.h"
#include "gl/read_pixels.h"
#include "gltf/gltf_loader.h"
#include "headless/headless_renderer.h"
#include "image/image_diff.h"
#include "render/gpu_model.h"
#include "render/renderer.h"
#include "scene/scene_json.h"
#include "support/headless_gl.h"
#include "util/paths.h"
#include "viewer/frame_capture.h"
#include "viewer/gizmos.h"
#include "viewer/overlay_cache.h"

namespace phong {
namespace {

// Resident memory in kB, from /proc/self/status.
long residentKb() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:") {
      long kb = 0;
      status >> kb;
      return kb;
    }
    status.ignore(1 << 12, '\n');
  }
  return -1;
}

TEST(ViewerGl, AThousandReloadsLeakNothing) {
  const auto context = test::makeTestContext(64, 64);
  Renderer renderer(shaderDirectory());
  GizmoRenderer gizmos(shaderDirectory());
  OverlayCache panel(shaderDirectory());
  renderer.program(
      LightingModel{Rung::Phong, Code::Report});  // rebuilt on demand after each reload
  // The programs alive among every name handed out so far. A driver may give a freed name to
  // the next program (Mesa 25 does, Mesa 22 does not), so what must hold is that their number
  // does not grow: one owner each, deleted once.
  GLuint highest_name = 0;
  const auto live_programs = [&] {
    int live = 0;
    for (GLuint name = 1; name <= highest_name + 64; ++name) live += glIsProgram(name) ? 1 : 0;
    return live;
  };
  long rss_after_warm_up = 0;
  int live_after_warm_up = 0;
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(renderer.reloadShaders(), "") << "reload " << i;
    ASSERT_EQ(gizmos.reload(), "") << "reload " << i;
    ASSERT_EQ(panel.reload(), "") << "reload " << i;
    highest_name =
        std::max({highest_name, renderer.program(LightingModel{Rung::Phong, Code::Corrected}),
                  renderer.program(LightingModel{Rung::Phong, Code::Report})});
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << "reload " << i;
    if (i == 99) {
      rss_after_warm_up = residentKb();
      live_after_warm_up = live_programs();
    }
  }
  EXPECT_LE(live_programs(), live_after_warm_up) << "programs alive after 1000 reloads";
  EXPECT_LE(live_after_warm_up, 8) << "programs alive after 100 reloads";
  const long growth_kb = residentKb() - rss_after_warm_up;
  // 900 reloads of four programs: a leak of even one program per reload would be megabytes.
  EXPECT_LT(growth_kb, 4 * 1024) << "resident memory grew by " << growth_kb << " kB";
}

TEST(ViewerGl, GizmosDrawOverTheSceneWithoutGlErrors) {
  const int width = 160, height = 120;
  const auto context = test::makeTestContext(width, height);
  GizmoRenderer gizmos(shaderDirectory());
  Scene scene = loadScene(defaultScenePath());
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  gizmos.draw(scene, 0, width, height);
  glFinish();
  const ImageRGBA8 image = readPixels(width, height);
  ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  int lit = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) lit += image.pixel(x, y)[0] + image.pixel(x, y)[1] > 0;
  }
  EXPECT_GT(lit, 20) << "no gizmo lines drawn";
  gizmos.draw(scene, 0, 0, 0);  // a minimised window: nothing, no error
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(ViewerGl, OffscreenScreenshotEqualsTheHeadlessRender) {
  Scene scene = loadScene(defaultScenePath());
  scene.render.width = 200;
  scene.render.height = 150;
  ImageRGBA8 expected;
  {
    // Gone, with its context, before the next context exists.
    HeadlessRenderer headless(scene.render.width, scene.render.height);
    headless.adoptModel(scene.mesh_path, loadGltf(scene.mesh_path));
    expected = headless.render(scene);
  }

  const auto context =
      test::makeTestContext(32, 32);  // smaller than the shot: the framebuffer sets the size
  Renderer renderer(shaderDirectory());
  renderer.setModel(loadGltf(scene.mesh_path));
  const ImageRGBA8 actual =
      captureSceneOffscreen(renderer, scene, scene.render.width, scene.render.height);
  const ImageDiff diff = compareImages(expected, actual, 3);
  EXPECT_TRUE(diff.passes(0.1)) << formatDiffText(diff, 3);
}

// The lesson's steps are built ahead (Renderer::prewarm): that touches pixel (0, 0) only, leaves
// the program in use as it was, and the step drawn afterwards is the step drawn without it.
TEST(ViewerGl, APrewarmedSceneTouchesOnePixelAndDrawsAsWithoutIt) {
  const int width = 96, height = 72;
  const auto context = test::makeTestContext(width, height);
  const Scene shown = loadScene(defaultScenePath());
  Scene next = shown;
  next.lighting_model = LightingModel{Rung::Phong, Code::Report};
  next.lights[1].enabled = false;
  const ModelData model = loadGltf(shown.mesh_path);
  const auto drawn = [&](Renderer& renderer, const Scene& scene) {
    renderer.draw(scene, width, height);
    glFinish();
    return readPixels(width, height);
  };
  ImageRGBA8 next_alone;
  {
    Renderer fresh(shaderDirectory(), LightCounts::CompiledIn);
    fresh.setModel(model);
    next_alone = drawn(fresh, next);
  }
  Renderer renderer(shaderDirectory(), LightCounts::CompiledIn);
  renderer.setModel(model);
  const ImageRGBA8 before = drawn(renderer, shown);
  ASSERT_TRUE(renderer.prewarm(next, width, height));
  glFinish();
  const ImageRGBA8 after = readPixels(width, height);
  ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(renderer.currentLightingModel(), (LightingModel{Rung::Phong, Code::Corrected}));
  GLboolean scissor = GL_TRUE;
  glGetBooleanv(GL_SCISSOR_TEST, &scissor);
  EXPECT_FALSE(scissor) << "the scissor test is left on";
  int changed = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const bool same = std::equal(before.pixel(x, y), before.pixel(x, y) + 4, after.pixel(x, y));
      // readPixels' rows run top down: GL's pixel (0, 0) is the image's bottom-left.
      if (!same) {
        EXPECT_TRUE(x == 0 && y == height - 1) << "pixel " << x << " " << y;
      }
      changed += same ? 0 : 1;
    }
  }
  EXPECT_LE(changed, 1);
  const ImageDiff diff = compareImages(next_alone, drawn(renderer, next), 0);
  EXPECT_EQ(diff.bad_pixels, 0) << formatDiffText(diff, 0);
}

// A primitive whose indices are 0, 1, 2, ..., or that has none (each triangle its own vertices,
// as a model without normals is loaded), is drawn with glDrawArrays and no index buffer: the same
// pixels as the same triangles drawn through indices.
TEST(GpuModel, SequentialIndicesDrawAsArraysWithTheSamePixels) {
  const int width = 120, height = 90;
  const auto context = test::makeTestContext(width, height);
  const Scene scene = loadScene(defaultScenePath());
  const ModelData indexed = loadGltf(scene.mesh_path);  // the cube: 24 vertices, shared
  ModelData unrolled = indexed;
  for (PrimitiveData& primitive : unrolled.primitives) {
    std::vector<Vertex> vertices;
    for (std::uint32_t index : primitive.indices) vertices.push_back(primitive.vertices[index]);
    primitive.vertices = std::move(vertices);
    for (std::uint32_t i = 0; i < primitive.indices.size(); ++i) primitive.indices[i] = i;
  }
  ModelData three_by_three = unrolled;
  for (PrimitiveData& primitive : three_by_three.primitives) primitive.indices.clear();
  EXPECT_TRUE(GpuModel(indexed).primitives()[0].indexed);
  EXPECT_FALSE(GpuModel(unrolled).primitives()[0].indexed);
  EXPECT_FALSE(GpuModel(three_by_three).primitives()[0].indexed);
  EXPECT_EQ(GpuModel(three_by_three).primitives()[0].index_count,
            GLsizei(indexed.primitives[0].indices.size()));
  Renderer renderer(shaderDirectory(), LightCounts::CompiledIn);
  const auto drawn = [&](const ModelData& model) {
    renderer.setModel(model);
    renderer.draw(scene, width, height);
    glFinish();
    return readPixels(width, height);
  };
  const ImageRGBA8 by_indices = drawn(indexed);
  const ImageRGBA8 by_arrays = drawn(unrolled);
  const ImageRGBA8 without_indices = drawn(three_by_three);
  ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  for (const ImageRGBA8* image : {&by_arrays, &without_indices}) {
    const ImageDiff diff = compareImages(by_indices, *image, 0);
    EXPECT_EQ(diff.bad_pixels, 0) << formatDiffText(diff, 0);
  }
  // The cube is there: most of its pixels are not the background's colour.
  const std::uint8_t* corner = by_indices.pixel(0, 0);  // the background
  int cube = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x)
      cube += std::equal(corner, corner + 3, by_indices.pixel(x, y)) ? 0 : 1;
  }
  EXPECT_GT(cube, width * height / 10);
}

}  // namespace
}  // namespace phong
