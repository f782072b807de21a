// The viewer's other pure parts, without a window or GL: camera orbit / pan / zoom, the plotted
// curves, frame statistics, default paths, scene clamping, loading what it opens
// (with the model's warnings), the shader-folder watch.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>  // ImTextCharFromUtf8

#include "load/load_input.h"
#include "scene/scene_json.h"
#include "shading/phong_reference.h"
#include "support/temp_path.h"
#include "util/paths.h"
#include "viewer/camera_control.h"
#include "viewer/curves.h"
#include "viewer/frame_stats.h"
#include "viewer/imgui_layer.h"
#include "viewer/panel.h"
#include "viewer/scene_edit.h"
#include "viewer/shader_watch.h"
#include "viewer/viewer_options.h"

namespace fs = std::filesystem;

namespace phong {
namespace {

float distanceToTarget(const Camera& c) { return glm::length(c.position - c.target); }

TEST(CameraControl, OrbitKeepsTheDistanceAndStopsShortOfTheUpAxis) {
  Camera camera;
  camera.position = {0, 0, 6};
  orbitCamera(camera, 90.0f, 0.0f);  // a positive yaw moves the camera to its right (+X)
  EXPECT_NEAR(camera.position.x, 6.0f, 1e-4f);
  EXPECT_NEAR(distanceToTarget(camera), 6.0f, 1e-4f);
  orbitCamera(camera, 0.0f, 500.0f);  // far past the pole
  EXPECT_NEAR(distanceToTarget(camera), 6.0f, 1e-4f);
  const float from_up =
      glm::degrees(std::acos(glm::dot(glm::normalize(camera.position), camera.up)));
  EXPECT_NEAR(from_up, 1.0f, 1e-2f);
  Scene scene;
  scene.mesh = "m.gltf";
  scene.camera = camera;
  EXPECT_NO_THROW(validateScene(scene, "orbited"));
}

TEST(CameraControl, PanMovesPositionAndTargetTogether) {
  Camera camera;
  const glm::vec3 offset = camera.position - camera.target;
  panCamera(camera, 100.0f, 0.0f, 720.0f);  // drag right: the camera goes left
  EXPECT_LT(camera.target.x, 0.0f);
  EXPECT_EQ(camera.position - camera.target, offset);
  // The point under the cursor follows it: 720 px of drag is the view's height at the target.
  Camera tall;
  panCamera(tall, 0.0f, 720.0f, 720.0f);
  EXPECT_NEAR(tall.target.y, 2.0f * 6.0f * std::tan(glm::radians(22.5f)), 1e-4f);
}

TEST(CameraControl, ZoomIsAFactorPerStepAndStaysInsideTheClipRange) {
  Camera camera;
  zoomCamera(camera, 1.0f);
  EXPECT_NEAR(distanceToTarget(camera), 6.0f * kZoomFactorPerStep, 1e-5f);
  zoomCamera(camera, 1000.0f);
  EXPECT_GT(distanceToTarget(camera), camera.near_plane);
  zoomCamera(camera, -1000.0f);
  EXPECT_LT(distanceToTarget(camera), camera.far_plane);
}

TEST(CameraControl, MouseDragOrbitsUnlessItStartedOverTheUi) {
  Camera camera;
  MouseCameraControl mouse;
  mouse.onCursor({100, 100}, camera, 720.0f);
  mouse.onButton({MouseButton::Left, true, 0}, /*ui_wants_mouse=*/true);
  EXPECT_FALSE(mouse.onCursor({150, 100}, camera, 720.0f));
  mouse.onButton({MouseButton::Left, false, 0}, false);
  mouse.onButton({MouseButton::Left, true, 0}, false);
  EXPECT_TRUE(mouse.onCursor({200, 100}, camera, 720.0f));
  EXPECT_NEAR(distanceToTarget(camera), 6.0f, 1e-4f);
  EXPECT_LT(camera.position.x, 0.0f);  // dragging right turns the scene right: camera goes left
  mouse.onButton({MouseButton::Left, false, 0}, false);
  EXPECT_FALSE(mouse.onCursor({300, 100}, camera, 720.0f));
  EXPECT_TRUE(mouse.onScroll({0, 1}, camera, false));
  EXPECT_FALSE(mouse.onScroll({0, 1}, camera, true));
}

TEST(Curves, AttenuationAndSpotFalloffFollowTheEquations) {
  const glm::vec3 c(1.0f, 0.3f, 0.0f);  // the report's C
  CurveSamples samples;
  sampleAttenuation(c, 10.0f, samples);
  EXPECT_FLOAT_EQ(samples.front(), 1.0f);
  EXPECT_FLOAT_EQ(samples.back(), 1.0f / 4.0f);
  for (int i = 0; i < kCurveSamples; ++i) {  // the oracle's function, not a copy of it
    EXPECT_EQ(samples[std::size_t(i)],
              attenuationFactor(c, 10.0f * float(i) / float(kCurveSamples - 1)));
  }
  EXPECT_FLOAT_EQ(spotFalloffAt(0.0f, 18.0f, 0.5f), 1.0f);
  EXPECT_EQ(spotFalloffAt(18.0f, 18.0f, 0.5f), 0.0f);
  EXPECT_EQ(spotFalloffAt(40.0f, 18.0f, 0.5f), 0.0f);
  const float cos_cut = std::cos(glm::radians(18.0f));
  EXPECT_NEAR(spotFalloffAt(9.0f, 18.0f, 2.0f),
              std::pow((std::cos(glm::radians(9.0f)) - cos_cut) / (1 - cos_cut), 2.0f), 1e-6f);
  EXPECT_EQ(spotFalloffAt(9.0f, 18.0f, 2.0f),
            spotFactor(std::cos(glm::radians(9.0f)), 18.0f, 2.0f));
  sampleSpotFalloff(18.0f, 1.0f, 27.0f, samples);
  EXPECT_FLOAT_EQ(samples.front(), 1.0f);
  EXPECT_EQ(samples.back(), 0.0f);
}

TEST(FrameStats, MedianAndPercentileByNearestRank) {
  std::vector<double> ms;
  for (int i = 1; i <= 100; ++i) ms.push_back(double(i));
  const BenchmarkSummary s = summarizeFrameTimes(ms);
  EXPECT_EQ(s.median_ms, 50.0);
  EXPECT_EQ(s.p95_ms, 95.0);
  EXPECT_DOUBLE_EQ(s.mean_ms, 50.5);
  EXPECT_DOUBLE_EQ(s.fps_median, 20.0);
  EXPECT_EQ(summarizeFrameTimes({}).frames, 0u);
  RollingFrameTimes rolling;
  for (int i = 0; i < 500; ++i) rolling.add(i < 400 ? 100.0 : 5.0);
  EXPECT_EQ(rolling.medianMs(), 5.0);  // only the last 120 count
  EXPECT_EQ(rolling.ordered().back(), 5.0f);
}

TEST(ViewOptions, TheTitleNamesThePathAsTheFileSystemDoes) {
  EXPECT_EQ(windowTitle("/tmp/x//assets/./scenes/a.json", false),
            "phong-demo \xE2\x80\x94 /tmp/x/assets/scenes/a.json");
  EXPECT_EQ(windowTitle("a.json", true), "phong-demo \xE2\x80\x94 a.json *");
}

TEST(ViewOptions, DefaultPathsNeverTheOpenedFile) {
  EXPECT_EQ(defaultSavePath("/data/scenes/report.json"), "/data/scenes/report.saved.json");
  EXPECT_EQ(defaultSavePath("models/cube.gltf"), "models/cube.saved.json");
  EXPECT_EQ(defaultSavePath("x.saved.json"), "x.saved.saved.json");
  const fs::path folder = test::uniqueTempPath("phong_viewer_numbered");
  fs::remove_all(folder);
  fs::create_directories(folder);
  int counter = 1;
  std::ofstream(folder / "shot-0001.png") << "taken";
  EXPECT_EQ(nextNumberedPath(folder.string(), "shot", &counter),
            (folder / "shot-0002.png").string());
  EXPECT_EQ(nextNumberedPath(folder.string(), "shot", &counter),
            (folder / "shot-0003.png").string());
  fs::remove_all(folder);
}

TEST(SceneEdit, SavedMeshPathIsRelativeToTheSavedFile) {
  EXPECT_EQ(meshPathForSavedScene("/a/models/cube.gltf", "/a/scenes/s.json"),
            "../models/cube.gltf");
  EXPECT_EQ(meshPathForSavedScene("/a/cube.glb", "/a/s.json"), "cube.glb");
}

// Changes the current folder for one test, and back.
class InFolder {
 public:
  explicit InFolder(const fs::path& folder) : previous_(fs::current_path()) {
    fs::current_path(folder);
  }
  ~InFolder() { fs::current_path(previous_); }
  InFolder(const InFolder&) = delete;
  InFolder& operator=(const InFolder&) = delete;

