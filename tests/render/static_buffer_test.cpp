// Buffers filled once (gl/static_buffer.h) on a real headless context: on llvmpipe, which offers
// GL_AMD_pinned_memory, a large buffer is made over our own pages or over the caller's store,
// holds exactly the bytes given, keeps the store alive as long as it lives, and a model uploaded
// that way draws exactly the pixels of one copied with glBufferData.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gl/gl.h"
#include "gl/read_pixels.h"
#include "gl/static_buffer.h"
#include "image/image_diff.h"
#include "render/gpu_model.h"
#include "render/renderer.h"
#include "scene/scene_json.h"
#include "support/headless_gl.h"
#include "util/paths.h"

namespace phong {
namespace {

// llvmpipe (what CI and the project's machines render with) offers the extension; another
// driver may not, and then every buffer is copied: the pixel tests still hold.
bool expectPinning() {
  return GLAD_GL_AMD_pinned_memory && glRendererName().rfind("llvmpipe", 0) == 0;
}

std::vector<std::uint8_t> bufferBytes(GLuint buffer, std::size_t bytes) {
  std::vector<std::uint8_t> read(bytes);
  glBindBuffer(GL_COPY_READ_BUFFER, buffer);
  glGetBufferSubData(GL_COPY_READ_BUFFER, 0, GLsizeiptr(bytes), read.data());
  glBindBuffer(GL_COPY_READ_BUFFER, 0);
  return read;
}

std::vector<std::uint8_t> pattern(std::size_t bytes) {
  std::vector<std::uint8_t> values(bytes);
  for (std::size_t i = 0; i < bytes; ++i) values[i] = std::uint8_t(i * 2654435761u >> 13);
  return values;
}

TEST(StaticBuffer, ALargeBufferIsPinnedOverItsOwnPagesAndHoldsTheBytesGiven) {
  const auto context = test::makeTestContext(8, 8);
  const std::size_t bytes = 3u << 20;
  std::vector<std::uint8_t> source = pattern(bytes);
  const StaticBuffer buffer(GL_ARRAY_BUFFER, source.data(), bytes, BufferUpload::Auto);
  const std::vector<std::uint8_t> expected = source;
  std::fill(source.begin(), source.end(), 0);  // the caller's data may change, or go, afterwards
  source = {};
  EXPECT_EQ(buffer.pinnedBytes(), expectPinning() ? bytes : 0);
  EXPECT_FALSE(buffer.sharesStore());
  EXPECT_EQ(bufferBytes(buffer.get(), bytes), expected);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(StaticBuffer, SmallBuffersAndCopyAreCopied) {
  const auto context = test::makeTestContext(8, 8);
  const std::vector<std::uint8_t> small = pattern(4096), large = pattern(2u << 20);
  const StaticBuffer a(GL_ARRAY_BUFFER, small.data(), small.size(), BufferUpload::Auto);
  const StaticBuffer b(GL_ARRAY_BUFFER, large.data(), large.size(), BufferUpload::Copy);
  EXPECT_EQ(a.pinnedBytes(), 0u);
  EXPECT_EQ(b.pinnedBytes(), 0u);
  EXPECT_EQ(bufferBytes(a.get(), small.size()), small);
  EXPECT_EQ(bufferBytes(b.get(), large.size()), large);
}

TEST(StaticBuffer, ASharedStoreIsReadInPlaceAndKeptAliveUntilTheBufferGoes) {
  const auto context = test::makeTestContext(8, 8);
  if (!expectPinning()) GTEST_SKIP() << "no GL_AMD_pinned_memory on a CPU renderer here";
  const std::size_t bytes = 2u << 20;
  auto store = std::make_shared<std::vector<std::uint8_t>>(pattern(bytes));
  const std::weak_ptr<std::vector<std::uint8_t>> watch = store;
  StaticBuffer buffer(GL_ARRAY_BUFFER, store->data(), bytes, BufferUpload::Auto, store);
  EXPECT_TRUE(buffer.sharesStore());
  EXPECT_EQ(buffer.pinnedBytes(), bytes);
  const std::vector<std::uint8_t> expected = *store;
  store.reset();  // the buffer's hold is the only one left
  ASSERT_FALSE(watch.expired());
  EXPECT_EQ(bufferBytes(buffer.get(), bytes), expected);
  buffer.reset();
  EXPECT_TRUE(watch.expired());
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// A wavy sheet of 220 × 220 vertices (1.5 MB of vertices, 1.1 MB of indices: both pinned), in
// front of the default scene's camera, smooth normals, no textures.
ModelData wavySheet() {
  const int n = 220;
  PrimitiveData sheet;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const float u = float(i) / float(n - 1), v = float(j) / float(n - 1);
      const float x = 3.0f * u - 1.5f, y = 3.0f * v - 1.5f;
      const float z = 0.25f * std::sin(6.0f * x) * std::cos(5.0f * y);
      const glm::vec3 normal =
          glm::normalize(glm::vec3(-1.5f * std::cos(6.0f * x) * std::cos(5.0f * y),
                                   1.25f * std::sin(6.0f * x) * std::sin(5.0f * y), 1.0f));
      sheet.vertices.push_back(Vertex{{x, y, z}, normal, {u, v}});
    }
  }
  for (int j = 0; j + 1 < n; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      const std::uint32_t a = std::uint32_t(j * n + i), b = a + 1, c = a + std::uint32_t(n),
                          d = c + 1;
      sheet.indices.insert(sheet.indices.end(), {a, b, d, a, d, c});
    }
  }
  ModelData model;
  model.primitives.push_back(std::move(sheet));
  model.bounds = Bounds{{-1.5f, -1.5f, -0.25f}, {1.5f, 1.5f, 0.25f}};
  return model;
}

TEST(GpuModel, PinnedAndSharedUploadsDrawThePixelsOfACopy) {
  const int width = 160, height = 120;
  const auto context = test::makeTestContext(width, height);
  const Scene scene = loadScene(defaultScenePath());
  Renderer renderer(shaderDirectory());
  const auto drawn = [&] {
    renderer.draw(scene, width, height);
    glFinish();
    return readPixels(width, height);
  };
  const ImageRGBA8 background = drawn();  // no model yet
  const ModelData model = wavySheet();
  const std::size_t bytes = model.primitives[0].vertices.size() * sizeof(Vertex) +
                            model.primitives[0].indices.size() * sizeof(std::uint32_t);

  renderer.setModel(model, BufferUpload::Copy);  // glBufferData: the reference
  const ImageRGBA8 copied = drawn();
  renderer.setModel(model);  // copied into pages of its own, pinned
  const ImageRGBA8 pinned = drawn();
  auto shared = std::make_shared<const ModelData>(model);
  const std::weak_ptr<const ModelData> watch = shared;
  renderer.setModel(std::move(shared));  // the renderer's model holds the only reference now
  EXPECT_EQ(!watch.expired(), expectPinning());
  const ImageRGBA8 from_shared = drawn();
  ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));

  EXPECT_EQ(GpuModel(model, BufferUpload::Copy).pinnedBytes(), 0u);
  EXPECT_EQ(GpuModel(model).pinnedBytes(), expectPinning() ? bytes : 0);
  EXPECT_EQ(GpuModel(std::make_shared<const ModelData>(model)).sharedBytes(),
            expectPinning() ? bytes : 0);
  for (const ImageRGBA8* image : {&pinned, &from_shared}) {
    const ImageDiff diff = compareImages(copied, *image, 0);
    EXPECT_EQ(diff.bad_pixels, 0) << formatDiffText(diff, 0);
  }
  // The sheet is there: it covers a good part of the frame (a fifth).
  EXPECT_GT(compareImages(copied, background, 0).bad_pixels, width * height / 8);
  renderer.setModel(model);  // the shared model goes with the GpuModel that held it
  EXPECT_TRUE(watch.expired());
}

}  // namespace
}  // namespace phong
