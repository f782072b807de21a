// `phong-demo render` as a user runs it: exit codes, one-line errors, silence on success, the PNG
// (8-bit RGBA, alpha 255, top row first), atomic output that a failure never leaves behind.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/image.h"
#include "support/run_process.h"
#include "support/temp_path.h"

namespace phong {
namespace {

namespace fs = std::filesystem;
using test::runProcess;

const std::string kExe = PHONG_DEMO_EXE;
const std::string kScenes = std::string(PHONG_SOURCE_DIR) + "/assets/scenes";
const std::string kModels = std::string(PHONG_SOURCE_DIR) + "/assets/models";

class RenderCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::uniqueTempPath(
        "phong_cli_" +
        std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
    return path(name);
  }
  // Nothing but the files the test itself wrote: no output, no temporary.
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path dir_;
};

// A failing run: exit 1 and exactly one line "phong-demo: error: <fragment>".
void expectOneLineError(const test::ProcessResult& r, const std::string& fragment) {
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const auto err_lines = test::lines(r.err);
  ASSERT_EQ(err_lines.size(), 1u) << r.err;
  EXPECT_EQ(err_lines[0].rfind("phong-demo: error: ", 0), 0u) << r.err;
  EXPECT_NE(err_lines[0].find(fragment), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST_F(RenderCli, HelpExitsZero) {
  const auto main_help = runProcess({kExe, "--help"});
  EXPECT_EQ(main_help.exit_code, 0);
  EXPECT_NE(main_help.out.find("render"), std::string::npos);
  const auto render_help = runProcess({kExe, "render", "--help"});
  EXPECT_EQ(render_help.exit_code, 0);
  EXPECT_NE(render_help.out.find("--width"), std::string::npos);
}

TEST_F(RenderCli, BadUsageExitsTwo) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{kExe, "render"},
        {kExe, "render", kScenes + "/default.json"},  // no -o
        {kExe, "render", kScenes + "/default.json", "-o", path("a.png"), "--width", "0"},
        {kExe, "render", kScenes + "/default.json", "-o", path("a.png"), "--height", "big"},
        {kExe, "render", kScenes + "/default.json", "-o", path("a.png"), "--frobnicate"},
        {kExe, "render", kScenes + "/default.json", kScenes + "/report.json", "-o", path("a.png")},
        {kExe, "--no-such-option"}}) {
    const auto r = runProcess(args);
    EXPECT_EQ(r.exit_code, 2) << args.back() << ": " << r.err;
    EXPECT_EQ(test::lines(r.err).size(), 1u) << r.err;
    EXPECT_EQ(r.err.rfind("phong-demo: ", 0), 0u) << r.err;
  }
  EXPECT_TRUE(entries().empty());
}