 private:
  fs::path previous_;
};

// No scene named: the built-in default scene is open, and Ctrl+S writes default.saved.json in
// the current folder (not into the data folder: the source tree, or a read-only install), with a
// mesh path that still leads to the default scene's model.
ViewOptions opening(const std::string& input) {
  ViewOptions options;
  options.input = input;
  return options;
}

ViewOptions withSaveTo(const std::string& path) {
  ViewOptions options;
  options.save_to = path;
  return options;
}

TEST(ViewOptions, TheBuiltInDefaultSceneSavesInTheCurrentFolder) {
  const fs::path folder = test::uniqueTempPath("phong_viewer_default_save");
  fs::remove_all(folder);
  fs::create_directories(folder);
  {
    const InFolder here(folder);
    const fs::path cwd = fs::current_path();
    const std::string save = savePath(ViewOptions{}, defaultScenePath());
    EXPECT_EQ(save, (cwd / "default.saved.json").string());
    EXPECT_EQ(savePath(withSaveTo("mine.json"), defaultScenePath()), "mine.json");
    // Naming a scene, even the default one, saves beside it as before.
    EXPECT_EQ(savePath(opening("a/report.json"), "a/report.json"), "a/report.saved.json");
    EXPECT_EQ(savePath(opening(defaultScenePath()), defaultScenePath()),
              defaultSavePath(defaultScenePath()));

    Scene scene = loadScene(defaultScenePath());
    scene.mesh = meshPathForSavedScene(scene.mesh_path, save);
    saveScene(scene, save);
    const Scene reloaded = loadScene(save);
    EXPECT_TRUE(fs::equivalent(reloaded.mesh_path, loadScene(defaultScenePath()).mesh_path))
        << reloaded.mesh << " from " << save << " is " << reloaded.mesh_path;
  }
  fs::remove_all(folder);
}

TEST(SceneEdit, KeepValidRepairsWhatThePanelCanBreak) {
  Scene scene;
  scene.mesh = "m.gltf";
  Light spot;
  spot.type = LightType::Spot;
  spot.diffuse = {2, -1, 0.5f};
  spot.attenuation = {0, -1, NAN};
  spot.cutoff_deg = 120;
  spot.exponent = -3;
  spot.direction = {0, 0, 0};
  scene.lights = {spot};
  scene.ambient = {1.5f, 0, 0};
  scene.material.shininess = 0;
  scene.camera.target = scene.camera.position;
  scene.camera.far_plane = 0.01f;
  keepValid(scene, Camera{});
  EXPECT_NO_THROW(validateScene(scene, "repaired"));
  EXPECT_EQ(scene.lights[0].diffuse, glm::vec3(1, 0, 0.5f));
  EXPECT_EQ(scene.lights[0].cutoff_deg, 90.0f);
  EXPECT_EQ(scene.camera.target, Camera{}.target);
}

// The camera is judged by validateScene's rules: what it refuses goes back to the fallback,
// what it accepts stays, and a broken lens alone does not move the camera.
TEST(SceneEdit, KeepValidJudgesTheCameraByTheSceneRules) {
  Camera fallback;
  fallback.position = {0, 0, 9};
  const auto repaired = [&](const Camera& camera) {
    Scene scene;
    scene.mesh = "m.gltf";
    scene.camera = camera;
    keepValid(scene, fallback);
    EXPECT_NO_THROW(validateScene(scene, "repaired"));
    return scene.camera;
  };
  Camera looking_up;  // up parallel to the viewing direction
  looking_up.position = {0, -5, 0};
  EXPECT_EQ(repaired(looking_up).position, fallback.position);
  Camera not_finite;
  not_finite.target = {0, INFINITY, 0};
  EXPECT_EQ(repaired(not_finite).target, fallback.target);
  Camera zero_up;
  zero_up.up = {0, 0, 0};
  EXPECT_EQ(repaired(zero_up).up, fallback.up);
  Camera bad_lens;
  bad_lens.position = {1, 2, 3};
  bad_lens.fov_y_deg = 180.0f;
  bad_lens.near_plane = -1.0f;
  bad_lens.far_plane = 1e9f;
  const Camera lens_fixed = repaired(bad_lens);
  EXPECT_EQ(lens_fixed.position, bad_lens.position);
  EXPECT_EQ(lens_fixed.fov_y_deg, 179.0f);
  EXPECT_EQ(lens_fixed.far_plane, ranges::kMaxCoordinate);
  Camera far_away;  // finite, but past validateScene's bound on coordinates
  far_away.position = {0, 0, 1e7f};
  EXPECT_EQ(repaired(far_away).position, fallback.position);

  Scene scene;
  scene.mesh = "m.gltf";
  Light spot;
  spot.type = LightType::Spot;
  spot.position = {1e9f, 0, 0};
  spot.direction = {0, -1e9f, 0};
  scene.lights = {spot};
  scene.transform.translation = {0, 0, -1e9f};
  scene.transform.scale = {1e9f, 1, 1};
  keepValid(scene, fallback);
  EXPECT_NO_THROW(validateScene(scene, "repaired"));
  EXPECT_EQ(scene.lights[0].position.x, ranges::kMaxCoordinate);
  EXPECT_EQ(scene.lights[0].direction, glm::vec3(0, -ranges::kMaxCoordinate, 0));
}

// `view` opens through loadInput, which says the parts of a model that are not drawn on stderr
// in render's format: here a glTF with a POINTS primitive beside its triangle.
TEST(LoadInput, PrintsTheModelsWarnings) {
  const fs::path folder = test::uniqueTempPath("phong_viewer_load_input");
  fs::remove_all(folder);
  fs::create_directories(folder);
  const std::string model = (folder / "points.gltf").string();
  std::ofstream(model) << R"({
    "asset": {"version": "2.0"},
    "buffers": [{"byteLength": 36, "uri":
      "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                   "min": [0, 0, 0], "max": [1, 1, 0]}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "mode": 4},
                               {"attributes": {"POSITION": 0}, "mode": 0}]}],
    "nodes": [{"mesh": 0}],
    "scenes": [{"nodes": [0]}],
    "scene": 0
  })";
  const std::string scene = (folder / "points.json").string();
  std::ofstream(scene) << R"({"mesh": "points.gltf"})";

  for (const std::string& input : {model, scene}) {
    testing::internal::CaptureStderr();
    const LoadedInput loaded = loadInput(input);
    const std::string said = testing::internal::GetCapturedStderr();
    ASSERT_FALSE(loaded.model.warnings.empty()) << input;
    EXPECT_FALSE(loaded.model.primitives.empty()) << input;
    EXPECT_EQ(loaded.scene.mesh_path, model) << input;
    std::string expected;
    for (const std::string& warning : loaded.model.warnings) {
      expected += "phong-demo: warning: " + model + ": " + warning + "\n";
    }
    EXPECT_EQ(said, expected) << input;
    EXPECT_NE(said.find("POINTS"), std::string::npos) << said;

    testing::internal::CaptureStderr();
    loadInput(input, LoadOptions{true, true, -1, false});
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "") << input;
  }
  fs::remove_all(folder);
}

