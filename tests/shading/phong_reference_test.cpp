// The CPU reference against values computed by hand from docs/lighting.md.
#include <cmath>

#include <gtest/gtest.h>

#include "shading/phong_reference.h"

namespace phong {
namespace {

// A fragment at the eye-space origin plane z = -6 (camera at (0,0,6) looking at the world
// origin), normal towards the eye, white Kd.
Scene cameraAt6() {
  Scene scene;
  scene.ambient = glm::vec3(0.0f);
  return scene;
}

SurfaceSample originSample(glm::vec3 kd = glm::vec3(1.0f)) {
  SurfaceSample s;
  s.position_eye = {0, 0, -6};
  s.normal_eye = {0, 0, 1};
  s.kd = kd;
  return s;
}

TEST(Attenuation, ReportForms) {
  EXPECT_FLOAT_EQ(attenuationFactor({1, 0, 0}, 5), 1.0f);
  EXPECT_FLOAT_EQ(attenuationFactor({1, 1, 0}, 4), 0.2f);
  EXPECT_FLOAT_EQ(attenuationFactor({1, 0, 1}, 3), 0.1f);
  EXPECT_FLOAT_EQ(attenuationFactor({1, 0.3f, 0}, 10), 0.25f);
  EXPECT_FLOAT_EQ(attenuationFactor({1, 0.3f, 0}, 0), 1.0f);  // c0 = 1 keeps d = 0 finite
}

TEST(SpotFactor, InsideEdgeAndOutside) {
  EXPECT_FLOAT_EQ(spotFactor(1.0f, 18, 0.5f), 1.0f);  // on the axis
  const float cos_e = std::cos(glm::radians(18.0f));
  EXPECT_FLOAT_EQ(spotFactor(cos_e, 18, 0.5f), 0.0f);  // on the cone: not inside
  EXPECT_FLOAT_EQ(spotFactor(cos_e - 0.01f, 18, 0.5f), 0.0f);
  const float half = 0.5f * (1.0f + cos_e);
  EXPECT_NEAR(spotFactor(half, 18, 0.5f), std::sqrt(0.5f), 1e-6);
  EXPECT_NEAR(spotFactor(half, 18, 2.0f), 0.25f, 1e-6);
  EXPECT_FLOAT_EQ(spotFactor(half, 18, 0.0f), 1.0f);
}

TEST(ShadeReference, AmbientIsIaTimesKd) {
  Scene scene = cameraAt6();
  scene.ambient = {0.2f, 0.4f, 0.5f};
  const glm::vec3 c = shadeReference(scene, scene.camera.view(), originSample({0.5f, 0.5f, 1}));
  EXPECT_NEAR(c.r, 0.1f, 1e-6);
  EXPECT_NEAR(c.g, 0.2f, 1e-6);
  EXPECT_NEAR(c.b, 0.5f, 1e-6);
}

TEST(ShadeReference, ReportRedLightAtMinus8) {
  // Light at world (-8, 0, 0), fragment at world origin: d = 8, L = (-1, 0, 0) ⟂ N → N·L = 0.
  // Move the fragment's normal to face the light at 60°: N·L = cos 60° = 0.5.
  Scene scene = cameraAt6();
  Light red;
  red.position = {-8, 0, 0};
  red.diffuse = {1, 0, 0};
  red.attenuation = {1, 0.3f, 0};
  scene.lights = {red};
  SurfaceSample s = originSample();
  s.normal_eye = {-std::sin(glm::radians(30.0f)), 0, std::cos(glm::radians(30.0f))};
  const glm::vec3 c = shadeReference(scene, scene.camera.view(), s);
  // f_att = 1 / (1 + 0.3·8) = 1/3.4; N·L = (−sin30)(−1) = 0.5.
  EXPECT_NEAR(c.r, 0.5f / 3.4f, 1e-6);
  EXPECT_FLOAT_EQ(c.g, 0.0f);
}

TEST(ShadeReference, FartherLightIsDimmer) {
  // The report's comparison: the light at (0,0,-6) vs (0,0,-12), seen from a fragment behind it
  // facing away from the camera (normal (0,0,-1) in world space).
  Scene scene = cameraAt6();
  Light light;
  light.attenuation = {1, 0.3f, 0};
  SurfaceSample s = originSample();
  s.normal_eye = {0, 0, -1};
  light.position = {0, 0, -6};
  scene.lights = {light};
  const float near_value = shadeReference(scene, scene.camera.view(), s).r;
  scene.lights[0].position = {0, 0, -12};
  const float far_value = shadeReference(scene, scene.camera.view(), s).r;
  EXPECT_NEAR(near_value, 1.0f / 2.8f, 1e-6);
  EXPECT_NEAR(far_value, 1.0f / 4.6f, 1e-6);
}

TEST(ShadeReference, DirectionalComesFromMinusDirection) {
  Scene scene = cameraAt6();
  Light green;
  green.type = LightType::Directional;
  green.direction = {0, 0, -1};
  green.diffuse = {0, 1, 0};
  scene.lights = {green};
  EXPECT_NEAR(shadeReference(scene, scene.camera.view(), originSample()).g, 1.0f, 1e-6);
  scene.lights[0].direction = {0, 0, 1};  // travelling away from the surface: unlit
  EXPECT_FLOAT_EQ(shadeReference(scene, scene.camera.view(), originSample()).g, 0.0f);
}

TEST(ShadeReference, SpecularIsPhongNotBlinn) {
  // Light and eye 45° either side of N in the XZ plane... put the light straight along N
  // and the eye straight along N: R = N, R·V = 1 → spec = 1. Then tilt the light by 20°:
  // R is tilted by −20°, R·V = cos 20°, spec = cos(20°)^α (Blinn would use cos(10°)^α).
  Scene scene = cameraAt6();
  scene.material.shininess = 10;
  scene.material.specular = {1, 1, 1};
  Light light;
  light.type = LightType::Directional;
  light.diffuse = {0, 0, 0};
  light.specular = {1, 1, 1};
  const float a = glm::radians(20.0f);
  light.direction = -glm::vec3(std::sin(a), 0, std::cos(a));
  scene.lights = {light};
  const glm::vec3 c = shadeReference(scene, scene.camera.view(), originSample());
  EXPECT_NEAR(c.r, std::pow(std::cos(a), 10.0f), 1e-5);
}

TEST(ShadeReference, SpecularIsZeroWhenLightIsBehind) {
  Scene scene = cameraAt6();
  Light light;
  light.type = LightType::Directional;
  light.direction = {0, 0, 1};
  light.specular = {1, 1, 1};
  scene.lights = {light};
  EXPECT_EQ(shadeReference(scene, scene.camera.view(), originSample()), glm::vec3(0));
}

TEST(ShadeReference, SpotOnAxisAndOutside) {
  Scene scene = cameraAt6();
  Light spot;
  spot.type = LightType::Spot;
  spot.position = {0, 0, 5};
  spot.direction = {0, 0, -1};
  spot.cutoff_deg = 18;
  spot.exponent = 0.5f;
  spot.diffuse = {0.3f, 0.5f, 0};
  scene.lights = {spot};
  const glm::vec3 on_axis = shadeReference(scene, scene.camera.view(), originSample());
  EXPECT_NEAR(on_axis.r, 0.3f, 1e-6);  // s = 1, f_att = 1, N·L = 1
  EXPECT_NEAR(on_axis.g, 0.5f, 1e-6);
  SurfaceSample outside = originSample();
  outside.position_eye = {3, 0, -6};  // 31° off the axis from (0,0,5): outside an 18° cone
  EXPECT_EQ(shadeReference(scene, scene.camera.view(), outside), glm::vec3(0));
}

TEST(ShadeReference, DisabledLightAndClamp) {
  Scene scene = cameraAt6();
  Light light;
  light.type = LightType::Directional;
  light.diffuse = {1, 1, 1};
  scene.lights = {light, light, light};
  EXPECT_EQ(shadeReference(scene, scene.camera.view(), originSample()), glm::vec3(1));  // clamp
  for (Light& l : scene.lights) l.enabled = false;
  EXPECT_EQ(shadeReference(scene, scene.camera.view(), originSample()), glm::vec3(0));
}

TEST(ShadeReportExact, UnclampedNdotLSubtracts) {
  Scene scene = cameraAt6();
  scene.ambient = glm::vec3(0.5f);
  scene.lighting_model = LightingModel{Rung::Phong, Code::Report};
  Light light;
  light.position = {0, 0, -3};  // behind the surface
  light.attenuation = {1, 0, 0};
  light.diffuse = {0.2f, 0.2f, 0.2f};
  scene.lights = {light};
  const glm::vec3 c = shadeReference(scene, scene.camera.view(), originSample());
  EXPECT_NEAR(c.r, 0.5f - 0.2f, 1e-6);  // N·L = −1
}

TEST(ShadeReportExact, DistanceIsFromTheEye) {
  Scene scene = cameraAt6();
  scene.lighting_model = LightingModel{Rung::Phong, Code::Report};
  Light light;
  light.position = {0, 0, 2};  // eye space (0, 0, -4): 4 from the eye, 2 from the fragment
  light.attenuation = {1, 1, 0};
  scene.lights = {light};
  EXPECT_NEAR(shadeReference(scene, scene.camera.view(), originSample()).r, 1.0f / 5.0f, 1e-6);
  scene.lighting_model = LightingModel{Rung::Phong, Code::Corrected};
  EXPECT_NEAR(shadeReference(scene, scene.camera.view(), originSample()).r, 1.0f / 3.0f, 1e-6);
}

TEST(ShadeReportExact, DirectionalIsAttenuatedSpotHasNoNdotL) {
  Scene scene = cameraAt6();
  scene.lighting_model = LightingModel{Rung::Phong, Code::Report};
  Light green;
  green.type = LightType::Directional;
  green.direction = {0, 0, -6};  // the report's Pl3 = (0, 0, 6), w = 0
  green.diffuse = {0, 1, 0};
  scene.lights = {green};
  EXPECT_NEAR(shadeReference(scene, scene.camera.view(), originSample()).g, 1.0f / 2.8f, 1e-6);

  Light spot;
  spot.type = LightType::Spot;
  // Eye space (0, 0, −1): D = normalize(view·(Pl, 1)) = (0, 0, −1).
  spot.position = {0, 0, 5};
  spot.direction = {1, 0, 0};  // ignored by the report's code
  spot.cutoff_deg = 18;
  spot.exponent = 0.5f;
  spot.diffuse = {1, 1, 1};
  spot.attenuation = {1, 1, 0};  // ignored too: no f_att
  scene.lights = {spot};
  SurfaceSample facing_away = originSample();
  facing_away.normal_eye = {0, 0, -1};  // N·L = −1: ignored, the spot adds lp·Il·Kd = 1
  EXPECT_EQ(shadeReference(scene, scene.camera.view(), facing_away), glm::vec3(1));
  scene.lighting_model = LightingModel{Rung::Phong, Code::Corrected};
  EXPECT_EQ(shadeReference(scene, scene.camera.view(), facing_away), glm::vec3(0));
}

}  // namespace
}  // namespace phong