// The command line's overrides render what the scene file edited by hand renders, and a bad one
// is the file's own one-line error, naming the path, with nothing written.
TEST_F(RenderCli, OverridesRenderTheSceneAsIfItsFileWereEdited) {
  const std::string edited = write("edited.json", R"({
    "mesh": ")" + kModels + R"(/sphere.gltf",
    "camera": {"position": [0, 1, 5]},
    "ambient": [0.05, 0.05, 0.05],
    "terms": {"specular": false},
    "lights": [{"type": "point", "position": [2, 2, 2], "enabled": false},
               {"type": "spot", "position": [0, 0, 4], "cutoff_deg": 12}],
    "render": {"width": 64, "height": 48}})");
  const std::string original = write("original.json", R"({
    "mesh": ")" + kModels + R"(/sphere.gltf",
    "lights": [{"type": "point", "position": [2, 2, 2]},
               {"type": "spot", "position": [0, 0, 4], "cutoff_deg": 30}],
    "render": {"width": 64, "height": 48}})");
  ASSERT_EQ(runProcess({kExe, "render", edited, "-o", path("edited.png")}).exit_code, 0);
  const auto r =
      runProcess({kExe, "render", original, "-o", path("overridden.png"), "--set",
                  "lights[1].cutoff_deg=12", "--set", "ambient=[0.05,0.05,0.05]", "--only-light",
                  "1", "--terms", "ambient,diffuse,emissive", "--camera-position", "0,1,5"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto same = runProcess({kExe, "compare", path("edited.png"), path("overridden.png"),
                                "--tolerance", "0", "--max-bad-percent", "0"});
  EXPECT_EQ(same.exit_code, 0) << same.out;

  expectOneLineError(runProcess({kExe, "render", original, "-o", path("bad.png"), "--set",
                                 "lights[1].cutoff_deg=100"}),
                     "lights[1].cutoff_deg: must be in (0, 90]");
  EXPECT_FALSE(fs::exists(path("bad.png")));
}

// A model's own lights light it; --default-lights ignores them; --camera past the file's
// cameras is one line.
TEST_F(RenderCli, AModelIsLitByItsOwnLightsUnlessAskedNot) {
  std::ifstream in(kModels + "/sphere.gltf");
  nlohmann::json doc = nlohmann::json::parse(in);
  for (const char* file : {"sphere.bin", "sphere_color.png"}) {
    fs::copy_file(kModels + "/" + file, path(file));  // URIs stay relative: inside the folder
  }
  doc["extensionsUsed"] = {"KHR_lights_punctual"};
  nlohmann::json light = {{"type", "point"}, {"color", {1, 0, 0}}, {"intensity", 50}};
  doc["extensions"]["KHR_lights_punctual"]["lights"] = nlohmann::json::array({light});
  doc["nodes"].push_back(
      {{"translation", {2, 2, 3}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  doc["scenes"][0]["nodes"].push_back(doc["nodes"].size() - 1);
  const std::string model = write("lit.gltf", doc.dump());
  const auto own_run =
      runProcess({kExe, "render", model, "-o", path("own.png"), "--width", "64", "--height", "48"});
  ASSERT_EQ(own_run.exit_code, 0) << own_run.err;
  const auto plain_run = runProcess({kExe, "render", model, "-o", path("default.png"), "--width",
                                     "64", "--height", "48", "--default-lights"});
  ASSERT_EQ(plain_run.exit_code, 0) << plain_run.err;
  const ImageRGBA8 own = readPng(path("own.png")), plain = readPng(path("default.png"));
  long red_only = 0;
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      const std::uint8_t* p = own.pixel(x, y);
      red_only += p[0] > p[1] + 30 && p[0] > p[2] + 30;  // the red light, over grey ambient
    }
  }
  EXPECT_GT(red_only, 50) << "the file's red light does not light the sphere";
  EXPECT_NE(own.pixels, plain.pixels);
  expectOneLineError(runProcess({kExe, "render", model, "-o", path("c.png"), "--camera", "3"}),
                     "cameras[3]: no such camera");
}

// A mistyped command is not taken for a file to open in the viewer.
TEST_F(RenderCli, AnUnknownCommandSaysSoAndSuggestsTheNearestOne) {
  const auto r = runProcess({kExe, "rendr", "x"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err,
            "phong-demo: unknown command 'rendr' (did you mean 'render'?) (see 'phong-demo "
            "--help')\n");
  const auto far = runProcess({kExe, "frobnicate"});
  EXPECT_EQ(far.exit_code, 2) << far.err;
  EXPECT_EQ(far.err, "phong-demo: unknown command 'frobnicate' (see 'phong-demo --help')\n");
}

TEST_F(RenderCli, SceneRendersSilentlyToRgbaPngTopRowFirst) {
  // A directional light straight down on the sphere: the top of the frame must be the lit half.
  const std::string scene = write("sphere.json", R"({
    "mesh": ")" + kModels + R"(/sphere.gltf",
    "ambient": [0, 0, 0],
    "camera": {"position": [0, 0, 4]},
    "lights": [{"type": "directional", "direction": [0, -1, 0]}],
    "render": {"width": 64, "height": 48, "background": [0, 0, 0]}})");
  const auto r = runProcess({kExe, "render", scene, "-o", path("out.png")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_TRUE(r.err.empty()) << r.err;
  const ImageRGBA8 image = readPng(path("out.png"));
  ASSERT_EQ(image.width, 64);
  ASSERT_EQ(image.height, 48);
  long top = 0, bottom = 0;
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      EXPECT_EQ(p[3], 255);
      (y < 24 ? top : bottom) += p[0] + p[1] + p[2];
    }
  }
  EXPECT_GT(top, 1000);
  EXPECT_EQ(bottom, 0);  // N·L < 0 everywhere below the equator, no ambient
  EXPECT_EQ(entries(), (std::vector<std::string>{"out.png", "sphere.json"}));
}

TEST_F(RenderCli, SizeOptionsOverrideTheScene) {
  const auto r = runProcess({kExe, "render", kScenes + "/default.json", "-o", path("d.png"),
                             "--width", "40", "--height", "30"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ImageRGBA8 image = readPng(path("d.png"));
  EXPECT_EQ(image.width, 40);
  EXPECT_EQ(image.height, 30);
}

TEST_F(RenderCli, BareModelIsFramedByTheDefaultView) {
  const auto r = runProcess({kExe, "render", kModels + "/cube.gltf", "-o", path("cube.png"),
                             "--width", "64", "--height", "64"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ImageRGBA8 image = readPng(path("cube.png"));
  // Framed: the model covers a good part of the frame, and does not touch its border.
  int covered = 0, border = 0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      const bool lit = p[0] + p[1] + p[2] > 0;
      covered += lit;
      border += lit && (x == 0 || y == 0 || x == 63 || y == 63);
    }
  }
  EXPECT_GT(covered, 64 * 64 / 8);
  EXPECT_EQ(border, 0);
}

// The share of pixels that are not black.
double litShare(const ImageRGBA8& image) {
  int lit = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      lit += p[0] + p[1] + p[2] > 0;
    }
  }
  return double(lit) / (image.width * image.height);
}

// A glTF of one triangle, (0, 0, 0), (1, 0, 0), (0, 1, 0), on a node with `node_fields`.
std::string triangleModel(const std::string& node_fields) {
  return R"({"asset": {"version": "2.0"},
    "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                   "min": [0, 0, 0], "max": [1, 1, 0]}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "nodes": [{"mesh": 0, )" +
         node_fields + R"(}], "scenes": [{"nodes": [0]}]})";
}

// A model placed as geodata often is, far from the origin (6.4e6, Earth's radius) and 1e5 across,
// is drawn scaled down and centred; following the words it says, a scene file draws it too.
TEST_F(RenderCli, AModelTooFarToFrameIsBroughtInAndItsAdviceIsAVisibleScene) {
  const std::string model =
      write("far.gltf", triangleModel(R"("translation": [6.4e6, 0, 0], "scale": [1e5, 1e5, 1e5])"));
  const auto r =
      runProcess({kExe, "render", model, "-o", path("far.png"), "--width", "64", "--height", "64"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto said = test::lines(r.err);
  ASSERT_EQ(said.size(), 1u) << r.err;
  EXPECT_NE(said[0].find("far.gltf: too large to frame as it is: drawn scaled by 1e-05 and "
                         "centred on the origin"),
            std::string::npos)
      << r.err;
  EXPECT_GT(litShare(readPng(path("far.png"))), 0.1);

  // The advice, as written, in a scene file of the user's: the model (now a triangle of side 1
  // about the origin, some 2 % of the default camera's view) in sight, lit by the ambient term.
  const std::size_t begin = said[0].find("\"transform\": ");
  const std::size_t end = said[0].find("} in its scene");
  ASSERT_NE(begin, std::string::npos);
  ASSERT_NE(end, std::string::npos);
  const std::string scene =
      write("far.json", "{\"mesh\": \"far.gltf\", " + said[0].substr(begin, end + 1 - begin) + "}");
  const auto followed = runProcess(
      {kExe, "render", scene, "-o", path("followed.png"), "--width", "64", "--height", "64"});
  ASSERT_EQ(followed.exit_code, 0) << followed.err;
  EXPECT_GT(litShare(readPng(path("followed.png"))), 0.01);
}

// Beyond what a scene's transform can bring back, the model is refused, and no advice is given.
TEST_F(RenderCli, AModelBeyondEveryTransformIsRefusedWithoutAdvice) {
  const std::string model = write("vast.gltf", triangleModel(R"("scale": [1e17, 1e17, 1e17])"));
  const auto r = runProcess({kExe, "render", model, "-o", path("vast.png")});
  expectOneLineError(r, "vast.gltf: too large to draw: bounding sphere of radius 7.07e+16");
  EXPECT_EQ(r.err.find("write a scene"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("vast.png")));
}

TEST_F(RenderCli, VerbosePrintsRendererAndStages) {
  const auto r = runProcess({kExe, "render", kScenes + "/default.json", "-o", path("v.png"),
                             "--width", "32", "--height", "24", "--verbose"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* expected : {"GL_RENDERER: ", "GL_VERSION: ", "context: ", "shader compile: ",
                               "mesh load ", "draw ", "readback ", "PNG encode"}) {
    EXPECT_NE(r.err.find(expected), std::string::npos) << expected << " in\n" << r.err;
  }
}

TEST_F(RenderCli, SeveralInputsGoToOutDirWhichIsMadeIfMissing) {
  const auto r = runProcess({kExe, "render", kScenes + "/default.json", kScenes + "/report.json",
                             "--out-dir", path("frames/new"), "--width", "32", "--height", "24"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(path("frames/new"))) {
    names.push_back(e.path().filename());
  }
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"default.png", "report.png"}));
}

TEST_F(RenderCli, TwoInputsOfOneNameAreRefused) {
  fs::create_directories(path("a"));
  fs::create_directories(path("b"));
  std::ofstream(path("a/x.json")) << R"({"mesh": ")" + kModels + R"(/cube.gltf"})";
  std::ofstream(path("b/x.json")) << R"({"mesh": ")" + kModels + R"(/cube.gltf"})";
  const auto r =
      runProcess({kExe, "render", path("a/x.json"), path("b/x.json"), "--out-dir", path("out")});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("would both write " + path("out") + "/x.png"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("out")));
}

TEST_F(RenderCli, SeveralInputsAreAllOrNothing) {
  // The second output cannot be written: the first must not be left behind either.
  fs::create_directories(path("out/report.png"));
  expectOneLineError(
      runProcess({kExe, "render", kScenes + "/default.json", kScenes + "/report.json", "--out-dir",
                  path("out"), "--width", "16", "--height", "16"}),
      path("out") + "/report.png: cannot write: is a folder");
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(path("out"))) names.push_back(e.path().filename());
  EXPECT_EQ(names, std::vector<std::string>{"report.png"});  // the folder, nothing else
}

TEST_F(RenderCli, OfSeveralScenesEachGoodOneIsWrittenAndEachBadOneNamed) {
  // A suite of scenes is not all or nothing when one scene is wrong: the others' PNGs are
  // written, each bad one said in its line, and the exit code says something failed.
  const std::string bad = write("bad.json", R"({"mesh": "nowhere.gltf"})");
  const std::string worse = write("worse.json", "{");
  const auto r =
      runProcess({kExe, "render", kScenes + "/default.json", bad, kScenes + "/report.json", worse,
                  "--out-dir", path("out"), "--width", "16", "--height", "16"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(bad + ": mesh: file not found"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(worse + ": "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("2 of 4 inputs failed"), std::string::npos) << r.err;
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(path("out"))) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"default.png", "report.png"}));
}