TEST(SceneEdit, AddAndRemoveLightsRespectTheLimitPerType) {
  ViewerState state;
  state.scene.mesh = "m.gltf";
  for (int i = 0; i < kMaxLightsPerType; ++i) EXPECT_TRUE(addLight(state, LightType::Spot));
  EXPECT_FALSE(addLight(state, LightType::Spot));
  EXPECT_EQ(state.selected_light, kMaxLightsPerType - 1);
  EXPECT_TRUE(addLight(state, LightType::Point));
  EXPECT_FALSE(setLightType(state, kMaxLightsPerType, LightType::Spot));
  EXPECT_NO_THROW(validateScene(state.scene, "added"));
  removeSelectedLight(state);
  EXPECT_EQ(int(state.scene.lights.size()), kMaxLightsPerType);
  EXPECT_EQ(state.selected_light, kMaxLightsPerType - 1);
}

TEST(ShaderWatch, NamesItFollows) {
  EXPECT_TRUE(isShaderFileName("phong.frag"));
  EXPECT_TRUE(isShaderFileName("gizmo.vert"));
  EXPECT_TRUE(isShaderFileName("common.glsl"));
  EXPECT_FALSE(isShaderFileName(".phong.frag.swp"));
  EXPECT_FALSE(isShaderFileName("phong.frag~"));
  EXPECT_FALSE(isShaderFileName("4913"));
}

