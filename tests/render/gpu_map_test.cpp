// The false-colour maps drawn on the GPU (what the viewer shows: Renderer::drawMap, phong.frag's
// showMap) against the CPU reference's (what `render --show` writes: renderMap), map by map, on
// the report's scene and on a scene with every light type: within 3/255 on all but 0.5 % of
// pixels. The two read the same equations from their two copies, the shader and shading/.
#include <gtest/gtest.h>

#include "headless/cpu_map.h"
#include "headless/headless_renderer.h"
#include "image/image_diff.h"
#include "load/load_input.h"

namespace phong {
namespace {

// The phong rung's two codes: the corrected model and the report's code as written.
constexpr LightingModel kCorrected{Rung::Phong, Code::Corrected};
constexpr LightingModel kReportExact{Rung::Phong, Code::Report};

const std::string kSource = PHONG_SOURCE_DIR;

struct MapCase {
  const char* scene;
  const char* map;
  LightingModel model;
};

void PrintTo(const MapCase& c, std::ostream* out) { *out << c.scene << " " << c.map; }

class GpuMap : public ::testing::TestWithParam<MapCase> {};

TEST_P(GpuMap, IsTheCpuReferencesMap) {
  LoadedInput input = loadInput(kSource + "/" + GetParam().scene);
  Scene scene = input.scene;
  scene.render.width = 200;
  scene.render.height = 150;
  scene.lighting_model = GetParam().model;
  HeadlessRenderer renderer(scene.render.width, scene.render.height);
  renderer.adoptModel(scene.mesh_path, std::move(input.model));
  const MapSpec spec = parseMapSpec(GetParam().map);
  const ImageRGBA8 cpu = renderMap(renderer, scene, spec);
  const ImageRGBA8 gpu = renderer.renderGpuMap(scene, spec);
  const ImageDiff diff = compareImages(cpu, gpu, 3);
  EXPECT_TRUE(diff.passes(0.5)) << GetParam().map << ": " << formatDiffText(diff, 3);
  // Not a blank frame: the map shows the surface.
  const ImageRGBA8 background = [&] {
    Scene empty = scene;
    empty.transform.scale = glm::vec3(1e-4f);
    return renderer.renderGpuMap(empty, spec);
  }();
  EXPECT_GT(compareImages(background, gpu, 3).bad_pixels, 100) << GetParam().map;
}

const MapCase kCases[] = {
    {"assets/scenes/report.json", "n_dot_l:0", kCorrected},
    {"assets/scenes/report.json", "attenuation:1", kCorrected},
    {"assets/scenes/report.json", "spot:3", kCorrected},
    {"assets/scenes/report.json", "r_dot_v:0", kCorrected},
    {"assets/scenes/report.json", "light:0", kCorrected},
    {"assets/scenes/report.json", "term:diffuse", kCorrected},
    {"assets/scenes/report.json", "term:specular", kCorrected},
    {"assets/scenes/report.json", "normals", kCorrected},
    {"assets/scenes/report.json", "attenuation:2", kReportExact},
    {"assets/scenes/report.json", "spot:3", kReportExact},
    {"assets/scenes/report.json", "n_dot_l:1", kReportExact},
    {"assets/scenes/default.json", "n_dot_l:1", kCorrected},
    {"assets/scenes/default.json", "r_dot_v:2", kCorrected},
    {"assets/scenes/floor.json", "attenuation:0", kCorrected},
};

INSTANTIATE_TEST_SUITE_P(Maps, GpuMap, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<MapCase>& info) {
                           return "case" + std::to_string(info.index);
                         });

}  // namespace
}  // namespace phong