TEST_F(RenderCli, FailedWriteLeavesNoTemporaryAndKeepsTheOldFile) {
  // A file-size limit makes the PNG write itself fail half-way (EFBIG), as a full disk would;
  // SIGXFSZ is ignored so that the write returns an error instead of killing the process.
  std::ofstream(path("out.png")) << "previous frame";
  const std::string command = "trap '' XFSZ; ulimit -f 1; exec " + kExe + " render " + kScenes +
                              "/default.json -o " + path("out.png") + " --width 64 --height 64";
  expectOneLineError(runProcess({"/bin/sh", "-c", command}),
                     path("out.png") + ": cannot write: File too large");
  std::ifstream in(path("out.png"));
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(in)), {}), "previous frame");
  EXPECT_EQ(entries(), std::vector<std::string>{"out.png"});
}

TEST_F(RenderCli, BadSceneIsOneLineNamingFileAndFieldAndWritesNothing) {
  const std::string scene = write("bad.json", R"({"mesh": ")" + kModels + R"(/cube.gltf",
    "lights": [{"type": "spot", "cutoff_deg": 120}]})");
  const auto r = runProcess({kExe, "render", scene, "-o", path("out.png")});
  expectOneLineError(r, scene + ": lights[0].cutoff_deg: must be in (0, 90]");
  EXPECT_EQ(entries(), std::vector<std::string>{"bad.json"});
}

