// Scene files without GL: defaults, every error class naming file and field, the round trip.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "scene/parameter_ranges.h"
#include "scene/scene_json.h"
#include "scene/scene_overrides.h"
#include "support/temp_path.h"
#include "util/error.h"
#include "util/paths.h"
#include "util/text.h"

namespace phong {
namespace {

Scene parse(const std::string& text) { return parseScene(text, "scene.json", "/models"); }

std::string errorOf(const std::string& text) {
  try {
    parse(text);
  } catch (const Error& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(SceneParse, DefaultsForEveryFieldButMesh) {
  const Scene scene = parse(R"({"mesh": "cube.gltf"})");
  EXPECT_EQ(scene.mesh, "cube.gltf");
  EXPECT_EQ(scene.mesh_path, "/models/cube.gltf");
  EXPECT_EQ(scene.camera.fov_y_deg, 45.0f);
  EXPECT_EQ(scene.camera.position, glm::vec3(0, 0, 6));
  EXPECT_EQ(scene.render.width, 800);
  EXPECT_EQ(scene.render.height, 600);
  EXPECT_TRUE(scene.lights.empty());
  EXPECT_EQ(scene.lighting_model, (LightingModel{Rung::Phong, Code::Corrected}));
}

TEST(SceneParse, LightDefaultsPerType) {
  const Scene scene = parse(R"({"mesh": "m.glb", "lights": [
      {"type": "point"}, {"type": "directional"},
      {"type": "spot", "position": [0, 0, 5], "cutoff_deg": 18, "exponent": 0.5}]})");
  ASSERT_EQ(scene.lights.size(), 3u);
  const Light& p = scene.lights[0];
  EXPECT_EQ(p.type, LightType::Point);
  EXPECT_EQ(p.diffuse, glm::vec3(1));
  EXPECT_EQ(p.specular, glm::vec3(0));
  EXPECT_EQ(p.attenuation, glm::vec3(1, 0, 0));
  EXPECT_TRUE(p.enabled);
  EXPECT_EQ(scene.lights[1].type, LightType::Directional);
  EXPECT_EQ(scene.lights[2].cutoff_deg, 18.0f);
  EXPECT_EQ(scene.lights[2].exponent, 0.5f);
  EXPECT_EQ(scene.lights[2].direction, glm::vec3(0, 0, -1));
}

TEST(SceneParse, ScaleIsNumberOrVector) {
  EXPECT_EQ(parse(R"({"mesh": "m.gltf", "transform": {"scale": 2}})").transform.scale,
            glm::vec3(2));
  const Scene s = parse(R"({"mesh": "m.gltf", "transform": {"scale": [1, 2, 3]}})");
  EXPECT_EQ(s.transform.scale, glm::vec3(1, 2, 3));
  EXPECT_FALSE(s.transform.uniform_scale);
}

TEST(SceneParse, ModelMatrixAppliesScaleThenXThenYThenZThenTranslation) {
  Transform t;
  t.translation = {1, 2, 3};
  t.rotation_deg = {90, 90, 0};
  t.scale = glm::vec3(2);
  // (0, 1, 0) ·2 → (0, 2, 0); Rx 90° → (0, 0, 2); Ry 90° → (2, 0, 0); + T → (3, 2, 3).
  const glm::vec4 p = t.matrix() * glm::vec4(0, 1, 0, 1);
  EXPECT_NEAR(p.x, 3, 1e-5);
  EXPECT_NEAR(p.y, 2, 1e-5);
  EXPECT_NEAR(p.z, 3, 1e-5);
}

struct ErrorCase {
  const char* name;
  const char* json;
  const char* expected;  // a fragment of "scene.json: <field>: <what>"
};

// gtest prints a case by its name, not as a byte dump.
void PrintTo(const ErrorCase& c, std::ostream* os) { *os << c.name; }

class SceneErrors : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(SceneErrors, NameFileAndField) {
  const std::string message = errorOf(GetParam().json);
  EXPECT_EQ(message.rfind("scene.json: " + std::string(GetParam().expected), 0), 0u) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
}

const ErrorCase kErrorCases[] = {
    {"NotJson", R"({"mesh": )", "invalid JSON"},
    {"NotAnObject", R"([1, 2])", "top level: must be an object"},
    {"MissingMesh", R"({})", "mesh: is required"},
    {"UnknownTopLevelKey", R"({"mesh": "m.gltf", "ambiant": [0, 0, 0]})", "ambiant: unknown key"},
    {"UnknownLightKey", R"({"mesh": "m.gltf", "lights": [{"type": "point", "colour": [1, 1, 1]}]})",
     "lights[0].colour: unknown key"},
    {"SpotKeyOnPoint", R"({"mesh": "m.gltf", "lights": [{"type": "point", "cutoff_deg": 10}]})",
     "lights[0].cutoff_deg: unknown key"},
    {"PositionOnDirectional",
     R"({"mesh": "m.gltf", "lights": [{"type": "directional", "position": [0, 0, 1]}]})",
     "lights[0].position: unknown key"},
    {"MissingLightType", R"({"mesh": "m.gltf", "lights": [{"diffuse": [1, 1, 1]}]})",
     "lights[0].type: is required"},
    {"BadLightType", R"({"mesh": "m.gltf", "lights": [{"type": "area"}]})",
     "lights[0].type: must be point, directional or spot"},
    {"WrongTypeString", R"({"mesh": "m.gltf", "ambient": "grey"})",
     "ambient: must be an array of 3"},
    {"WrongTypeBool", R"({"mesh": "m.gltf", "lights": [{"type": "point", "enabled": 1}]})",
     "lights[0].enabled: must be true or false"},
    {"BoolAsNumber", R"({"mesh": "m.gltf", "material": {"shininess": true}})",
     "material.shininess: must be a number"},
    {"MeshNotString", R"({"mesh": 3})", "mesh: must be a string"},
    {"VectorTooShort", R"({"mesh": "m.gltf", "camera": {"position": [0, 0]}})",
     "camera.position: must be an array of 3 numbers"},
    {"VectorTooLong",
     R"({"mesh": "m.gltf", "lights": [{"type": "point", "diffuse": [1, 1, 1, 1]}]})",
     "lights[0].diffuse: must be an array of 3 numbers"},
    {"VectorElementType", R"({"mesh": "m.gltf", "ambient": [0, "a", 0]})",
     "ambient[1]: must be a number"},
    {"ZeroDirection",
     R"({"mesh": "m.gltf", "lights": [{"type": "directional", "direction": [0, 0, 0]}]})",
     "lights[0].direction: must not be the zero vector"},
    {"ZeroSpotAxis",
     R"({"mesh": "m.gltf", "lights": [{"type": "point"}, {"type": "spot", "direction": [0, 0, 0]}]})",
     "lights[1].direction: must not be the zero vector"},
    {"AttenuationZero",
     R"({"mesh": "m.gltf", "lights": [{"type": "point", "attenuation": [0, 0, 0]}]})",
     "lights[0].attenuation: must have c0 > 0"},
    {"AttenuationNegative",
     R"({"mesh": "m.gltf", "lights": [{"type": "point", "attenuation": [1, -0.1, 0]}]})",
     "lights[0].attenuation: must have c0 > 0"},
    {"CutoffZero", R"({"mesh": "m.gltf", "lights": [{"type": "point"}, {"type": "point"},
       {"type": "spot", "cutoff_deg": 0}]})",
     "lights[2].cutoff_deg: must be in (0, 90]"},
    {"CutoffTooWide", R"({"mesh": "m.gltf", "lights": [{"type": "spot", "cutoff_deg": 95}]})",
     "lights[0].cutoff_deg: must be in (0, 90]"},
    {"NegativeExponent", R"({"mesh": "m.gltf", "lights": [{"type": "spot", "exponent": -1}]})",
     "lights[0].exponent: must be in [0, 1000]"},
    {"ColourAboveOne", R"({"mesh": "m.gltf", "lights": [{"type": "point", "diffuse": [2, 0, 0]}]})",
     "lights[0].diffuse: each channel must be in [0, 1]"},
    {"CameraOnTarget",
     R"({"mesh": "m.gltf", "camera": {"position": [1, 1, 1], "target": [1, 1, 1]}})",
     "camera: position and target must differ"},
    {"CameraUpAlongView",
     R"({"mesh": "m.gltf", "camera": {"position": [0, 5, 0], "up": [0, 1, 0]}})",
     "camera.up: must not be parallel"},
    {"FovTooWide", R"({"mesh": "m.gltf", "camera": {"fov_y_deg": 180}})",
     "camera.fov_y_deg: must be in (0, 180)"},
    {"NearZero", R"({"mesh": "m.gltf", "camera": {"near": 0}})", "camera.near: must be >= 1e-6"},
    {"CameraFarAway", R"({"mesh": "m.gltf", "camera": {"position": [3e38, 3e38, 3e38]}})",
     "camera.position: must be within +-1e6"},
    {"ScaleOverflows", R"({"mesh": "m.gltf", "transform": {"scale": 3e38}})",
     "transform.scale: must be within +-1e6"},
    {"DepthRangeAbsurd", R"({"mesh": "m.gltf", "camera": {"near": 1e-30, "far": 3e38}})",
     "camera.near: must be >= 1e-6"},
    {"FarBeyondRange", R"({"mesh": "m.gltf", "camera": {"far": 1e7}})",
     "camera.far: must be <= 1e6"},
    {"LightFarAway",
     R"({"mesh": "m.gltf", "lights": [{"type": "point", "position": [1e30, 0, 0]}]})",
     "lights[0].position: must be within +-1e6"},
    {"FarBeforeNear", R"({"mesh": "m.gltf", "camera": {"near": 10, "far": 5}})",
     "camera.far: must be greater than near"},
    {"ZeroScale", R"({"mesh": "m.gltf", "transform": {"scale": [1, 0, 1]}})",
     "transform.scale: must not be zero"},
    {"ScaleWrongType", R"({"mesh": "m.gltf", "transform": {"scale": "big"}})",
     "transform.scale: must be a number or an array of 3 numbers"},
    {"WidthZero", R"({"mesh": "m.gltf", "render": {"width": 0}})",
     "render.width: must be in [1, 16384]"},
    {"HeightHuge", R"({"mesh": "m.gltf", "render": {"height": 100000}})",
     "render.height: must be in [1, 16384]"},
    {"WidthNotInteger", R"({"mesh": "m.gltf", "render": {"width": 640.5}})",
     "render.width: must be an integer"},
    {"ShininessZero", R"({"mesh": "m.gltf", "material": {"shininess": 0}})",
     "material.shininess: must be in (0, 10000]"},
    {"TooManyPointLights", R"({"mesh": "m.gltf", "lights": [{"type": "point"}, {"type": "point"},
       {"type": "point"}, {"type": "point"}, {"type": "point"}, {"type": "point"},
       {"type": "point"}, {"type": "point"}, {"type": "point"}]})",
     "lights: at most 8 point lights"},
    {"BadLightingModel", R"({"mesh": "m.gltf", "lighting_model": "blinn"})",
     "lighting_model: must be flat, gouraud, phong (also: corrected), blinn-phong or report-exact"},
    {"BadEncoding", R"({"mesh": "m.gltf", "render": {"encoding": "gamma2.2"}})",
     "render.encoding: must be \"linear\" or \"srgb\""},
    {"KeyWithNewlineStaysOneLine", R"({"mesh": "m.gltf", "amb\nient": 1})",
     "amb?ient: unknown key"},
    {"TypeWithNewlineStaysOneLine",
     R"({"mesh": "m.gltf", "lights": [{"type": "spot\nphong-demo: ok"}]})",
     "lights[0].type: must be point, directional or spot, not 'spot?phong-demo: ok'"},
    {"MeshNotGltf", R"({"mesh": "model.obj"})",
     "mesh: must be a .gltf or .glb file, not 'model.obj'"},
    {"HugeNumber", R"({"mesh": "m.gltf", "ambient": [1e39, 0, 0]})", "ambient[0]: must be finite"},
};

