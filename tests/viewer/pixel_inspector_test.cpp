// The viewer's pixel inspector without a window: a probed sample kept in world space gives back
// the same eye-space breakdown as explainShade, stays on its pixel, follows a moved light and a
// moved camera; the arrows are N, V, L and R of the lit lights, each labelled.
#include <gtest/gtest.h>

#include "shading/phong_reference.h"
#include "viewer/pixel_inspector.h"
#include "viewer/plot.h"
#include "viewer/scene_edit.h"

namespace phong {
namespace {

Scene twoLights() {
  Scene scene;
  scene.camera.position = {0, 0, 5};
  Light point;
  point.position = {2, 3, 4};
  point.diffuse = glm::vec3(0.8f);
  point.specular = glm::vec3(1.0f);
  point.attenuation = {1, 0.1f, 0};
  Light spot;
  spot.type = LightType::Spot;
  spot.position = {0, 0, 3};
  spot.direction = {0, 0, -1};
  spot.diffuse = {0.2f, 0.5f, 0};
  spot.cutoff_deg = 20;
  scene.lights = {point, spot};
  return scene;
}

// The sample the probe would read at the sphere's front point (0, 0, 1), seen from (0, 0, 5).
SurfaceSample frontOfSphere(const Scene& scene) {
  SurfaceSample sample;
  sample.position_eye = glm::vec3(scene.camera.view() * glm::vec4(0, 0, 1, 1));
  sample.normal_eye = glm::vec3(scene.camera.view() * glm::vec4(0, 0, 1, 0));
  sample.kd = {0.5f, 0.6f, 0.7f};
  return sample;
}

TEST(PixelInspector, TheBreakdownIsTheReferencesAtTheProbedPoint) {
  const Scene scene = twoLights();
  const SurfaceSample sample = frontOfSphere(scene);
  const PickedPoint point = pickedPoint(sample, scene.camera.view());
  EXPECT_NEAR(glm::length(point.position_world - glm::vec3(0, 0, 1)), 0.0f, 1e-5f);
  const PixelInspection inspection = inspectPoint(point, scene, 640, 480);
  const ShadeTerms expected = explainShade(scene, scene.camera.view(), sample);
  EXPECT_NEAR(glm::length(inspection.terms.clamped - expected.clamped), 0.0f, 1e-6f);
  ASSERT_EQ(inspection.terms.lights.size(), 2u);
  EXPECT_TRUE(inspection.terms.lights[1].cos_theta.has_value());  // the spot's angle is there
  EXPECT_EQ(inspection.reference_8bit, eightBitColour(expected.clamped));
  // The front point is the middle of the frame.
  ASSERT_TRUE(inspection.pixel.has_value());
  EXPECT_EQ(*inspection.pixel, glm::ivec2(320, 240));
}

TEST(PixelInspector, ItFollowsTheSceneAsItIsNow) {
  Scene scene = twoLights();
  const PickedPoint point = pickedPoint(frontOfSphere(scene), scene.camera.view());
  const PixelInspection before = inspectPoint(point, scene, 640, 480);
  scene.lights[0].position.x += 1.0f;  // D, four times
  const PixelInspection after = inspectPoint(point, scene, 640, 480);
  EXPECT_NE(before.terms.lights[0].l_eye, after.terms.lights[0].l_eye);
  // The camera orbits: the point stays where it is in the world, so its pixel moves, and the
  // eye-space P is the point seen from the new camera.
  scene.camera.position = {3, 0, 4};
  const PixelInspection turned = inspectPoint(point, scene, 640, 480);
  ASSERT_TRUE(turned.pixel.has_value());
  EXPECT_NE(*turned.pixel, *before.pixel);
  EXPECT_NEAR(glm::length(turned.terms.p_eye), glm::length(glm::vec3(3, 0, 4) - glm::vec3(0, 0, 1)),
              1e-4f);
  // Behind the camera: no pixel.
  scene.camera.position = {0, 0, -5};
  scene.camera.target = {0, 0, -10};
  EXPECT_FALSE(inspectPoint(point, scene, 640, 480).pixel.has_value());
}

// Under Gouraud the breakdown is the sum at the point's triangle, which the pick keeps (world
// space) and brings back into eye space as the camera moves: the headless reference's sum.
TEST(PixelInspector, GouraudSumsAtThePickedTrianglesVertices) {
  Scene scene = twoLights();
  scene.lighting_model = LightingModel{Rung::Gouraud};
  SurfaceSample sample = frontOfSphere(scene);
  const glm::mat4 view = scene.camera.view();
  const auto eye = [&](glm::vec3 p, glm::vec3 n) {
    return SurfaceVertex{glm::vec3(view * glm::vec4(p, 1.0f)), glm::vec3(view * glm::vec4(n, 0))};
  };
  // A coarse triangle around the front point, its normals leaning out as a sphere's do.
  sample.triangle = {{eye({-0.6f, -0.4f, 0.8f}, {-0.6f, -0.4f, 0.8f}),
                      eye({0.7f, -0.3f, 0.75f}, {0.7f, -0.3f, 0.75f}),
                      eye({-0.1f, 0.7f, 0.85f}, {-0.1f, 0.7f, 0.85f})}};
  sample.position_eye = ((*sample.triangle)[0].position_eye + (*sample.triangle)[1].position_eye +
                         (*sample.triangle)[2].position_eye) /
                        3.0f;
  const ShadeTerms expected = explainShade(scene, view, sample);
  ASSERT_TRUE(expected.gouraud && expected.gouraud->from_triangle);
  const PickedPoint point = pickedPoint(sample, view);
  ASSERT_TRUE(point.triangle_world.has_value());
  const PixelInspection picked = inspectPoint(point, scene, 640, 480);
  ASSERT_TRUE(picked.terms.gouraud && picked.terms.gouraud->from_triangle);
  EXPECT_NEAR(glm::length(picked.terms.sum - expected.sum), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::length(picked.terms.gouraud->barycentric - glm::vec3(1.0f / 3.0f)), 0.0f, 1e-4f);
  // Not Phong's sum at P: the highlight of the point light is not at a vertex.
  Scene phong = scene;
  phong.lighting_model = LightingModel{Rung::Phong, Code::Corrected};
  EXPECT_GT(glm::length(explainShade(phong, view, sample).sum - expected.sum), 1e-3f);
  // The camera turns: the same world triangle, the same weights.
  scene.camera.position = {2, 1, 4};
  const PixelInspection turned = inspectPoint(point, scene, 640, 480);
  EXPECT_NEAR(glm::length(turned.terms.gouraud->barycentric - glm::vec3(1.0f / 3.0f)), 0.0f, 1e-4f);
}

TEST(PixelInspector, ArrowsAreNVAndEachLitLightsLAndR) {
  Scene scene = twoLights();
  const PixelInspection inspection =
      inspectPoint(pickedPoint(frontOfSphere(scene), scene.camera.view()), scene, 640, 480);
  std::vector<GizmoVertex> lines;
  std::vector<ArrowLabel> labels;
  buildInspectorArrows(inspection, scene, 0.5f, -1, lines, labels);
  std::vector<std::string> names;
  for (const ArrowLabel& label : labels) names.push_back(label.text);
  EXPECT_EQ(names, (std::vector<std::string>{"N", "V", "L1", "R1", "L2", "R2"}));
  EXPECT_EQ(lines.size(), labels.size() * 6);  // a shaft and a two-line head each
  // N at the front of the sphere points along +Z in the world, and is `length` long.
  EXPECT_NEAR(glm::length(lines[1].position - (glm::vec3(0, 0, 1) + glm::vec3(0, 0, 0.5f))), 0.0f,
              1e-4f);
  // A light that is off gets no arrow; the hovered light's is longer.
  scene.lights[1].enabled = false;
  buildInspectorArrows(inspectPoint(inspection.point, scene, 640, 480), scene, 0.5f, 0, lines,
                       labels);
  ASSERT_EQ(labels.size(), 4u);
  EXPECT_GT(glm::length(labels[2].tip_world - inspection.point.position_world), 0.5f * 1.3f);
}

}  // namespace
}  // namespace phong