TEST_F(RenderCli, FailedRenderKeepsTheOldOutput) {
  std::ofstream(path("out.png")) << "previous frame";
  const std::string scene = write("typo.json", R"({"mesh": "x.gltf", "ambiant": [0, 0, 0]})");
  expectOneLineError(runProcess({kExe, "render", scene, "-o", path("out.png")}),
                     "typo.json: ambiant: unknown key");
  std::ifstream in(path("out.png"));
  std::string content((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(content, "previous frame");
  EXPECT_EQ(entries(), (std::vector<std::string>{"out.png", "typo.json"}));
}

TEST_F(RenderCli, MissingInputsAreNamed) {
  expectOneLineError(runProcess({kExe, "render", path("nowhere.json"), "-o", path("o.png")}),
                     path("nowhere.json") + ": not found");
  const std::string scene = write("s.json", R"({"mesh": "missing.gltf"})");
  expectOneLineError(runProcess({kExe, "render", scene, "-o", path("o.png")}),
                     "s.json: mesh: file not found");
  expectOneLineError(runProcess({kExe, "render", path("nowhere.glb"), "-o", path("o.png")}),
                     "nowhere.glb");
}

TEST_F(RenderCli, MalformedModelIsOneLineAndWritesNothing) {
  const std::string model = write("broken.gltf", R"({"asset": {"version": "2.0"},
    "buffers": [{"byteLength": 4, "uri": "data:application/octet-stream;base64,AAAAAA=="}],
    "bufferViews": [{"buffer": 0, "byteLength": 400}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 30, "type": "VEC3"}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0})");
  expectOneLineError(runProcess({kExe, "render", model, "-o", path("o.png")}), "broken.gltf");
  EXPECT_EQ(entries(), std::vector<std::string>{"broken.gltf"});
}

TEST_F(RenderCli, UnwritableOutputIsNamedAndLeavesNoTemporary) {
  const std::string out = path("no/such/dir/out.png");
  expectOneLineError(runProcess({kExe, "render", kScenes + "/default.json", "-o", out, "--width",
                                 "16", "--height", "16"}),
                     out + ": cannot write");
  EXPECT_TRUE(entries().empty());
}

TEST_F(RenderCli, ContextLimitIsAClearError) {
  // 16384 is accepted by the scene rules; whether OSMesa can render it depends on the build.
  // Either it renders or it fails with the one-line error naming OSMesa's limit.
  const auto r = runProcess({kExe, "render", kScenes + "/default.json", "-o", path("big.png"),
                             "--width", "16384", "--height", "1"});
  if (r.exit_code != 0) {
    expectOneLineError(r, "OSMesa");
    EXPECT_EQ(entries(), std::vector<std::string>{});
  } else {
    const ImageRGBA8 image = readPng(path("big.png"));
    EXPECT_EQ(image.width, 16384);
    EXPECT_EQ(image.height, 1);
  }
}

}  // namespace
}  // namespace phong