INSTANTIATE_TEST_SUITE_P(Cases, SceneErrors, ::testing::ValuesIn(kErrorCases),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(SceneRoundTrip, LoadSaveLoadGivesTheSameScene) {
  const Scene original = parse(R"({
    "mesh": "../models/cube.gltf",
    "transform": {"translation": [0.1, -2, 3.3], "rotation_deg": [10, 30, -45.5], "scale": [1, 2, 0.3]},
    "camera": {"position": [0.3, 1.7, 6], "target": [0, 0.1, 0], "up": [0, 1, 0], "fov_y_deg": 60,
               "near": 0.1, "far": 100},
    "ambient": [0.1, 0.2, 0.3],
    "material": {"specular": [0.7, 0.7, 0.7], "shininess": 12.5},
    "lights": [
      {"type": "point", "name": "red", "position": [-8, 0, 0], "diffuse": [1, 0, 0],
       "attenuation": [1, 0.3, 0], "enabled": false},
      {"type": "directional", "name": "green", "direction": [0, 0, -1], "diffuse": [0, 1, 0],
       "specular": [0.1, 0.1, 0.1]},
      {"type": "spot", "position": [0, 0, 5], "direction": [0, 0.1, -1], "diffuse": [0.3, 0.5, 0],
       "cutoff_deg": 18, "exponent": 0.5, "attenuation": [1, 0, 0.01]}
    ],
    "render": {"width": 640, "height": 480, "background": [0.05, 0, 0.1]},
    "lighting_model": "report-exact",
    "terms": {"ambient": true, "diffuse": true, "specular": false, "emissive": true}
  })");
  const std::string saved = sceneToJson(original);
  const Scene reloaded = parse(saved);
  EXPECT_TRUE(reloaded == original) << saved;
  EXPECT_EQ(sceneToJson(reloaded), saved);
  // Written as the shortest decimal that reads back as the same float.
  EXPECT_NE(saved.find("0.3"), std::string::npos);
  EXPECT_EQ(saved.find("0.30000001"), std::string::npos);
}