namespace phong {
namespace {

// A light that is off draws no gizmo; a directional light's arrow keeps off the middle of the
// view, where the model is, whichever way it points.
TEST(Gizmos, OffLightsDrawNothingAndArrowsKeepOffTheMiddle) {
  Scene scene;
  scene.camera.position = {0, 0, 6};
  scene.camera.target = {0, 0, 0};
  Light off;
  off.enabled = false;
  scene.lights = {off};
  std::vector<GizmoVertex> lines;
  buildGizmoLines(scene, 0, lines);
  EXPECT_TRUE(lines.empty());
  Light directional;
  directional.type = LightType::Directional;
  const float half_height = 6.0f * std::tan(glm::radians(scene.camera.fov_y_deg) * 0.5f);
  for (const glm::vec3 d : {glm::vec3(0, -1, 0), glm::vec3(1, 1, 0), glm::vec3(-1, 0.2f, -1),
                            glm::vec3(0, 0, -1), glm::vec3(0.3f, -0.5f, 1)}) {
    directional.direction = d;
    scene.lights = {directional};
    buildGizmoLines(scene, 0, lines);
    ASSERT_FALSE(lines.empty());
    for (const GizmoVertex& v : lines) {
      // Off the line of sight through the target, in the view's plane (x, y here).
      EXPECT_GT(glm::length(glm::vec2(v.position.x, v.position.y)), 0.4f * half_height)
          << d.x << " " << d.y << " " << d.z;
    }
  }
}

// The spot's cone gizmo is drawn along the axis the shading uses: the scene's direction in the
// corrected model, the eye → light line in report-exact (docs/lighting.md, item 4).
TEST(Gizmos, TheSpotConeFollowsTheAxisTheModelUses) {
  Scene scene;
  scene.camera.position = {0, 0, 4};
  Light spot;
  spot.type = LightType::Spot;
  spot.position = {0, 0, 5};    // behind the camera: the eye → light line is +Z
  spot.direction = {0, 0, -1};  // the scene's axis: -Z
  scene.lights = {spot};
  const auto farthestZ = [&](LightingModel model) {
    scene.lighting_model = model;
    std::vector<GizmoVertex> lines;
    buildGizmoLines(scene, 0, lines);
    float lowest = 1e9f, highest = -1e9f;
    for (const GizmoVertex& v : lines) {
      lowest = std::min(lowest, v.position.z);
      highest = std::max(highest, v.position.z);
    }
    return std::make_pair(lowest, highest);
  };
  const auto corrected = farthestZ(LightingModel{Rung::Phong, Code::Corrected});
  const auto report = farthestZ(LightingModel{Rung::Phong, Code::Report});
  // The cone reaches past the star's size on one side only: -Z corrected, +Z report-exact.
  EXPECT_LT(corrected.first, report.first - 0.2f);
  EXPECT_GT(report.second, corrected.second + 0.2f);
}

}  // namespace
}  // namespace phong

