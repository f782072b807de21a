// `phong-demo inspect` through the real binary: at pixels over the report's scenes and the frame
// suite's, the JSON's `clamped` rounds to `reference_8bit`, `rendered_8bit` is exactly the pixel
// `render` writes, the two agree within 3/255, and each light's contribution is
// attenuation·spot·(diffuse + specular); a background pixel has no terms; outside is bad usage.
#include <filesystem>

#include <cstring>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/image.h"
#include "support/run_process.h"
#include "support/temp_path.h"

namespace phong {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::runProcess;

const std::string kExe = PHONG_DEMO_EXE;
const std::string kSource = PHONG_SOURCE_DIR;
constexpr int kWidth = 160, kHeight = 120;

struct Case {
  const char* name;  // the ctest name: stable, unlike the bytes gtest would print
  const char* scene;
  std::vector<std::string> extra;
};

void PrintTo(const Case& c, std::ostream* out) { *out << c.scene; }

class InspectCli : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override { fs::create_directories(dir_); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_ = test::uniqueTempPath("phong_inspect");
};

std::vector<std::string> sized(std::vector<std::string> args,
                               const std::vector<std::string>& extra) {
  args.insert(args.end(), {"--width", std::to_string(kWidth), "--height", std::to_string(kHeight)});
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

TEST_P(InspectCli, TheBreakdownSumsToTheReferenceAndTheGpuAgrees) {
  const std::string scene = kSource + "/" + GetParam().scene;
  const std::string png = (dir_ / "frame.png").string();
  const auto rendered = runProcess(sized({kExe, "render", scene, "-o", png}, GetParam().extra));
  ASSERT_EQ(rendered.exit_code, 0) << rendered.err;
  const ImageRGBA8 frame = readPng(png);
  int surfaces = 0;
  for (const auto& [x, y] :
       std::vector<std::pair<int, int>>{{80, 60}, {70, 55}, {95, 70}, {60, 40}}) {
    const auto r = runProcess(
        sized({kExe, "inspect", scene, "--pixel", std::to_string(x), std::to_string(y), "--json"},
              GetParam().extra));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json report = json::parse(r.out);
    const std::uint8_t* pixel = frame.pixel(x, y);
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(report["rendered_8bit"][c].get<int>(), pixel[c]) << x << "," << y;
    }
    if (!report["surface"].get<bool>()) continue;
    ++surfaces;
    for (int c = 0; c < 3; ++c) {
      const double clamped = report["clamped"][c].get<double>();
      const int reference = report["reference_8bit"][c].get<int>();
      EXPECT_EQ(reference, int(std::lround(clamped * 255.0)));
      EXPECT_LE(std::abs(reference - int(pixel[c])), 3) << "GPU and reference at " << x << "," << y;
    }
    for (const json& light : report["lights"]) {
      const double s = light["spot"].is_null() ? 1.0 : light["spot"].get<double>();
      for (int c = 0; c < 3; ++c) {
        const double expected =
            light["enabled"].get<bool>()
                ? light["attenuation"].get<double>() * s *
                      (light["diffuse"][c].get<double>() + light["specular"][c].get<double>())
                : 0.0;
        EXPECT_NEAR(light["contribution"][c].get<double>(), expected, 1e-5);
      }
    }
  }
  EXPECT_GE(surfaces, 1) << "no probed pixel lies on the surface";
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, InspectCli,
    ::testing::Values(
        Case{"report", "assets/scenes/report.json", {}},
        Case{"report_exact", "assets/scenes/report.json", {"--lighting-model", "report-exact"}},
        Case{"floor", "assets/scenes/floor.json", {}},
        Case{"default", "assets/scenes/default.json", {}},
        Case{"spots_several", "tests/frames/scenes/spots_several.json", {}},
        Case{"points_diffuse", "tests/frames/scenes/points_several.json", {"--terms", "diffuse"}}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

// `render --show MAP` writes, at each pixel, the colour `inspect --show MAP` reports there: the
// map's value is the breakdown's own (N·L of the light, s, ...), through viridis over the map's
// documented range; normals are (N + 1) / 2.
TEST(InspectCliMaps, TheMapShowsTheInspectorsValues) {
  const fs::path dir = test::uniqueTempPath("phong_maps");
  fs::create_directories(dir);
  const std::string scene = kSource + "/assets/scenes/floor.json";
  for (const char* map : {"n_dot_l:0", "spot:1", "normals", "attenuation:0", "term:diffuse"}) {
    const std::string png = (dir / "map.png").string();
    const auto rendered =
        runProcess(sized({kExe, "render", scene, "-o", png, "--show", map, "--no-legend"}, {}));
    ASSERT_EQ(rendered.exit_code, 0) << rendered.err;
    const ImageRGBA8 image = readPng(png);
    for (const auto& [x, y] : std::vector<std::pair<int, int>>{{50, 75}, {80, 60}, {110, 40}}) {
      const auto r = runProcess(sized({kExe, "inspect", scene, "--pixel", std::to_string(x),
                                       std::to_string(y), "--json", "--show", map},
                                      {}));
      ASSERT_EQ(r.exit_code, 0) << r.err;
      const json report = json::parse(r.out);
      ASSERT_TRUE(report["surface"].get<bool>()) << map << " at " << x << "," << y;
      const json& shown = report["map"];
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(shown["colour_8bit"][c].get<int>(), image.pixel(x, y)[c]) << map;
      }
      const std::string name = map;
      if (name == "n_dot_l:0") {
        EXPECT_DOUBLE_EQ(shown["value"].get<double>(),
                         report["lights"][0]["n_dot_l"].get<double>());
        EXPECT_EQ(shown["range"], json::array({-1.0, 1.0}));
      } else if (name == "spot:1") {
        EXPECT_DOUBLE_EQ(shown["value"].get<double>(), report["lights"][1]["spot"].get<double>());
      } else if (name == "normals") {
        for (int c = 0; c < 3; ++c) {
          const double n = report["normal_eye"][c].get<double>();
          EXPECT_EQ(shown["colour_8bit"][c].get<int>(), int(std::lround((n + 1) / 2 * 255)));
        }
      }
    }
  }
  EXPECT_EQ(
      runProcess(
          sized({kExe, "render", scene, "-o", (dir / "x.png").string(), "--show", "spot:0"}, {}))
          .exit_code,
      1);  // lights[0] of the floor is a point light
  EXPECT_EQ(
      runProcess(
          sized({kExe, "render", scene, "-o", (dir / "x.png").string(), "--show", "glow"}, {}))
          .exit_code,
      2);
  fs::remove_all(dir);
}

// The legend (title, colour bar, range) is burnt into the top of the frame only: the rest of the
// frame is the map's pixels, exactly.
TEST(InspectCliMaps, TheLegendTakesOnlyItsCorner) {
  const fs::path dir = test::uniqueTempPath("phong_legend");
  fs::create_directories(dir);
  const std::string scene = kSource + "/assets/scenes/floor.json";
  const std::string with = (dir / "with.png").string(), without = (dir / "without.png").string();
  ASSERT_EQ(
      runProcess(sized({kExe, "render", scene, "-o", with, "--show", "n_dot_l:0"}, {})).exit_code,
      0);
  ASSERT_EQ(
      runProcess(
          sized({kExe, "render", scene, "-o", without, "--show", "n_dot_l:0", "--no-legend"}, {}))
          .exit_code,
      0);
  const ImageRGBA8 a = readPng(with), b = readPng(without);
  int changed_in_corner = 0, changed_elsewhere = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const bool differs = std::memcmp(a.pixel(x, y), b.pixel(x, y), 3) != 0;
      const bool corner = y < kHeight / 2;  // the box, the width of a 160-pixel frame
      (corner ? changed_in_corner : changed_elsewhere) += differs;
    }
  }
  EXPECT_GT(changed_in_corner, 200);
  EXPECT_EQ(changed_elsewhere, 0);
  fs::remove_all(dir);
}

