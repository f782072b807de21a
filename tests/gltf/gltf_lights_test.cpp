// KHR_lights_punctual and cameras from glTF files in the shape Blender's exporter writes them:
// lights on nodes with rotations, a spot with inner = 0 and with inner = outer, a light of
// intensity 0, extras; a light under a scaled and rotated parent; malformed extensions. Then the
// mapping to Phong (load/model_lights.h) and the scenes that use it.
#include <cmath>

#include <gtest/gtest.h>

#include "gltf/gltf_loader.h"
#include "load/load_input.h"
#include "load/model_lights.h"
#include "scene/scene_json.h"
#include "shading/phong_reference.h"
#include "support/gltf_builders.h"
#include "util/error.h"
#include "util/text.h"

namespace phong {
namespace {

using nlohmann::json;
using test::Asset;
using test::TempDir;

constexpr float kPi = 3.14159265f;

// The quad plus Blender's light block and light nodes under the scene's root. `light_nodes` is
// always built with json::array: a one-element brace list is the element itself under clang.
Asset withLights(json lights, json light_nodes) {
  Asset asset = test::makeQuad();
  asset.doc["extensionsUsed"] = {"KHR_lights_punctual"};
  asset.doc["extensions"]["KHR_lights_punctual"]["lights"] = std::move(lights);
  for (json& node : light_nodes) {
    asset.doc["scenes"][0]["nodes"].push_back(asset.doc["nodes"].size());
    asset.doc["nodes"].push_back(std::move(node));
  }
  return asset;
}

json lightNode(int light, json translation, json rotation = {0, 0, 0, 1}) {
  return {{"name", "LightNode" + std::to_string(light)},
          {"translation", std::move(translation)},
          {"rotation", std::move(rotation)},
          {"extensions", {{"KHR_lights_punctual", {{"light", light}}}}}};
}

// Blender: a point of 1000 W → 54.35 cd, a spot with blend 0 (inner = outer), a soft spot
// (inner = 0), a sun of strength 0, each with the exporter's extras.
json blenderLights() {
  return json::array({{{"name", "Point"},
                       {"type", "point"},
                       {"color", {1, 0.9, 0.8}},
                       {"intensity", 54.35},
                       {"extras", {{"blender_energy", 1000}}}},
                      {{"name", "HardSpot"},
                       {"type", "spot"},
                       {"intensity", 100},
                       {"spot", {{"innerConeAngle", 0.5}, {"outerConeAngle", 0.5}}}},
                      {{"name", "SoftSpot"},
                       {"type", "spot"},
                       {"intensity", 100},
                       {"range", 20},
                       {"spot", {{"innerConeAngle", 0}, {"outerConeAngle", 0.785398}}}},
                      {{"name", "Sun"}, {"type", "directional"}, {"intensity", 0}}});
}

// −90° about X: a light pointing down (−Z becomes −Y), as Blender's default light node is.
const json kPointDown = {-0.7071068, 0, 0, 0.7071068};

TEST(GltfLights, BlenderShapedLightsArePlacedByTheirNodes) {
  TempDir dir;
  const json nodes =
      json::array({lightNode(0, {4, 5, 6}), lightNode(1, {0, 3, 0}, kPointDown),
                   lightNode(2, {1, 2, 3}, kPointDown), lightNode(3, {0, 0, 0}, kPointDown)});
  const ModelData model = loadGltf(test::writeGltf(dir, withLights(blenderLights(), nodes)));
  ASSERT_EQ(model.lights.size(), 4u);
  EXPECT_EQ(model.lights[0].type, ModelLight::Type::Point);
  EXPECT_EQ(model.lights[0].name, "Point");
  test::expectVec(model.lights[0].position, {4, 5, 6});
  test::expectVec(model.lights[0].color, {1, 0.9f, 0.8f});
  EXPECT_FLOAT_EQ(model.lights[0].intensity, 54.35f);
  test::expectVec(model.lights[1].direction, {0, -1, 0});
  EXPECT_FLOAT_EQ(model.lights[1].inner_cone, 0.5f);
  EXPECT_FLOAT_EQ(model.lights[2].outer_cone, 0.785398f);
  EXPECT_EQ(model.lights[3].type, ModelLight::Type::Directional);
  EXPECT_FALSE(test::hasWarning(model, "KHR_lights_punctual is ignored"));
}

TEST(GltfLights, ALightUnderAScaledRotatedParentTakesItsWorldPlaceAndAUnitDirection) {
  TempDir dir;
  Asset asset = withLights(blenderLights(), json::array());
  // Parent: T (1, 0, 0) · R 90° about Y · S 2; child light at (0, 0, 1), no rotation.
  asset.doc["nodes"].push_back(lightNode(0, {0, 0, 1}));
  const int child = int(asset.doc["nodes"].size()) - 1;
  asset.doc["nodes"].push_back({{"translation", {1, 0, 0}},
                                {"rotation", {0, 0.7071068, 0, 0.7071068}},
                                {"scale", {2, 2, 2}},
                                {"children", {child}}});
  asset.doc["scenes"][0]["nodes"].push_back(int(asset.doc["nodes"].size()) - 1);
  const ModelData model = loadGltf(test::writeGltf(dir, asset));
  ASSERT_EQ(model.lights.size(), 1u);
  test::expectVec(model.lights[0].position, {3, 0, 0});    // (1,0,0) + R·S·(0,0,1)
  test::expectVec(model.lights[0].direction, {-1, 0, 0});  // R·(0,0,-1), made unit
}

std::string refusal(const Asset& asset) {
  TempDir dir;
  try {
    loadGltf(test::writeGltf(dir, asset));
  } catch (const Error& error) {
    return error.message();
  }
  return "(loaded)";
}

TEST(GltfLights, MalformedExtensionsAreClearErrors) {
  EXPECT_EQ(refusal(withLights(blenderLights(), json::array({lightNode(7, {0, 0, 0})}))),
            "nodes[1].extensions.KHR_lights_punctual.light: 7 is out of range (4 lights)");
  json negative = blenderLights();
  negative[0]["intensity"] = -1;
  EXPECT_EQ(refusal(withLights(negative, json::array({lightNode(0, {0, 0, 0})}))),
            "KHR_lights_punctual.lights[0].intensity: must be >= 0");
  json wide = blenderLights();
  wide[2]["spot"]["outerConeAngle"] = 2.0;
  EXPECT_EQ(refusal(withLights(wide, json::array({lightNode(2, {0, 0, 0})}))),
            "KHR_lights_punctual.lights[2].spot.outerConeAngle: must be in (0, pi/2]");
  json inverted = blenderLights();
  inverted[1]["spot"]["innerConeAngle"] = 0.6;
  EXPECT_EQ(refusal(withLights(inverted, json::array({lightNode(1, {0, 0, 0})}))),
            "KHR_lights_punctual.lights[1].spot.innerConeAngle: must be in [0, outerConeAngle]");
  Asset no_index = withLights(blenderLights(), json::array());
  no_index.doc["nodes"][0]["extensions"]["KHR_lights_punctual"] = {{"lite", 0}};
  EXPECT_EQ(refusal(no_index), "nodes[0].extensions.KHR_lights_punctual: needs a light index");
}

// Lights the loader cannot honour are refused or warned about once, in words (issue 21).
TEST(GltfLights, LightsThatCannotBeHonouredAreRefusedOrWarnedAboutOnce) {
  json reaches_nowhere = blenderLights();
  reaches_nowhere[0]["range"] = 0;
  EXPECT_EQ(refusal(withLights(reaches_nowhere, json::array({lightNode(0, {0, 0, 0})}))),
            "KHR_lights_punctual.lights[0].range: must be > 0 when given, not 0");
  json blinding = blenderLights();
  blinding[0]["intensity"] = 1e308;
  EXPECT_NE(refusal(withLights(blinding, json::array({lightNode(0, {0, 0, 0})})))
                .find("KHR_lights_punctual.lights[0].intensity: 1"),
            std::string::npos);
  // A spot whose node is scaled to nothing along Z: drawn along -Z, said once.
  json flat_node = lightNode(2, {0, 0, 0});
  flat_node["scale"] = {1, 1, 0};
  TempDir dir;
  const ModelData model =
      loadGltf(test::writeGltf(dir, withLights(blenderLights(), json::array({flat_node}))));
  ASSERT_EQ(model.lights.size(), 1u);
  EXPECT_EQ(model.lights[0].direction, glm::vec3(0, 0, -1));
  ASSERT_EQ(model.warnings.size(), 1u);
  EXPECT_NE(model.warnings[0].find("no direction; it shines along -Z"), std::string::npos)
      << model.warnings[0];
}

// 10 000 lights in a file: the 9 992 past the shader's eight of a type are one warning.
TEST(ModelLights, LightsPastTheLimitAreOneWarning) {
  json lights = json::array(), nodes = json::array();
  for (int i = 0; i < 100; ++i) {
    lights.push_back({{"name", "P" + std::to_string(i)}, {"type", "point"}, {"intensity", 10}});
    nodes.push_back(lightNode(i, {i, 0, 0}));
  }
  TempDir dir;
  const ModelData model = loadGltf(test::writeGltf(dir, withLights(lights, nodes)));
  std::vector<std::string> warnings;
  EXPECT_EQ(phongLightsFromModel(model, warnings).size(), std::size_t(kMaxLightsPerType));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0],
            "100 point lights, at most 8 are drawn: P8 and the 91 after it are dropped");
  // And warnings of one shape print as one line with a count (load/load_input.cpp).
  EXPECT_EQ(messageShape("lights[3] (Lamp): intensity 0"),
            messageShape("lights[12] (Sun.001): intensity 0"));
  EXPECT_NE(messageShape("lights[3] (Lamp): intensity 0"),
            messageShape("lights[3] (Lamp): range 2 is not mapped"));
}

