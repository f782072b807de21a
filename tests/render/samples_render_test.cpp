// Every Khronos sample model in ../shared/gltf-samples/ renders through the real renderer (or is
// refused with an error naming a feature the README lists as unsupported). Skips when the folder
// is absent, as it is in a user's clone.
#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>

#include "gl/gl.h"
#include "gl/read_pixels.h"
#include "gltf/gltf_loader.h"
#include "scene/default_view.h"
#include "support/headless_gl.h"
#include "util/error.h"
#include "util/paths.h"

namespace phong {
namespace {

namespace fs = std::filesystem;

const fs::path kSamples = fs::path(PHONG_SHARED_DIR) / "gltf-samples";

std::vector<std::string> sampleNames() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(kSamples, ec)) {
    const std::string ext = fileExtensionLower(entry.path().string());
    if (ext == ".gltf" || ext == ".glb") names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  if (names.empty()) names.push_back("");  // one case that skips
  return names;
}

class SampleRenderTest
    : public test::WithHeadlessGl<::testing::TestWithParam<std::string>, 96, 72> {};

TEST_P(SampleRenderTest, RendersOrIsRefusedClearly) {
  if (GetParam().empty()) GTEST_SKIP() << kSamples << " is absent";
  const std::string path = (kSamples / GetParam()).string();
  ModelData model;
  try {
    model = loadGltf(path);
  } catch (const Error& error) {
    // The README's list of refused features.
    const std::string what = error.what();
    EXPECT_TRUE(what.find("unsupported") != std::string::npos ||
                what.find("requires") != std::string::npos)
        << what;
    return;
  }
  Scene scene = defaultSceneForModel(path, model.bounds.center(), model.bounds.radius());
  scene.render.width = 96;
  scene.render.height = 72;
  scene.render.background = glm::vec3(0.0f);
  renderer().setModel(model);
  renderer().draw(scene, 96, 72);
  const ImageRGBA8 image = readPixels(96, 72);
  ASSERT_NO_THROW(checkGlError(path.c_str()));
  int lit = 0;
  for (int y = 0; y < 72; ++y) {
    for (int x = 0; x < 96; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      lit += (p[0] | p[1] | p[2]) != 0;
    }
  }
  // The default view frames the model: it must cover a visible part of the frame.
  EXPECT_GT(lit, 96 * 72 / 50) << path;
}

INSTANTIATE_TEST_SUITE_P(Khronos, SampleRenderTest, ::testing::ValuesIn(sampleNames()),
                         [](const auto& info) {
                           std::string name = info.param.empty() ? "absent" : info.param;
                           for (char& c : name) c = std::isalnum((unsigned char)c) ? c : '_';
                           return name;
                         });

}  // namespace
}  // namespace phong
