// shade() on llvmpipe against the CPU reference of the equations, at every interior pixel of a flat
// textured quad: within 3/255 per channel on at least 99.9 % of them, for a table of scenes.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gl/gl.h"
#include "gl/read_pixels.h"
#include "support/headless_gl.h"
#include "support/quad_reference.h"
#include "util/paths.h"

namespace phong {
namespace {

constexpr int kTolerance = 3;  // out of 255, per channel (piglit's 8-bit default)
constexpr double kMinShareWithin = 0.999;

Light point(glm::vec3 position, glm::vec3 diffuse, glm::vec3 attenuation = {1, 0, 0}) {
  Light light;
  light.type = LightType::Point;
  light.position = position;
  light.diffuse = diffuse;
  light.attenuation = attenuation;
  return light;
}

Light directional(glm::vec3 direction, glm::vec3 diffuse) {
  Light light;
  light.type = LightType::Directional;
  light.direction = direction;
  light.diffuse = diffuse;
  return light;
}

Light spot(glm::vec3 position, glm::vec3 direction, float cutoff_deg, float exponent,
           glm::vec3 diffuse = {0.3f, 0.5f, 0.0f}) {
  Light light;
  light.type = LightType::Spot;
  light.position = position;
  light.direction = direction;
  light.cutoff_deg = cutoff_deg;
  light.exponent = exponent;
  light.diffuse = diffuse;
  return light;
}

Scene baseScene() {
  Scene scene;
  scene.mesh = "quad";
  scene.camera.position = {0, 0, 6};
  scene.camera.fov_y_deg = 60;
  scene.ambient = glm::vec3(0.0f);
  scene.render.width = 160;
  scene.render.height = 120;
  scene.render.background = {0.1f, 0.2f, 0.3f};
  return scene;
}

struct QuadCase {
  std::string name;
  Scene scene;
  glm::vec3 emissive_factor{0.0f};
  glm::vec4 base_color_factor{1.0f};
  bool double_sided = false;
};

// gtest prints the case by name, not as a byte dump.
void PrintTo(const QuadCase& c, std::ostream* os) { *os << c.name; }

std::vector<QuadCase> quadCases() {
  std::vector<QuadCase> cases;
  auto add = [&](std::string name, auto edit) {
    QuadCase c{std::move(name), baseScene()};
    edit(c);
    cases.push_back(std::move(c));
  };
  // clang-format off: a table laid out by hand (clang-format 14 and 19 break its lambdas apart
  // differently, and the tree must hold under both)
  add("AmbientOnly", [](QuadCase& c) { c.scene.ambient = glm::vec3(0.4f, 0.3f, 0.2f); });
  add("PointNoAttenuation", [](QuadCase& c) { c.scene.lights = {point({1, 1, 2}, {1, 1, 1})}; });
  // The attenuation forms the report discusses: C = (1,0,0), (1,1,0), (1,0,1), (1,0.3,0).
  for (glm::vec3 C : {glm::vec3(1, 1, 0), glm::vec3(1, 0, 1), glm::vec3(1, 0.3f, 0)}) {
    add("PointAttenuation_" + std::to_string(int(C.y * 10)) + "_" + std::to_string(int(C.z * 10)),
        [C](QuadCase& c) {
          c.scene.lights = {point({0, 0, 1.5f}, {1, 1, 1}, C)};
        });
  }
  add("ReportRedLightAtMinus8", [](QuadCase& c) {
    c.scene.lights = {point({-8, 0, 0.5f}, {1, 0, 0}, {1, 0.3f, 0})};
  });
  add("PointBehindSurfaceAddsNothing", [](QuadCase& c) {
    c.scene.ambient = glm::vec3(0.2f);
    c.scene.lights = {point({0, 0, -3}, {1, 1, 1})};
  });
  add("DirectionalHeadOn", [](QuadCase& c) {
    c.scene.lights = {directional({0, 0, -1}, {0, 1, 0})};
  });
  add("DirectionalOblique", [](QuadCase& c) {
    c.scene.lights = {directional({1, -1, -1}, {0.9f, 0.8f, 0.4f})};
  });
  for (float cutoff : {10.0f, 18.0f, 30.0f, 60.0f}) {
    for (float exponent : {0.0f, 0.5f, 1.0f, 8.0f}) {
      add("Spot_cutoff" + std::to_string(int(cutoff)) + "_n" + std::to_string(int(exponent * 10)),
          [=](QuadCase& c) {
            c.scene.lights = {spot({0, 0, 5}, {0, 0, -1}, cutoff, exponent, {1, 1, 1})};
          });
    }
  }
  add("SpotTilted", [](QuadCase& c) {
    c.scene.lights = {spot({-2, 1, 3}, {0.5f, -0.2f, -1}, 25, 2, {1, 0.8f, 0.6f})};
    c.scene.lights[0].attenuation = {1, 0.1f, 0.02f};
  });
  add("SpecularOn", [](QuadCase& c) {
    Light light = point({1, 1, 3}, {0.5f, 0.5f, 0.5f});
    light.specular = {1, 1, 1};
    c.scene.lights = {light};
    c.scene.material.shininess = 16;
  });
  // The other models of the ladder (docs/lighting.md), each against its CPU reference.
  add("BlinnPhongLobe", [](QuadCase& c) {
    Light light = point({1, 1, 3}, {0.5f, 0.5f, 0.5f});
    light.specular = {1, 1, 1};
    c.scene.lights = {light};
    c.scene.material.shininess = 16;
    c.scene.lighting_model = LightingModel{Rung::BlinnPhong};
  });
  add("BlinnPhongSeveralLights", [](QuadCase& c) {
    Light a = point({-1, 1, 2}, {0.3f, 0.2f, 0.1f}, {1, 0.2f, 0});
    a.specular = {1, 0.8f, 0.6f};
    Light b = spot({1, 0, 3}, {-0.2f, 0, -1}, 30, 1, {0.2f, 0.4f, 0.6f});
    b.specular = {0.5f, 0.5f, 1};
    c.scene.lights = {a, b};
    c.scene.material.shininess = 64;
    c.scene.lighting_model = LightingModel{Rung::BlinnPhong};
  });
  add("FlatFaceNormal", [](QuadCase& c) {
    Light light = point({1, 1, 3}, {0.7f, 0.7f, 0.7f}, {1, 0.1f, 0});
    light.specular = {1, 1, 1};
    c.scene.lights = {light, directional({0.3f, -0.2f, -1}, {0, 0.3f, 0})};
    c.scene.camera.position = {1.5f, 1, 5};
    c.scene.lighting_model = LightingModel{Rung::Flat};
  });
  // Gouraud: the sum at the quad's four corners, interpolated across its two triangles. The
  // highlight in the middle of the quad is not at a corner: the reference has none either.
  add("GouraudInterpolatesTheCorners", [](QuadCase& c) {
    Light light = point({0.5f, 0.3f, 2}, {0.8f, 0.8f, 0.8f}, {1, 0.1f, 0});
    light.specular = {1, 1, 1};
    c.scene.lights = {light};
    c.scene.ambient = glm::vec3(0.05f);
    c.scene.material.shininess = 8;
    c.scene.camera.position = {1, 0.5f, 6};
    c.scene.lighting_model = LightingModel{Rung::Gouraud};
  });
  add("GouraudSeveralLights", [](QuadCase& c) {
    c.emissive_factor = {0.1f, 0.0f, 0.05f};
    c.scene.lights = {point({-2, 1, 3}, {0.5f, 0.3f, 0.2f}, {1, 0.2f, 0}),
                      directional({0.3f, -0.2f, -1}, {0, 0.3f, 0}),
                      spot({0, 0, 4}, {0, 0, -1}, 40, 1, {0.2f, 0.2f, 0.6f})};
    c.scene.lighting_model = LightingModel{Rung::Gouraud};
  });
  add("SrgbEncoded", [](QuadCase& c) {
    Light light = point({1, 1, 3}, {0.5f, 0.2f, 0.05f}, {1, 0.3f, 0});
    light.specular = {0.4f, 0.4f, 0.4f};
    c.scene.lights = {light};
    c.scene.ambient = glm::vec3(0.02f);
    c.scene.render.encoding = OutputEncoding::Srgb;
  });
  add("SpecularTermOff", [](QuadCase& c) {
    Light light = point({1, 1, 3}, {0.5f, 0.5f, 0.5f});
    light.specular = {1, 1, 1};
    c.scene.lights = {light};
    c.scene.terms.specular = false;
  });
  add("SpecularOnlyDirectional", [](QuadCase& c) {
    Light light = directional({0.2f, 0.1f, -1}, {0, 0, 0});
    light.specular = {0.8f, 0.9f, 1.0f};
    c.scene.lights = {light};
    c.scene.material = {{1, 1, 1}, 8};
  });
  // Specular on some lights of a type and not on others: the compiled-in specular masks
  // (ShaderVariant) must pick the right ones.
  add("SpecularOnSomeLightsOfEachType", [](QuadCase& c) {
    c.scene.material.shininess = 12;
    c.scene.lights = {point({-1.5f, 1, 3}, {0.3f, 0.2f, 0.1f}),
                      point({1.5f, -1, 3}, {0.2f, 0.3f, 0}),
                      directional({0.3f, 0.2f, -1}, {0.1f, 0.1f, 0.2f}),
                      directional({-0.3f, 0, -1}, {0.1f, 0, 0.1f}),
                      spot({0, 1.5f, 4}, {0, -0.3f, -1}, 30, 1, {0.2f, 0.2f, 0.2f}),
                      spot({1, 0, 4}, {-0.2f, 0, -1}, 25, 1, {0, 0.2f, 0.3f})};
    c.scene.lights[1].specular = {1, 0.8f, 0.6f};  // point 2 of 2
    c.scene.lights[2].specular = {0.5f, 0.5f, 1};  // directional 1 of 2
    c.scene.lights[4].specular = {0.7f, 1, 0.7f};  // spot 1 of 2
  });
  add("DisabledLight", [](QuadCase& c) {
    c.scene.ambient = glm::vec3(0.1f);
    c.scene.lights = {point({0, 0, 2}, {1, 1, 1}), directional({0, 0, -1}, {0, 1, 0})};
    c.scene.lights[0].enabled = false;
  });
  add("MovedCamera", [](QuadCase& c) {
    c.scene.camera.position = {3, 2, 5};
    c.scene.camera.target = {0.5f, 0, 0};
    c.scene.lights = {point({0, 2, 3}, {1, 1, 1}, {1, 0.2f, 0}),
                      spot({2, 0, 4}, {-0.4f, 0, -1}, 30, 1, {0.2f, 0.4f, 1})};
  });
  add("ModelTransform", [](QuadCase& c) {
    c.scene.transform.translation = {0.5f, -0.3f, -1};
    c.scene.transform.rotation_deg = {-30, 25, 10};
    c.scene.transform.scale = {1.2f, 0.9f, 1};
    c.scene.transform.uniform_scale = false;
    c.scene.lights = {point({1, 2, 3}, {1, 1, 1}, {1, 0.1f, 0}),
                      directional({0, -1, -1}, {0.3f, 0.3f, 0})};
  });
  add("SeveralPointLights", [](QuadCase& c) {
    for (int i = 0; i < kMaxLightsPerType; ++i) {
      const float angle = float(i) * 0.785f;
      c.scene.lights.push_back(point({3 * std::cos(angle), 3 * std::sin(angle), 1.5f},
                                     {0.25f, 0.1f * float(i % 3), 0.3f}, {1, 0.5f, 0}));
    }
  });
  add("SeveralSpotLights", [](QuadCase& c) {
    c.scene.lights = {spot({-2, 0, 4}, {0, 0, -1}, 15, 1, {1, 0, 0}),
                      spot({2, 0, 4}, {0, 0, -1}, 20, 0.5f, {0, 1, 0}),
                      spot({0, 2, 4}, {0, -0.3f, -1}, 25, 2, {0, 0, 1})};
  });
  add("SeveralDirectionalLights", [](QuadCase& c) {
    c.scene.lights = {directional({1, 0, -1}, {0.4f, 0, 0}), directional({-1, 0, -1}, {0, 0.4f, 0}),
                      directional({0, 1, -1}, {0, 0, 0.4f})};
  });
  add("EmissiveAndFactor", [](QuadCase& c) {
    c.emissive_factor = {0.2f, 0.0f, 0.1f};
    c.base_color_factor = {0.8f, 0.6f, 1.0f, 1.0f};
    c.scene.ambient = glm::vec3(0.1f);
    c.scene.lights = {point({0, 0, 3}, {0.6f, 0.6f, 0.6f})};
  });
  add("DoubleSidedSeenFromBehind", [](QuadCase& c) {
    c.double_sided = true;
    c.scene.camera.position = {1, 0.5f, -6};
    c.scene.ambient = glm::vec3(0.1f);
    c.scene.lights = {point({0, 1, -2}, {1, 1, 1}, {1, 0.1f, 0}),  // lights the back
                      point({0, 0, 3}, {1, 0, 0})};                // in front: must not
  });
  add("MirroringModelTransform", [](QuadCase& c) {
    c.scene.transform.scale = {-1, 1, 1};  // flips the winding: the quad must not be culled
    c.scene.transform.uniform_scale = false;
    c.scene.lights = {point({1, 1, 2}, {1, 1, 1})};
  });
  add("ReportSceneCorrected", [](QuadCase& c) {
    c.scene.ambient = glm::vec3(0.1f);
    c.scene.lights = {point({-8, 0, 0}, {1, 0, 0}, {1, 0.3f, 0}),
                      directional({0, 0, -1}, {0, 1, 0}), spot({0, 0, 5}, {0, 0, -1}, 18, 0.5f)};
  });
  add("ReportExactVariant", [](QuadCase& c) {
    c.scene.ambient = glm::vec3(0.1f);
    c.scene.lighting_model = LightingModel{Rung::Phong, Code::Report};
    c.scene.camera.position = {1, 0.5f, 6};
    c.scene.lights = {point({-8, 0, 0}, {1, 0, 0}, {1, 0.3f, 0}),
                      directional({0, 0, -6}, {0, 1, 0}), spot({0, 0, 5}, {0, 0, -1}, 18, 0.5f),
                      point({0, 0, -2}, {0.5f, 0.5f, 0.5f})};  // behind: subtracts colour
  });
  // clang-format on
  return cases;
}

class QuadRenderTest : public test::WithHeadlessGl<::testing::TestWithParam<QuadCase>, 160, 120> {};

// Draws case `c` with `renderer` and compares every interior pixel with the CPU reference.
void expectMatchesReference(Renderer& renderer, const QuadCase& c) {
  const ModelData quad =
      test::makeQuadModel(c.base_color_factor, c.emissive_factor, c.double_sided);
  renderer.setModel(quad);
  renderer.draw(c.scene, c.scene.render.width, c.scene.render.height);
  const ImageRGBA8 actual = readPixels(c.scene.render.width, c.scene.render.height);
  ASSERT_NO_THROW(checkGlError("after a frame"));

  const test::ReferenceFrame reference = test::renderReference(c.scene, quad);
  // Every case must see a substantial part of the quad, or it would test nothing.
  ASSERT_GT(reference.interior_count, c.scene.render.width * c.scene.render.height / 4);
  const test::PixelAgreement agreement = test::compareInterior(reference, actual, kTolerance);
  EXPECT_GE(agreement.share(), kMinShareWithin)
      << agreement.compared - agreement.within << " of " << agreement.compared
      << " interior pixels differ by more than " << kTolerance << "/255; worst " << agreement.worst
      << " at (" << agreement.worst_x << ", " << agreement.worst_y << ")";
}

TEST_P(QuadRenderTest, MatchesCpuReferenceAtInteriorPixels) {
  expectMatchesReference(renderer(), GetParam());
}

// The viewer's programs, with the light counts compiled in, obey the same equations.
TEST_P(QuadRenderTest, MatchesCpuReferenceWithCompiledInLightCounts) {
  expectMatchesReference(compiledInRenderer(), GetParam());
}

// A single-sided face seen from behind is culled (glTF's rule): the frame is the background.
TEST_F(QuadRenderTest, SingleSidedFaceIsCulledFromBehind) {
  Scene scene = baseScene();
  scene.camera.position = {0, 0, -6};
  scene.ambient = glm::vec3(1.0f);
  renderer().setModel(test::makeQuadModel());
  renderer().draw(scene, scene.render.width, scene.render.height);
  const ImageRGBA8 actual = readPixels(scene.render.width, scene.render.height);
  // {0.1, 0.2, 0.3} · 255: 25.5 and 76.5 may round either way; the lit quad would be far off.
  const float background[3] = {25.5f, 51.0f, 76.5f};
  int differing = 0;
  for (int y = 0; y < actual.height; ++y) {
    for (int x = 0; x < actual.width; ++x) {
      for (int ch = 0; ch < 3; ++ch) {
        differing += std::fabs(actual.pixel(x, y)[ch] - background[ch]) > 1.0f;
      }
    }
  }
  EXPECT_EQ(differing, 0);
}

// Gouraud is not Phong drawn again: a highlight between the corners, which Phong shows, is lost
// (the case above checks how Gouraud's frame is made; this, that it is another frame).
TEST_F(QuadRenderTest, GouraudLosesAHighlightBetweenTheCorners) {
  const auto cases = quadCases();
  const auto found = std::find_if(cases.begin(), cases.end(), [](const QuadCase& c) {
    return c.name == "GouraudInterpolatesTheCorners";
  });
  ASSERT_NE(found, cases.end());
  Scene scene = found->scene;
  renderer().setModel(test::makeQuadModel());
  const auto brightest = [&](LightingModel model) {
    scene.lighting_model = model;
    renderer().draw(scene, scene.render.width, scene.render.height);
    const ImageRGBA8 frame = readPixels(scene.render.width, scene.render.height);
    int out = 0;
    for (std::size_t i = 0; i < frame.pixels.size(); i += 4)
      out = std::max(out, int(frame.pixels[i]) + frame.pixels[i + 1] + frame.pixels[i + 2]);
    return out;
  };
  const int phong = brightest(LightingModel{Rung::Phong, Code::Corrected});
  const int gouraud = brightest(LightingModel{Rung::Gouraud});
  EXPECT_GE(phong, 3 * 250) << "Phong's highlight is white";
  EXPECT_LT(gouraud, phong - 150) << "Gouraud's brightest pixel, summed over R, G and B";
}

INSTANTIATE_TEST_SUITE_P(Scenes, QuadRenderTest, ::testing::ValuesIn(quadCases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace phong