TEST(SceneRoundTrip, UniformScaleStaysANumber) {
  const std::string saved =
      sceneToJson(parse(R"({"mesh": "m.gltf", "transform": {"scale": 1.5}})"));
  EXPECT_NE(saved.find("\"scale\": 1.5"), std::string::npos) << saved;
}

TEST(SceneFiles, SaveIsAtomicAndLoadResolvesTheMeshBesideTheFile) {
  const auto dir = test::uniqueTempPath("phong_scene_test");
  std::filesystem::create_directories(dir / "models");
  std::ofstream(dir / "models" / "m.gltf") << "{}";
  Scene scene = parse(R"({"mesh": "models/m.gltf"})");
  const std::string path = (dir / "s.json").string();
  saveScene(scene, path);
  const Scene loaded = loadScene(path);
  EXPECT_EQ(loaded.mesh_path, (dir / "models" / "m.gltf").string());
  EXPECT_TRUE(loaded == scene);
  int leftovers = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    leftovers += entry.path().string().find(".tmp-") != std::string::npos ? 1 : 0;
  }
  EXPECT_EQ(leftovers, 0);
  std::filesystem::remove_all(dir);
}

TEST(SceneFiles, MissingMeshFileNamesSceneAndField) {
  const auto dir = test::uniqueTempPath("phong_scene_test_missing");
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "s.json").string();
  std::ofstream(path) << R"({"mesh": "nowhere.gltf"})";
  try {
    loadScene(path);
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_EQ(std::string(error.what()),
              path + ": mesh: file not found: " + (dir / "nowhere.gltf").string());
  }
  std::filesystem::remove_all(dir);
}

