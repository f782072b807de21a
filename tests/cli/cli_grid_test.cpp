// Small multiples and lesson claims through the real binary: `render --variant` puts each
// variant's own frame in its tile, exactly; the difference tile is zero where the variants agree
// and not where they differ; a bad variant is one line and nothing written; a sequence takes the
// grid and its captions; `check` holds every claim of the report lesson and fails a false one.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "image/image.h"
#include "support/run_process.h"
#include "support/temp_path.h"

namespace phong {
namespace {

namespace fs = std::filesystem;
using test::runProcess;

const std::string kExe = PHONG_DEMO_EXE;
const std::string kSource = PHONG_SOURCE_DIR;
const std::string kLesson = kSource + "/assets/lessons/report.json";
const std::string kReport = kSource + "/assets/scenes/report.json";
// Two tiles of 159 x 120 (a 2-px gutter): wider than tall, so each is its variant's own frame.
constexpr int kWidth = 320, kHeight = 120, kTile = 159;

class GridCli : public ::testing::Test {
 protected:
  void SetUp() override { fs::create_directories(dir_); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_ = test::uniqueTempPath("phong_grid_cli");
};

// The largest channel difference between `a` at (ax + x, y) and `b` at (x, y), over a w × h box
// of `b` starting at (0, y0).
int maxDifference(const ImageRGBA8& a, int ax, const ImageRGBA8& b, int y0, int w, int h) {
  int worst = 0;
  for (int y = y0; y < y0 + h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int k = 0; k < 3; ++k)
        worst = std::max(worst, std::abs(a.pixel(ax + x, y)[k] - b.pixel(x, y)[k]));
    }
  }
  return worst;
}

const char kNear[] = "near: lights[1].position=[-6,0,0]";
const char kFar[] = "far: lights[1].position=[-12,0,0]; lights[1].attenuation=[1,0.3,0]";

TEST_F(GridCli, EachTileIsItsVariantsOwnFrame) {
  const std::vector<std::string> base = {"--only-light", "1", "--set",
                                         "camera.position=[-4,0,0.5]"};
  std::vector<std::string> grid = {kExe,      "render",    kReport,    "-o",  path("grid.png"),
                                   "--width", "320",       "--height", "120", "--variant",
                                   kNear,     "--variant", kFar};
  grid.insert(grid.end(), base.begin(), base.end());
  const auto r = runProcess(grid);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ImageRGBA8 image = readPng(path("grid.png"));
  ASSERT_EQ(image.width, kWidth);
  int tile = 0;
  for (const std::string& sets :
       {std::string("lights[1].position=[-6,0,0]"), std::string("lights[1].position=[-12,0,0]")}) {
    std::vector<std::string> one = {
        kExe,       "render", kReport, "-o", path("one.png"), "--width", std::to_string(kTile),
        "--height", "120",    "--set", sets};
    one.insert(one.end(), base.begin(), base.end());
    ASSERT_EQ(runProcess(one).exit_code, 0);
    const ImageRGBA8 alone = readPng(path("one.png"));
    // Below the labels (the top fifth): the tile is the variant's frame, exactly.
    EXPECT_EQ(maxDifference(image, tile * (kTile + 2), alone, kHeight / 5, kTile, kHeight * 4 / 5),
              0)
        << "tile " << tile;
    ++tile;
  }
  EXPECT_EQ(image.pixel(kTile, kHeight / 2)[0], 255);  // the gutter
  EXPECT_EQ(image.pixel(kTile + 1, kHeight / 2)[1], 255);
}

TEST_F(GridCli, TheDifferenceTileIsZeroWhereTheVariantsAgree) {
  const auto r = runProcess({kExe, "render", kReport, "-o", path("d.png"), "--width", "480",
                             "--height", "120", "--variant", "corrected", "--variant",
                             "exact: lighting_model=report-exact", "--difference", "1,2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ImageRGBA8 image = readPng(path("d.png"));
  // Three tiles in a row of 158; the difference's background (equal: 0) is viridis(0), its
  // sphere (the two models differ there) is not.
  const int x0 = 2 * (158 + 2);
  const std::uint8_t* background = image.pixel(x0 + 150, kHeight - 5);
  const std::uint8_t* sphere = image.pixel(x0 + 79, kHeight / 2 + 20);
  EXPECT_LT(std::abs(int(background[0]) - 68), 4);  // viridis(0) = (68, 1, 84)
  EXPECT_LT(std::abs(int(background[2]) - 84), 4);
  EXPECT_GT(std::abs(int(sphere[1]) - int(background[1])), 30) << "the models differ there";
}

TEST_F(GridCli, ABadVariantIsOneLineAndNothingWritten) {
  struct Case {
    std::vector<std::string> args;
    int exit_code;
    std::string says;
  };
  const std::vector<Case> cases = {
      {{"--variant", "one"}, 2, "a grid shows 2 to 4 variants, not 1"},
      {{"--variant", ": lights[1].enabled=false", "--variant", "b"}, 2, "must be LABEL"},
      {{"--variant", "a", "--variant", "a"}, 2, "two variants are labelled 'a'"},
      {{"--difference", "1,2"}, 2, "--difference: is the difference of two variants"},
      {{"--variant", "a", "--variant", "b", "--difference", "1,5"},
       2,
       "difference: variant 5 does not exist"},
      {{"--variant", "a", "--variant", "b", "--split", "report-exact"}, 2, "not both"},
      {{"--variant", "a", "--variant", "b: lights[9].enabled=false"}, 1, "variant 'b': "},
      {{"--variant", "a", "--variant", "b", "--variant", "c", "--variant", "d", "--width", "30",
        "--height", "20"},
       1,
       "30x20 is too small for 4 tiles"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {kExe, "render", kReport, "-o", path("x.png")};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const auto r = runProcess(args);
    EXPECT_EQ(r.exit_code, c.exit_code) << r.err;
    EXPECT_EQ(test::lines(r.err).size(), 1u) << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("x.png")));
  }
}

TEST_F(GridCli, ASequenceTakesTheGridAndItsCaptions) {
  const auto r = runProcess({kExe, "render", kReport, "--out-dir", path("frames"), "--width", "320",
                             "--height", "180", "--animate", "lights[1].attenuation[1]=0:1",
                             "--frames", "3", "--variant", "corrected", "--variant",
                             "exact: lighting_model=report-exact", "--captions"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ImageRGBA8 first = readPng(path("frames/0001.png"));
  const ImageRGBA8 last = readPng(path("frames/0003.png"));
  // The caption band (its values) differs between the frames; the gutter stands in each.
  int band = 0;
  for (int y = 150; y < 180; ++y) {
    for (int x = 0; x < 320; ++x)
      band = std::max(band, std::abs(first.pixel(x, y)[0] - last.pixel(x, y)[0]));
  }
  EXPECT_GT(band, 100) << "the caption names each frame's value";
  EXPECT_EQ(first.pixel(159, 20)[0], 255);
  // A split sequence too.
  const auto split =
      runProcess({kExe, "render", kReport, "--out-dir", path("split"), "--width", "160", "--height",
                  "90", "--animate", "orbit:camera", "--frames", "2", "--split", "report-exact"});
  EXPECT_EQ(split.exit_code, 0) << split.err;
  EXPECT_TRUE(fs::exists(path("split/0002.png")));
}

TEST_F(GridCli, EveryClaimOfTheReportLessonHolds) {
  const auto r = runProcess({kExe, "check", kLesson});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(r.out.find("FAILS"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("claims hold, on 10 steps"), std::string::npos) << r.out;
  // On a projector's 1920 x 1080 too, and laid out as the captioned slides (the grid above the
  // caption's band, beside the code): the claims are about the picture, not its size.
  const auto big = runProcess(
      {kExe, "check", kLesson, "--width", "1920", "--height", "1080", "--captions", "--code"});
  EXPECT_EQ(big.exit_code, 0) << big.out << big.err;
  // Every dim tile is dim by design, its caption saying so (a "dim" claim): none is warned of.
  EXPECT_EQ(big.out.find("warns"), std::string::npos) << big.out;
  EXPECT_NE(big.out.find("shows  the difference tile \"|corrected − report-exact|\": up to "),
            std::string::npos)
      << big.out;
}

// A tile under 100/255 is warned of, at the slide's size, unless a "dim" claim says the caption
// means it; a "dim" claim on a bright tile fails. The difference tile's figure is the one its
// scale shows on the slide (differenceBetween, the same frames).
TEST_F(GridCli, ADimTileIsWarnedOfUnlessItsCaptionMeansIt) {
  const std::string lesson = path("dim.json");
  const auto check = [&](const std::string& claim) {
    std::ofstream(lesson) << R"({"title": "t", "steps": [{
      "title": "dim", "caption": "The far tile is dim by design.", "scene": ")"
                          << kSource << R"(/assets/scenes/default.json",
      "variants": [{"label": "lit"}, {"label": "far", "set": {"lights[0].enabled": false,
        "lights[1].enabled": false, "lights[2].enabled": false, "lights[3].enabled": false,
        "ambient": [0.1, 0.1, 0.1]}}], "difference": [1, 2],
      "claims": [)" << claim
                          << "]}]}";
    return runProcess({kExe, "check", lesson});
  };
  const auto unsaid = check(R"({"brightest": 150, "tile": 1})");
  EXPECT_EQ(unsaid.exit_code, 0) << unsaid.out;  // a warning fails nothing
  EXPECT_NE(unsaid.out.find("  warns  \"far\": its brightest lit channel is "), std::string::npos)
      << unsaid.out;
  EXPECT_NE(unsaid.out.find("1 of 1 claim holds, on 1 step; 1 warning"), std::string::npos)
      << unsaid.out;
  EXPECT_NE(unsaid.out.find("  shows  the difference tile \"|lit − far|\": up to "),
            std::string::npos)
      << unsaid.out;
  const auto said = check(R"({"dim": 2})");
  EXPECT_EQ(said.exit_code, 0) << said.out;
  EXPECT_EQ(said.out.find("warns"), std::string::npos) << said.out;
  EXPECT_NE(said.out.find("  holds  \"far\" is dim by design"), std::string::npos) << said.out;
  const auto wrong = check(R"({"dim": 1})");
  EXPECT_EQ(wrong.exit_code, 1) << wrong.out;
  EXPECT_NE(wrong.out.find("  FAILS  \"lit\" is dim by design"), std::string::npos) << wrong.out;
}

TEST_F(GridCli, EveryClaimOfTheModelsLessonHolds) {
  // The shading ladder: flat beside Phong, Gouraud on the coarse sphere, Blinn-Phong at one α
  // and at the α that matches, the shininess, linear beside sRGB: each slide's claims on the
  // GPU's frames.
  const std::string models = kSource + "/assets/lessons/models.json";
  for (const std::vector<std::string>& size :
       {std::vector<std::string>{},
        std::vector<std::string>{"--width", "1920", "--height", "1080", "--captions", "--code"}}) {
    std::vector<std::string> args = {kExe, "check", models};
    args.insert(args.end(), size.begin(), size.end());
    const auto r = runProcess(args);
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_EQ(r.out.find("FAILS"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("19 of 19 claims hold, on 6 steps"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("warns"), std::string::npos) << "a tile too dim to project: " << r.out;
  }
}

// `brightest` is every tile's, unless it names one, and counts the light a surface is given,
// not the light it emits: the cube's glowing edges with every light off pass for no lit model.
TEST_F(GridCli, BrightestIsEveryTilesAndLeavesTheGlowOut) {
  const std::string lesson = path("bright.json");
  const auto check = [&](const std::string& claim) {
    std::ofstream(lesson) << R"({"title": "t", "steps": [{
      "title": "glow", "caption": "The cube.", "scene": ")"
                          << kSource << R"(/assets/scenes/default.json",
      "variants": [{"label": "lit"}, {"label": "dark", "set": {"lights[0].enabled": false,
        "lights[1].enabled": false, "lights[2].enabled": false, "lights[3].enabled": false,
        "ambient": [0, 0, 0]}}],
      "claims": [)" << claim
                          << "]}]}";
    return runProcess({kExe, "check", lesson});
  };
  const auto every = check(R"({"brightest": 150})");
  EXPECT_EQ(every.exit_code, 1) << every.out;
  EXPECT_NE(every.out.find("FAILS  every tile: the dimmest, \"dark\", has its brightest lit "
                           "channel at 0/255"),
            std::string::npos)
      << every.out;
  const auto lit = check(R"({"brightest": 150, "tile": 1})");
  EXPECT_EQ(lit.exit_code, 0) << lit.out;
  const auto dark = check(R"({"brightest": 1, "tile": 2})");
  EXPECT_EQ(dark.exit_code, 1) << "the emissive edges counted as light: " << dark.out;
}

TEST_F(GridCli, AFalseClaimFailsAndSaysWhatWasMeasured) {
  const std::string lesson = path("false.json");
  std::ofstream(lesson) << R"({"title": "t", "steps": [{
    "title": "far", "caption": "The red light far away.", "scene": ")"
                        << kReport << R"(",
    "set": {"lights[0].enabled": false, "lights[2].enabled": false, "lights[3].enabled": false,
            "camera.position": [-4, 0, 0.5]},
    "variants": [{"label": "near", "set": {"lights[1].position": [-3, 0, 0]}},
                 {"label": "far", "set": {"lights[1].position": [-12, 0, 0]}}],
    "claims": [{"brighter": [2, 1]}, {"map": "attenuation:1", "tile": 1, "over": "lit",
                "range": [0.9, 1]}, {"brightest": 250}, {"differ": [1, 2], "where": "model",
                "at_least": 5}]}]})";
  const auto r = runProcess({kExe, "check", lesson});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const std::vector<std::string> out = test::lines(r.out);
  ASSERT_EQ(out.size(), 7u) << r.out;
  EXPECT_EQ(out[1].rfind("  FAILS  \"far\" is brighter than \"near\"", 0), 0u) << out[1];
  EXPECT_EQ(out[2].rfind("  FAILS  attenuation:1 on the part lit by lights[1] of \"near\"", 0), 0u)
      << out[2];
  EXPECT_EQ(out[3].rfind(
                "  FAILS  every tile: the dimmest, \"far\", has its brightest lit channel at ", 0),
            0u)
      << out[3];
  EXPECT_EQ(out[4].rfind("  holds  \"near\" and \"far\" differ on the model by up to ", 0), 0u)
      << out[4];
  EXPECT_EQ(out[5].rfind("  warns  \"far\": its brightest lit channel is ", 0), 0u) << out[5];
  EXPECT_NE(out[6].find("1 of 4 claims hold"), std::string::npos) << out[6];
  // A claim that names what its tile's scene lacks is said when the lesson is read, naming it.
  const std::vector<std::pair<std::string, std::string>> bad = {
      {R"({"map": "distance:x", "tile": 1, "over": "lit", "range": [0, 1]})",
       "steps[0].claims[0].map: the step's scene has no lights[x]"},
      {R"({"map": "term:diffuse", "tile": 2, "range": [0, 1]})", "is shown as colours"},
      {R"({"differ": [1, 2], "where": "inside_cone:1", "at_least": 5})", "lights[1] is not a spot"},
      {R"({"map": "attenuation:7", "tile": 1, "range": [0, 1]})", "steps[0].claims[0].map: "},
      {R"({"map": "nope:1", "tile": 1, "range": [0, 1]})", "or, in a claim, distance:K"},
      {R"({"map": "n_dot_l:0", "range": [0, 1]})", "needs \"tile\": which one (1 to 2)"},
  };
  for (const auto& [claim, says] : bad) {
    const std::string file = path("bad.json");
    std::ofstream(file) << R"({"title": "t", "steps": [{"title": "a", "caption": "b.", "scene": ")"
                        << kReport << R"(", "variants": [{"label": "x"}, {"label": "y"}],
      "claims": [)" << claim
                        << "]}]}";
    const auto refused = runProcess({kExe, "check", file});
    EXPECT_EQ(refused.exit_code, 1) << claim;
    EXPECT_EQ(test::lines(refused.err).size(), 1u) << refused.err;
    EXPECT_NE(refused.err.find(says), std::string::npos) << claim << "\n" << refused.err;
  }
  // A scene is not a lesson.
  const auto scene = runProcess({kExe, "check", kReport});
  EXPECT_EQ(scene.exit_code, 1);
  EXPECT_NE(scene.err.find("is not a lesson"), std::string::npos) << scene.err;
}

}  // namespace
}  // namespace phong