TEST(ModelLights, TheMappingToPhongFollowsDocsLighting) {
  TempDir dir;
  const json nodes =
      json::array({lightNode(0, {4, 5, 6}), lightNode(1, {0, 3, 0}, kPointDown),
                   lightNode(2, {1, 2, 3}, kPointDown), lightNode(3, {0, 0, 0}, kPointDown)});
  const ModelData model = loadGltf(test::writeGltf(dir, withLights(blenderLights(), nodes)));
  std::vector<std::string> warnings;
  const std::vector<Light> lights = phongLightsFromModel(model, warnings);
  ASSERT_EQ(lights.size(), 4u);
  // Point: Il = Is = colour, C = (1, 0, 1/I): f_att = I / (I + d²).
  EXPECT_EQ(lights[0].type, LightType::Point);
  test::expectVec(lights[0].diffuse, {1, 0.9f, 0.8f});
  test::expectVec(lights[0].specular, {1, 0.9f, 0.8f});
  test::expectVec(lights[0].attenuation, {1, 0, 1 / 54.35f});
  // Spots: ε = outer; a hard edge needs no falloff, a soft one a real exponent.
  EXPECT_NEAR(lights[1].cutoff_deg, 0.5f * 180 / kPi, 1e-3);
  EXPECT_LT(lights[1].exponent, 0.05f);
  EXPECT_NEAR(lights[2].cutoff_deg, 45.0f, 1e-3);
  EXPECT_GT(lights[2].exponent, 0.5f);
  test::expectVec(lights[2].direction, {0, -1, 0});
  // The sun of intensity 0 is off, and said so; the soft spot's range is said unmapped.
  EXPECT_FALSE(lights[3].enabled);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("range"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("(SoftSpot)"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("(Sun): intensity 0"), std::string::npos) << warnings[1];
  // Every mapped value passes the scene file's checks.
  Scene scene;
  scene.mesh = "model.gltf";
  scene.lights = lights;
  EXPECT_NO_THROW(validateScene(scene, "mapped"));
}

// The fitted n follows glTF's smooth edge better than its neighbours do.
TEST(ModelLights, TheFittedSpotExponentIsTheLeastSquaresOne) {
  const float inner = 0.2f, outer = 0.6f;
  const float n = fittedSpotExponent(inner, outer);
  const auto error = [&](float exponent) {
    float sum = 0;
    for (int i = 0; i < 200; ++i) {
      const float theta = outer * (i + 0.5f) / 200;
      const float phong = spotFactor(std::cos(theta), outer * 180 / kPi, exponent);
      sum += std::pow(phong - gltfSpotFalloff(theta, inner, outer), 2.0f);
    }
    return sum;
  };
  EXPECT_LT(error(n), error(n * 0.8f));
  EXPECT_LT(error(n), error(n * 1.25f + 0.1f));
  EXPECT_FLOAT_EQ(gltfSpotFalloff(0.0f, inner, outer), 1.0f);
  EXPECT_FLOAT_EQ(gltfSpotFalloff(outer, inner, outer), 0.0f);
}

TEST(ModelLights, ABareModelUsesItsLightsAndCameraUnlessAskedNot) {
  TempDir dir;
  Asset asset = withLights(blenderLights(), json::array({lightNode(0, {4, 5, 6})}));
  asset.doc["cameras"] = {
      {{"type", "perspective"}, {"perspective", {{"yfov", 0.6}, {"znear", 0.05}, {"zfar", 50}}}}};
  asset.doc["nodes"].push_back({{"camera", 0}, {"translation", {0.5, 0.5, 5}}});
  asset.doc["scenes"][0]["nodes"].push_back(int(asset.doc["nodes"].size()) - 1);
  const std::string path = test::writeGltf(dir, asset);
  const LoadOptions quiet{true, true, -1, false};
  const LoadedInput own = loadInput(path, quiet);
  ASSERT_EQ(own.scene.lights.size(), 1u);
  test::expectVec(own.scene.lights[0].position, {4, 5, 6});
  test::expectVec(own.scene.camera.position, {0.5f, 0.5f, 5});
  EXPECT_NEAR(own.scene.camera.fov_y_deg, 0.6f * 180 / kPi, 1e-3);
  EXPECT_FLOAT_EQ(own.scene.camera.far_plane, 50.0f);
  const glm::vec3 forward = glm::normalize(own.scene.camera.target - own.scene.camera.position);
  test::expectVec(forward, {0, 0, -1});

  const LoadedInput plain = loadInput(path, LoadOptions{false, false, -1, false});
  EXPECT_NE(plain.scene.lights.size(), 1u);
  EXPECT_NE(plain.scene.camera.position, own.scene.camera.position);
  EXPECT_THROW(loadInput(path, LoadOptions{true, true, 3, false}), Error);
}

// "lights": "from_model" takes the model's lights; saved, they are ordinary scene lights.
TEST(ModelLights, ASceneCanTakeItsLightsFromItsModelAndSaveThemAsItsOwn) {
  TempDir dir;
  const std::string model = test::writeGltf(
      dir,
      withLights(blenderLights(), json::array({lightNode(0, {4, 5, 6}), lightNode(1, {0, 3, 0})})));
  const std::string scene_path = dir.file("scene.json");
  test::writeBytes(scene_path, [] {
    const std::string text = R"({"mesh": "model.gltf", "lights": "from_model"})";
    return std::vector<std::uint8_t>(text.begin(), text.end());
  }());
  const LoadedInput loaded = loadInput(scene_path, LoadOptions{true, true, -1, false});
  ASSERT_EQ(loaded.scene.lights.size(), 2u);
  EXPECT_EQ(loaded.scene.lights[1].type, LightType::Spot);
  EXPECT_FALSE(loaded.scene.lights_from_model);
  const std::string saved = sceneToJson(loaded.scene);
  EXPECT_EQ(saved.find("from_model"), std::string::npos);
  const Scene again = parseScene(saved, "saved.json", dir.file(""));
  EXPECT_TRUE(again == loaded.scene);
  (void)model;
}

}  // namespace
}  // namespace phong
