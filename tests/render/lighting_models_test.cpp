// Each lighting model of the ladder (docs/lighting.md) on the GPU against its CPU reference, over
// every case of the frame suite (tests/frames/scenes): Blinn-Phong, flat, Gouraud and the sRGB
// encoding, each frame within 3/255 on all but 0.5 % of pixels of the frame the CPU reference
// makes at the probe's pixels (shading/phong_reference.h, explainShade(...).encoded). The CPU's
// frame is the suite's tolerance away from the GPU's, and each model changes some case's frame.
#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>

#include "headless/headless_renderer.h"
#include "image/image_diff.h"
#include "load/load_input.h"
#include "shading/phong_reference.h"

namespace phong {
namespace {

namespace fs = std::filesystem;
const std::string kSource = PHONG_SOURCE_DIR;

// The CPU reference's frame: each pixel the equations' colour at what the probe found there.
ImageRGBA8 cpuFrame(HeadlessRenderer& renderer, const Scene& scene) {
  const std::vector<std::optional<SurfaceSample>> samples = renderer.probeSurfaces(scene);
  const glm::mat4 view = scene.camera.view();
  ImageRGBA8 image;
  image.width = scene.render.width;
  image.height = scene.render.height;
  image.pixels.resize(samples.size() * 4);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const glm::vec3 colour =
        samples[i] ? explainShade(scene, view, *samples[i]).encoded : scene.render.background;
    const std::array<int, 3> c = eightBitColour(colour);
    for (int k = 0; k < 3; ++k) image.pixels[i * 4 + std::size_t(k)] = std::uint8_t(c[k]);
    image.pixels[i * 4 + 3] = 255;
  }
  return image;
}

struct ModelCase {
  const char* name;
  LightingModel model;
  OutputEncoding encoding;
};

void PrintTo(const ModelCase& c, std::ostream* out) { *out << c.name; }

class LightingModels : public ::testing::TestWithParam<ModelCase> {};

TEST_P(LightingModels, TheGpuIsTheCpuReferenceOnEveryCaseOfTheSuite) {
  std::vector<std::string> cases;
  for (const auto& entry : fs::directory_iterator(kSource + "/tests/frames/scenes")) {
    if (entry.path().extension() == ".json") cases.push_back(entry.path().string());
  }
  std::sort(cases.begin(), cases.end());
  ASSERT_GE(cases.size(), 20u);
  HeadlessRenderer renderer(160, 120);
  int changed = 0;
  for (const std::string& file : cases) {
    LoadedInput input = loadInput(file);
    Scene scene = input.scene;
    scene.render.width = 160;
    scene.render.height = 120;
    if (scene.lighting_model.code == Code::Report) continue;  // the report's own model
    renderer.adoptModel(scene.mesh_path, std::move(input.model));
    const ImageRGBA8 before = renderer.render(scene);
    scene.lighting_model = GetParam().model;
    scene.render.encoding = GetParam().encoding;
    const ImageRGBA8 gpu = renderer.render(scene);
    const ImageDiff diff = compareImages(cpuFrame(renderer, scene), gpu, 3);
    EXPECT_TRUE(diff.passes(0.5)) << fs::path(file).filename() << ": " << formatDiffText(diff, 3);
    if (compareImages(before, gpu, 3).bad_pixels > 20) ++changed;
  }
  // The model is drawn at all: it changes the frames where it should.
  EXPECT_GE(changed, 3) << GetParam().name << " changed " << changed << " cases";
}

const ModelCase kModels[] = {
    {"blinn_phong", LightingModel{Rung::BlinnPhong}, OutputEncoding::Linear},
    {"flat", LightingModel{Rung::Flat}, OutputEncoding::Linear},
    {"gouraud", LightingModel{Rung::Gouraud}, OutputEncoding::Linear},
    {"srgb", LightingModel{Rung::Phong, Code::Corrected}, OutputEncoding::Srgb},
    {"blinn_phong_srgb", LightingModel{Rung::BlinnPhong}, OutputEncoding::Srgb},
};
INSTANTIATE_TEST_SUITE_P(Ladder, LightingModels, ::testing::ValuesIn(kModels),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace phong