// An editor's save: write a hidden temporary file, rename it over the shader. One reload, after
// the debounce, well within the issue's half second.
TEST(ShaderWatch, RenameOverTheFileTriggersOneReloadAfterTheDebounce) {
  using namespace std::chrono;
  const fs::path folder = test::uniqueTempPath("phong_viewer_watch");
  fs::remove_all(folder);
  fs::create_directories(folder);
  std::ofstream(folder / "phong.frag") << "void main() {}\n";
  ShaderWatch watch(folder.string(), milliseconds(100));
  ASSERT_TRUE(watch.active()) << watch.error();
  EXPECT_FALSE(watch.poll());

  const auto saved = steady_clock::now();
  std::ofstream(folder / ".phong.frag.tmp") << "void main() { }\n";
  fs::rename(folder / ".phong.frag.tmp", folder / "phong.frag");
  int reloads = 0;
  auto first = steady_clock::time_point{};
  while (steady_clock::now() - saved < milliseconds(600)) {
    if (watch.poll()) {
      if (reloads++ == 0) first = steady_clock::now();
    }
    std::this_thread::sleep_for(milliseconds(5));
  }
  EXPECT_EQ(reloads, 1);
  EXPECT_GE(first - saved, milliseconds(100));
  EXPECT_LT(first - saved, milliseconds(500));

  std::ofstream(folder / "notes.txt") << "not a shader";
  std::this_thread::sleep_for(milliseconds(150));
  EXPECT_FALSE(watch.poll());
  fs::remove_all(folder);
}