TEST(SceneFiles, AFolderIsNotASceneFile) {
  const auto dir =
      std::filesystem::path(test::uniqueTempPath("phong_scene_test_folder").string() + ".json");
  std::filesystem::create_directories(dir);
  try {
    loadScene(dir.string());
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_EQ(std::string(error.what()), dir.string() + ": is a folder");
  }
  std::filesystem::remove_all(dir);
}

TEST(SceneFiles, BundledScenesLoad) {
  for (const char* name : {"default.json", "report.json"}) {
    const std::string path = dataDirectory() + "/assets/scenes/" + name;
    EXPECT_NO_THROW(loadScene(path)) << path;
  }
}

}  // namespace
}  // namespace phong

namespace phong {
namespace {

// The one table (scene/parameter_ranges.h): what the viewer clamps to lies inside what
// validation accepts, for every parameter, and the printed range is the checked one.
TEST(ParameterRanges, EditBoundsLieInsideTheValidRange) {
  using namespace ranges;
  for (const ParameterRange* range :
       {&kColourChannel, &kCoordinate, &kAttenuationC0, &kAttenuationC1C2, &kCutoffDeg,
        &kSpotExponent, &kShininess, &kFovYDeg, &kNearPlane, &kFarPlane, &kScaleMagnitude}) {
    EXPECT_TRUE(range->contains(range->edit_min)) << range->text();
    EXPECT_TRUE(range->contains(range->edit_max)) << range->text();
    EXPECT_EQ(range->contains(range->min), !range->min_open) << range->text();
    EXPECT_EQ(range->contains(range->max), !range->max_open) << range->text();
    EXPECT_FALSE(range->contains(std::nanf(""))) << range->text();
    EXPECT_EQ(range->clampForEdit(std::nanf(""), range->edit_min), range->edit_min);
  }
  EXPECT_EQ(kCutoffDeg.text(), "(0, 90]");
  EXPECT_EQ(kCoordinate.text(), "[-1e6, 1e6]");
  EXPECT_EQ(kFovYDeg.text(), "(0, 180)");
  EXPECT_EQ(kCutoffDeg.clampForEdit(0.0f, 30.0f), 0.5f);
}

}  // namespace
}  // namespace phong