TEST(InspectCliErrors, BackgroundOutsideAndTheTable) {
  const std::string scene = kSource + "/assets/scenes/report.json";
  const auto background =
      runProcess(sized({kExe, "inspect", scene, "--pixel", "0", "0", "--json"}, {}));
  ASSERT_EQ(background.exit_code, 0) << background.err;
  const json report = json::parse(background.out);
  EXPECT_FALSE(report["surface"].get<bool>());
  EXPECT_FALSE(report.contains("lights"));
  const auto outside = runProcess(sized({kExe, "inspect", scene, "--pixel", "160", "0"}, {}));
  EXPECT_EQ(outside.exit_code, 2);
  EXPECT_EQ(test::lines(outside.err).size(), 1u) << outside.err;
  EXPECT_NE(outside.err.find("outside the 160x120 image"), std::string::npos) << outside.err;
  const auto table = runProcess(sized({kExe, "inspect", scene, "--pixel", "80", "60"}, {}));
  ASSERT_EQ(table.exit_code, 0) << table.err;
  for (const char* row : {"P world", "N eye", "V eye", "lights[1] point", "f_att", "N·L", "R·V",
                          "contribution", "reference 8-bit", "rendered 8-bit"}) {
    EXPECT_NE(table.out.find(row), std::string::npos) << row;
  }
  EXPECT_EQ(runProcess({kExe, "inspect", scene}).exit_code, 2);
}

