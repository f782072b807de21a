// `phong-demo render LESSON --out-dir` and `render --split` through the real binary: one PNG per
// step, named by number and title; a step is the scene its "set" paths make on the command line;
// a split frame is the two lighting models' frames, half each; captions change only the bottom
// band; a bad lesson writes nothing.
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
constexpr int kWidth = 320, kHeight = 180;

class LessonCli : public ::testing::Test {
 protected:
  void SetUp() override { fs::create_directories(dir_); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_ = test::uniqueTempPath("phong_lesson_cli");
};

std::vector<std::string> sized(std::vector<std::string> args) {
  args.insert(args.end(), {"--width", std::to_string(kWidth), "--height", std::to_string(kHeight)});
  return args;
}

// The largest channel difference between two frames in rows [y0, y1) and columns [x0, x1).
int maxDifference(const ImageRGBA8& a, const ImageRGBA8& b, int x0, int x1, int y0, int y1) {
  int worst = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      for (int k = 0; k < 3; ++k)
        worst = std::max(worst, std::abs(a.pixel(x, y)[k] - b.pixel(x, y)[k]));
    }
  }
  return worst;
}

std::vector<std::string> filesIn(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

TEST_F(LessonCli, OnePngPerStepEachTheSceneItsSetPathsMake) {
  const auto r = runProcess(sized({kExe, "render", kLesson, "--out-dir", path("slides")}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> names = filesIn(dir_ / "slides");
  ASSERT_EQ(names.size(), 10u);
  EXPECT_EQ(names.front(), "01-the-guided-light-alone.png");
  EXPECT_EQ(names[9].substr(0, 3), "10-");
  // Step 1 is the report's scene with the lesson's three "set" paths, given to --set instead.
  const auto direct = runProcess(
      sized({kExe, "render", kReport, "-o", path("step1.png"), "--set", "lights[1].enabled=false",
             "--set", "lights[2].enabled=false", "--set", "lights[3].enabled=false"}));
  ASSERT_EQ(direct.exit_code, 0) << direct.err;
  const ImageRGBA8 slide = readPng(path("slides/" + names.front()));
  EXPECT_EQ(maxDifference(slide, readPng(path("step1.png")), 0, kWidth, 0, kHeight), 0);
}

TEST_F(LessonCli, ASplitFrameIsEachModelsFrameHalfEach) {
  for (const auto& [name, extra] : std::vector<std::pair<std::string, std::vector<std::string>>>{
           {"split.png", {"--split", "report-exact"}},
           {"corrected.png", {}},
           {"exact.png", {"--lighting-model", "report-exact"}}}) {
    std::vector<std::string> args = sized({kExe, "render", kReport, "-o", path(name)});
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = runProcess(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const ImageRGBA8 split = readPng(path("split.png"));
  const ImageRGBA8 corrected = readPng(path("corrected.png"));
  const ImageRGBA8 exact = readPng(path("exact.png"));
  // Below the labels (the top eighth), away from the 2-px divider.
  const int top = kHeight / 8, half = kWidth / 2;
  EXPECT_EQ(maxDifference(split, corrected, 0, half - 1, top, kHeight), 0);
  EXPECT_EQ(maxDifference(split, exact, half + 1, kWidth, top, kHeight), 0);
  EXPECT_GT(maxDifference(corrected, exact, half + 1, kWidth, top, kHeight), 20)
      << "the two models should differ on the report's scene";
  EXPECT_EQ(split.pixel(half, kHeight / 2)[0], 255);  // the divider
}

// --captions: the caption in a band of its own under the frame, which is drawn above it at the
// height left (the caption covers none of the model): the frame's rows are a plain render at
// that height, the band's are black with the text in it.
TEST_F(LessonCli, CaptionsTakeABandOfTheirOwnUnderTheFrame) {
  const std::string lesson = path("grey.json");
  std::ofstream(lesson) << R"js({"title": "t", "steps": [
    {"title": "A title", "caption": "A caption under the frame.", "scene": ")js"
                        << kReport << R"js(", "set": {"render.background": [0.5, 0.5, 0.5]}}]})js";
  const auto r =
      runProcess(sized({kExe, "render", lesson, "--out-dir", path("captioned"), "--captions"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ImageRGBA8 captioned = readPng(path("captioned/01-a-title.png"));
  ASSERT_EQ(captioned.height, kHeight);
  // The band: the rows at the bottom whose left edge (left of the text's margin) is black.
  int band = 0;
  while (band < kHeight && captioned.pixel(1, kHeight - 1 - band)[0] == 0) ++band;
  EXPECT_GT(band, kHeight / 8);
  EXPECT_LT(band, kHeight / 2);
  EXPECT_GT(captioned.pixel(1, kHeight - 1 - band)[0], 100) << "the grey frame above the band";
  const auto plain =
      runProcess({kExe, "render", lesson, "--out-dir", path("plain"), "--width",
                  std::to_string(kWidth), "--height", std::to_string(kHeight - band)});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const ImageRGBA8 frame = readPng(path("plain/01-a-title.png"));
  EXPECT_EQ(maxDifference(frame, captioned, 0, kWidth, 0, kHeight - band), 0);
  int ink = 0;  // the caption's text, in the band
  for (int y = kHeight - band; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) ink += captioned.pixel(x, y)[0] > 150 ? 1 : 0;
  }
  EXPECT_GT(ink, 50);
}

// --code: a step's code in a column at the right, the frame in the rest; the highlighted line
// on its amber band; a step without code is the slide it was; a scene refuses --code.
TEST_F(LessonCli, CodeTakesAColumnBesideTheFrameWithItsLineHighlighted) {
  const std::string lesson = path("code.json");
  std::ofstream(lesson) << R"js({"title": "t", "steps": [
    {"title": "a", "caption": "b.", "scene": ")js"
                        << kReport << R"js(", "code": [{"file": ")js" << kSource
                        << R"js(/shaders/phong.frag", "part": "attenuation",
      "highlight": ["C.z * d * d"]}]},
    {"title": "c", "caption": "d."}]})js";
  constexpr int kW = 960, kH = 540;
  const auto size = {std::string("--width"), std::to_string(kW), std::string("--height"),
                     std::to_string(kH)};
  std::vector<std::string> plain_args = {kExe, "render", lesson, "--out-dir", path("plain")};
  std::vector<std::string> code_args = {kExe,        "render",     lesson,
                                        "--out-dir", path("code"), "--code"};
  plain_args.insert(plain_args.end(), size.begin(), size.end());
  code_args.insert(code_args.end(), size.begin(), size.end());
  ASSERT_EQ(runProcess(plain_args).exit_code, 0);
  const auto r = runProcess(code_args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ImageRGBA8 plain = readPng(path("plain/01-a.png"));
  const ImageRGBA8 code = readPng(path("code/01-a.png"));
  ASSERT_EQ(code.width, kW);
  ASSERT_EQ(code.height, kH);
  const int column = kW - kW * 9 / 25;  // text/code_view.h: 36 % of the width
  EXPECT_GT(maxDifference(plain, code, 0, column, 0, kH), 20) << "the frame is narrower";
  int ground = 0, band_rows = 0, ink = 0;
  for (int y = 0; y < kH; ++y) {
    bool band = false;
    for (int x = column; x < kW; ++x) {
      const std::uint8_t* p = code.pixel(x, y);
      ground += p[0] == 22 && p[1] == 22 && p[2] == 28;
      band = band || (p[0] == 92 && p[1] == 70 && p[2] == 16);
      ink += p[0] > 150 && p[1] > 150 && p[2] > 150;
    }
    band_rows += band;
  }
  const int area = (kW - column) * kH;
  EXPECT_GT(ground, area / 2) << "the column's dark ground";
  EXPECT_GT(ink, 200) << "the code's text";
  // One highlighted line: its band a line high (a 60th to a 30th of the height), or two rows
  // where the line wraps at the caption's size (text/code_view.h).
  EXPECT_GE(band_rows, kH / 60);
  EXPECT_LE(band_rows, kH / 12);
  EXPECT_EQ(
      maxDifference(readPng(path("plain/02-c.png")), readPng(path("code/02-c.png")), 0, kW, 0, kH),
      0);
  // inspect --code reads the slide so laid out: the frame at the left, the column nothing.
  const std::vector<std::string> inspect = {kExe,       "inspect", lesson,    "--step",
                                            "1",        "--code",  "--width", "960",
                                            "--height", "540",     "--pixel"};
  std::vector<std::string> in_column = inspect, on_frame = inspect;
  in_column.insert(in_column.end(), {std::to_string(column + 10), "270"});
  on_frame.insert(on_frame.end(), {std::to_string(column / 2), "270"});
  const auto column_pick = runProcess(in_column);
  EXPECT_EQ(column_pick.exit_code, 2);
  EXPECT_NE(column_pick.err.find("lies in the code column of step 1"), std::string::npos)
      << column_pick.err;
  const auto frame_pick = runProcess(on_frame);
  EXPECT_EQ(frame_pick.exit_code, 0) << frame_pick.err;
  EXPECT_NE(frame_pick.out.find("of 960x540"), std::string::npos) << frame_pick.out;
  const auto scene = runProcess({kExe, "render", kReport, "--code", "-o", path("scene.png")});
  EXPECT_EQ(scene.exit_code, 1);
  EXPECT_NE(scene.err.find("--code shows a lesson step's \"code\""), std::string::npos)
      << scene.err;
  EXPECT_FALSE(fs::exists(path("scene.png")));
}

TEST_F(LessonCli, ABadLessonWritesNothing) {
  const std::string lesson = path("bad.json");
  std::ofstream(lesson) << R"({"title": "t", "steps": [{"title": "a", "caption": "b.", "scene": ")"
                        << kReport
                        << R"("}, {"title": "c", "caption": "d.", "set": {"ambient": 7}}]})";
  const auto r = runProcess(sized({kExe, "render", lesson, "--out-dir", path("out")}));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.rfind("phong-demo: error: " + lesson + ": steps[1].set: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(path("out")) && !fs::is_empty(path("out")));
  const auto to_one = runProcess(sized({kExe, "render", kLesson, "-o", path("one.png")}));
  EXPECT_EQ(to_one.exit_code, 1);
  EXPECT_NE(to_one.err.find("give --out-dir DIR"), std::string::npos) << to_one.err;
  EXPECT_FALSE(fs::exists(path("one.png")));
  // The message names what was given: an animation asked of a lesson, no -o.
  const auto animated = runProcess(sized({kExe, "render", kLesson, "--animate", "orbit:camera",
                                          "--frames", "2", "--gif", path("x.gif")}));
  EXPECT_EQ(animated.exit_code, 1);
  EXPECT_NE(animated.err.find("not one scene to animate"), std::string::npos) << animated.err;
  EXPECT_EQ(animated.err.find("not -o"), std::string::npos) << animated.err;
  EXPECT_FALSE(fs::exists(path("x.gif")));
}

}  // namespace
}  // namespace phong