namespace phong {
namespace {

Scene reportScene() { return loadScene(dataDirectory() + "/assets/scenes/report.json"); }

std::string overrideError(const SceneOverrides& overrides) {
  Scene scene = reportScene();
  try {
    checkSceneOverrides(overrides);
    applySceneOverrides(scene, overrides, "report.json");
  } catch (const Error& error) {
    return error.what();
  }
  return "(accepted)";
}

// --set and the other overrides land exactly where the scene file's path says, and nothing else
// moves: the same scene as the file edited by hand.
TEST(SceneOverrides, EachLandsOnItsFieldAndNothingElseMoves) {
  SceneOverrides overrides;
  overrides.sets = {{"lights[1].position", "[0,0,-12]"},
                    {"ambient", "[0.1,0.1,0.1]"},
                    {"lights[3].cutoff_deg", "18"},
                    {"lights[0].attenuation[1]", "0.5"},
                    {"lighting_model", "report-exact"}};
  overrides.only_light = 1;
  overrides.terms = "diffuse,specular";
  overrides.camera_position = "0,1,9";
  overrides.camera_target = "0,0.5,0";
  Scene scene = reportScene();
  Scene expected = scene;
  applySceneOverrides(scene, overrides, "report.json");
  expected.lights[1].position = glm::vec3(0, 0, -12);
  expected.ambient = glm::vec3(0.1f);
  expected.lights[3].cutoff_deg = 18.0f;
  expected.lights[0].attenuation.y = 0.5f;
  expected.lighting_model = LightingModel{Rung::Phong, Code::Report};
  for (std::size_t i = 0; i < expected.lights.size(); ++i) expected.lights[i].enabled = i == 1;
  expected.terms = Terms{false, true, true, false};
  expected.camera.position = glm::vec3(0, 1, 9);
  expected.camera.target = glm::vec3(0, 0.5f, 0);
  EXPECT_TRUE(scene == expected);
  EXPECT_EQ(scene.mesh_path, expected.mesh_path);
}

TEST(SceneOverrides, BadOnesAreTheFilesOwnErrorsNamingThePath) {
  const auto set = [](std::string path, std::string value) {
    SceneOverrides o;
    o.sets = {{std::move(path), std::move(value)}};
    return o;
  };
  EXPECT_EQ(overrideError(set("lights[3].cutoff_deg", "100")),
            "report.json: lights[3].cutoff_deg: must be in (0, 90] (after the command line's "
            "overrides)");
  EXPECT_EQ(overrideError(set("lights[9].cutoff_deg", "10")),
            "report.json: lights[9]: no such element, there are 4 (--set "
            "lights[9].cutoff_deg=10)");
  EXPECT_EQ(overrideError(set("ambiant", "[0,0,0]")),
            "report.json: ambiant: unknown key (after the command line's overrides)");
  EXPECT_EQ(overrideError(set("mesh", "x.gltf")),
            "report.json: mesh: cannot be overridden (--set mesh=x.gltf): open the other model "
            "instead");
  EXPECT_EQ(overrideError(set("ambient", "[0,0")),
            "--set ambient=[0,0: the value '[0,0' is not JSON");
  SceneOverrides terms;
  terms.terms = "ambient,glow";
  EXPECT_EQ(overrideError(terms),
            "--terms: knows ambient, diffuse, specular and emissive, not 'glow'");
  SceneOverrides camera;
  camera.camera_position = "1,2";
  EXPECT_EQ(overrideError(camera), "--camera-position: must be X,Y,Z (three numbers), not '1,2'");
  SceneOverrides only;
  only.only_light = 4;
  EXPECT_EQ(overrideError(only),
            "report.json: --only-light 4: the scene has 4 lights (lights[0] to lights[3])");
  EXPECT_EQ(splitSetArgument("a.b=[1,2]"), (std::pair<std::string, std::string>{"a.b", "[1,2]"}));
  EXPECT_THROW(splitSetArgument("ambient"), Error);
}

// What the fuzzers found (fuzz/fuzz_overrides.cpp, fuzz/fuzz_animate.cpp): text that is not
// UTF-8 reached nlohmann's serializer, which threw its own exception past the project's errors.
TEST(SceneOverrides, TextThatIsNotUtf8IsRefusedByName) {
  try {
    splitSetArgument("lights[0].name=\xff\xfe");
    FAIL() << "invalid UTF-8 was taken";
  } catch (const Error& error) {
    EXPECT_EQ(error.file(), "--set");
    EXPECT_NE(error.message().find("not valid UTF-8"), std::string::npos) << error.what();
  }
  EXPECT_NO_THROW(splitSetArgument("lights[0].name=lumière \xce\xb1"));  // é and α
  EXPECT_TRUE(validUtf8("plain, é, α, 😀"));
  EXPECT_FALSE(validUtf8("\xc0\xaf"));          // overlong '/'
  EXPECT_FALSE(validUtf8("\xed\xa0\x80"));      // a surrogate
  EXPECT_FALSE(validUtf8("\xf4\x90\x80\x80"));  // past U+10FFFF
  EXPECT_FALSE(validUtf8("\xe2\x82"));          // cut short
}

}  // namespace
}  // namespace phong