namespace phong {
namespace {

// The plots' ticks: 1, 2 or 5 times a power of ten, about as many as asked.
TEST(Plot, TickStepsAreRoundNumbers) {
  EXPECT_FLOAT_EQ(niceTickStep(20.0f, 5), 5.0f);
  EXPECT_FLOAT_EQ(niceTickStep(90.0f, 5), 20.0f);
  EXPECT_FLOAT_EQ(niceTickStep(1.05f, 4), 0.5f);
  EXPECT_FLOAT_EQ(niceTickStep(100.0f, 5), 20.0f);
  EXPECT_FLOAT_EQ(niceTickStep(3.0f, 4), 1.0f);
}

}  // namespace
}  // namespace phong

namespace phong {
namespace {

// A light outside the view is pointed at from the view's edge, the way it lies; one in view,
// or at infinity, is not. "+ point" puts its light in view.
TEST(Gizmos, LightsOutsideTheViewGetAnEdgeMarker) {
  Camera camera;  // at (0, 0, 6), looking at the origin
  Light light;
  light.position = {0, 0, 0};
  EXPECT_FALSE(offscreenMarker(light, camera, 4.0f / 3.0f).has_value());
  light.position = {50, 0, 0};  // far to the right
  auto marker = offscreenMarker(light, camera, 4.0f / 3.0f);
  ASSERT_TRUE(marker.has_value());
  EXPECT_GT(marker->direction.x, 0.99f);
  EXPECT_NEAR(marker->at_ndc.x, 0.92f, 1e-4f);
  light.position = {-1, 0, 20};  // behind the camera, a little to the left: the left edge
  marker = offscreenMarker(light, camera, 4.0f / 3.0f);
  ASSERT_TRUE(marker.has_value());
  EXPECT_LT(marker->direction.x, 0.0f);
  light.type = LightType::Directional;
  EXPECT_FALSE(offscreenMarker(light, camera, 4.0f / 3.0f).has_value());

  ViewerState state;
  ASSERT_TRUE(addLight(state, LightType::Point));
  EXPECT_FALSE(offscreenMarker(state.scene.lights.back(), state.scene.camera, 16.0f / 9.0f));
  EXPECT_TRUE(projectToPixel(state.scene.lights.back().position, state.scene.camera, 640, 360));
}

}  // namespace
}  // namespace phong
