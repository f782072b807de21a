// loadGltf() on every sample model under shared/gltf-samples (skipped when the folder is absent):
// each loads well-formed or is refused for a documented reason, and a few are checked in detail.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "gltf/gltf_loader.h"
#include "support/gltf_builders.h"
#include "util/error.h"

namespace phong::test {
namespace {

namespace fs = std::filesystem;

TEST(GltfLoader, SharedSamples) {
  const fs::path folder = fs::path(PHONG_SHARED_DIR) / "gltf-samples";
  if (!fs::is_directory(folder)) GTEST_SKIP() << folder << " is absent";
  // The README's list of unsupported features: a sample may be refused for these only.
  const char* const kUnsupported[] = {"requires unsupported extension"};
  int loaded = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string extension = entry.path().extension().string();
    if (extension != ".gltf" && extension != ".glb") continue;
    SCOPED_TRACE(entry.path().string());
    try {
      const ModelData model = loadGltf(entry.path().string());
      ASSERT_FALSE(model.primitives.empty());
      expectWellFormed(model);
      ++loaded;
    } catch (const Error& e) {
      bool documented = false;
      for (const char* fragment : kUnsupported)
        documented |= e.message().find(fragment) != std::string::npos;
      EXPECT_TRUE(documented) << e.what();
    }
  }
  EXPECT_GT(loaded, 0);
}

TEST(GltfLoader, SharedSampleSpecifics) {
  const fs::path folder = fs::path(PHONG_SHARED_DIR) / "gltf-samples";
  if (!fs::is_directory(folder)) GTEST_SKIP() << folder << " is absent";
  const auto load = [&](const char* name) { return loadGltf((folder / name).string()); };

  const ModelData modes = load("MeshPrimitiveModes.gltf");
  EXPECT_EQ(modes.primitives.size(), 3u);
  for (const char* mode : {"POINTS", "LINES", "LINE_LOOP", "LINE_STRIP"}) {
    EXPECT_TRUE(hasWarning(modes, std::string(mode) + " skipped")) << mode;
  }
  const ModelData scenes = load("MultipleScenes.gltf");  // "scene": 1, the square
  ASSERT_EQ(scenes.primitives.size(), 1u);
  // Two triangles; no normals, so shaded flat: six vertices three by three, no indices.
  EXPECT_EQ(scenes.primitives[0].vertices.size(), 6u);
  EXPECT_TRUE(scenes.primitives[0].indices.empty());
  const ModelData sparse = load("SimpleSparseAccessor.gltf");
  // The base grid lies in y = 0..1; the sparse values move vertices 8, 10, 12 up to y = 2, 3, 4.
  EXPECT_FLOAT_EQ(sparse.bounds.max.y, 4.0f);
  // Each part not drawn as written is named by its element.
  EXPECT_TRUE(hasWarning(scenes, "scenes[0]: not drawn (one scene is drawn: scenes[1]"));
  EXPECT_TRUE(hasWarning(load("AnimatedTriangle.gltf"), "animations[0]: not played"));
  EXPECT_TRUE(hasWarning(load("SimpleSkin.gltf"), "skins[0]: not applied (no skinning)"));
  // Its joints, not its node, place a skinned mesh: RiggedSimple's cylinder stands along +y.
  const ModelData rigged = load("RiggedSimple.gltf");
  EXPECT_NEAR(rigged.bounds.max.y, 4.575f, 1e-3f);
  EXPECT_NEAR(rigged.bounds.max.z, 1.0f, 1e-3f);
  EXPECT_TRUE(hasWarning(load("SimpleMorph.gltf"),
                         "meshes[0].primitives[0].targets: morph targets not applied"));
  const ModelData textured = load("BoxTextured.gltf");
  ASSERT_EQ(textured.textures.size(), 1u);
  EXPECT_EQ(textured.textures[0].sampler.min_filter, 9986);
  EXPECT_EQ(textured.materials.at(0).base_color_texture, 0);
}

}  // namespace
}  // namespace phong::test