// The panel writes its equations with Greek letters and symbols: the font it loads must have
// a glyph for every one of them, or ImGui would draw '?' in their place. The atlas builds on the
// CPU: no GL needed.
TEST(PanelFont, HasEveryCharacterOfTheEquations) {
  struct ImGuiContextGuard {
    ImGuiContextGuard() { ImGui::CreateContext(); }
    ~ImGuiContextGuard() { ImGui::DestroyContext(); }
  } context;
  ASSERT_TRUE(loadPanelFont()) << "install fonts-dejavu-core (scripts/install-deps.sh)";
  ImGuiIO& io = ImGui::GetIO();
  ASSERT_TRUE(io.Fonts->Build());
  const ImFont* font = io.Fonts->Fonts[0];
  // The formulas, and the other non-ASCII characters of the panel's labels and plots.
  std::vector<std::string> texts = {"°…"};
  for (const LightingModel& model : lightingLadder()) texts.push_back(lightingFormula(model));
  int non_ascii = 0;
  for (const std::string& text : texts) {
    for (const char* p = text.c_str(); *p != 0;) {
      unsigned int c = 0;
      p += ImTextCharFromUtf8(&c, p, nullptr);
      if (c < 0x20) continue;  // newlines
      non_ascii += c > 0x7F;
      EXPECT_NE(font->FindGlyphNoFallback(ImWchar(c)), nullptr)
          << "no glyph for U+" << std::hex << c << " in " << text;
    }
  }
  EXPECT_GT(non_ascii, 20);  // the equations are written with the report's symbols, not ASCII
}

}  // namespace
}  // namespace phong