// A lesson's step N, as its slide shows it: without --step the lesson is bad usage, saying how
// many steps it has; with it, the pixel inspect draws is the slide's pixel (render --out-dir).
TEST(InspectCliLessons, AStepIsInspectedAsItsSlide) {
  const std::string lesson = kSource + "/assets/lessons/report.json";
  const fs::path dir = test::uniqueTempPath("phong_inspect_lesson");
  const auto no_step = runProcess(sized({kExe, "inspect", lesson, "--pixel", "80", "60"}, {}));
  EXPECT_EQ(no_step.exit_code, 2);
  EXPECT_EQ(test::lines(no_step.err).size(), 1u) << no_step.err;
  EXPECT_NE(no_step.err.find("is a lesson: give --step N, 1 to 10"), std::string::npos)
      << no_step.err;
  const auto rendered = runProcess(sized({kExe, "render", lesson, "--out-dir", dir.string()}, {}));
  ASSERT_EQ(rendered.exit_code, 0) << rendered.err;
  const ImageRGBA8 slide = readPng((dir / "02-the-red-second-light-il2-at-pl2-8-0-0.png").string());
  // Step 2 is a grid of two tiles: a pixel of each is explained in its own tile, with that
  // tile's colour, which is the slide's there.
  const std::pair<int, int> points[] = {{30, 60}, {40, 40}, {50, 75}};
  const char* tiles[] = {"C = (1, 0.3, 0): f_att ≈ 0.32", "C = (1, 0, 0): f_att = 1"};
  for (const auto& [x, y] : points) {
    for (int tile = 0; tile < 2; ++tile) {
      const int at_x = x + tile * 81;  // 160 wide: tiles of 79, a gutter of 2
      const auto r = runProcess(sized({kExe, "inspect", lesson, "--step", "2", "--pixel",
                                       std::to_string(at_x), std::to_string(y), "--json"},
                                      {}));
      ASSERT_EQ(r.exit_code, 0) << r.err;
      const json report = json::parse(r.out);
      EXPECT_EQ(report["tile"]["label"], tiles[tile]) << r.out;
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(report["rendered_8bit"][std::size_t(c)].get<int>(), slide.pixel(at_x, y)[c])
            << at_x << "," << y;
      }
    }
  }
  const auto past =
      runProcess(sized({kExe, "inspect", lesson, "--step", "11", "--pixel", "80", "60"}, {}));
  EXPECT_EQ(past.exit_code, 2);
  EXPECT_NE(past.err.find("(not 11)"), std::string::npos) << past.err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace phong
