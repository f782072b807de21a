// `phong-demo compare` as a user runs it: exit codes 0/1/2, tolerance and max-bad-percent, sizes
// that differ, the --json fields, the --diff PNG, and errors that name the file. The test images
// are written and read through image/image.h (stb), the same code the program uses.
#include <stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/image.h"
#include "support/run_process.h"

namespace phong {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::runProcess;

const std::string kExe = PHONG_DEMO_EXE;
constexpr int W = 100, H = 80;  // 8000 pixels: one pixel is 0.0125 %

std::vector<std::uint8_t> grey(int value = 100, int width = W, int height = H) {
  std::vector<std::uint8_t> pixels;
  pixels.reserve(std::size_t(width) * height * 4);
  for (int i = 0; i < width * height; ++i) {
    for (int c = 0; c < 3; ++c) pixels.push_back(std::uint8_t(value));
    pixels.push_back(255);
  }
  return pixels;
}

void poke(std::vector<std::uint8_t>& pixels, int x, int y, int delta, int width = W) {
  std::uint8_t& red = pixels[(std::size_t(y) * width + x) * 4];
  red = std::uint8_t(std::clamp(int(red) + delta, 0, 255));
}

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

struct Figures {
  int exit_code = -1;
  json f;  // discarded when stdout was not JSON
};

class CompareCli : public ::testing::Test {
 protected:
  void SetUp() override {
    // Unique per run: other people may run the same tests on this machine at the same time.
    std::string pattern = (fs::temp_directory_path() / "phong_compare_XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
    expected_ = png("expected.png", grey());
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  std::string png(const std::string& name, const std::vector<std::uint8_t>& pixels, int width = W,
                  int height = H) const {
    ImageRGBA8 image;
    image.width = width;
    image.height = height;
    image.pixels = pixels;
    writePngAtomic(image, path(name));
    return path(name);
  }

  static test::ProcessResult compare(std::vector<std::string> args) {
    args.insert(args.begin(), {kExe, "compare"});
    return runProcess(args);
  }

  static Figures figures(std::vector<std::string> args) {
    args.push_back("--json");
    const test::ProcessResult r = compare(args);
    Figures result{r.exit_code, json::parse(r.out, nullptr, /*allow_exceptions=*/false)};
    if (result.f.is_discarded()) ADD_FAILURE() << "--json printed no JSON:\n" << r.out << r.err;
    return result;
  }

  fs::path dir_;
  std::string expected_;
};

TEST_F(CompareCli, IdenticalIsExit0) {
  const auto r = compare({expected_, png("same.png", grey())});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "max channel difference: 0/255")) << r.out;
  EXPECT_TRUE(contains(r.out, "PSNR: inf")) << r.out;
  EXPECT_TRUE(contains(r.out, "changed region: none")) << r.out;
}

TEST_F(CompareCli, ToleranceIsPerChannelAndInclusive) {
  // Every pixel off by exactly the default tolerance 3.
  Figures within = figures({expected_, png("within.png", grey(103))});
  EXPECT_EQ(within.exit_code, 0);
  EXPECT_EQ(within.f.at("bad_pixels"), 0);
  EXPECT_EQ(within.f.at("max_channel_diff"), 3);
  Figures over = figures({expected_, png("over.png", grey(104))});
  EXPECT_EQ(over.exit_code, 1);
  EXPECT_EQ(over.f.at("bad_pixels"), W * H);
  Figures allowed = figures({expected_, png("over.png", grey(104)), "--tolerance", "4"});
  EXPECT_EQ(allowed.exit_code, 0);
}

TEST_F(CompareCli, MaxBadPercent) {
  std::vector<std::uint8_t> actual = grey();
  // 8 of 8000 pixels = 0.1 %: exactly the default, still the same.
  for (int x = 0; x < 8; ++x) poke(actual, 10 + x, 20, 50);
  std::string file = png("eight.png", actual);
  EXPECT_EQ(compare({expected_, file}).exit_code, 0);
  poke(actual, 30, 40, 50);  // 9 pixels = 0.1125 %: over
  file = png("nine.png", actual);
  Figures nine = figures({expected_, file});
  EXPECT_EQ(nine.exit_code, 1);
  EXPECT_EQ(nine.f.at("bad_pixels"), 9);
  EXPECT_NEAR(nine.f.at("bad_percent").get<double>(), 0.1125, 0.5e-7);
  EXPECT_EQ(nine.f.at("changed_region"), (json{{"x0", 10}, {"y0", 20}, {"x1", 30}, {"y1", 40}}));
  EXPECT_EQ(compare({expected_, file, "--max-bad-percent", "0.2"}).exit_code, 0);
  EXPECT_EQ(compare({expected_, file, "--max-bad-percent", "0"}).exit_code, 1);
}

TEST_F(CompareCli, JsonFields) {
  std::vector<std::uint8_t> actual = grey();
  poke(actual, 5, 6, 40);
  Figures one =
      figures({expected_, png("one.png", actual), "--tolerance", "2", "--max-bad-percent", "0"});
  EXPECT_EQ(one.exit_code, 1);
  for (const char* key : {"same_size", "expected_size", "actual_size", "tolerance",
                          "max_bad_percent", "max_channel_diff", "bad_pixels", "total_pixels",
                          "bad_percent", "rmse", "psnr_db", "changed_region", "passed"}) {
    EXPECT_TRUE(one.f.contains(key)) << key;
  }
  EXPECT_EQ(one.f.at("tolerance"), 2);
  EXPECT_EQ(one.f.at("max_channel_diff"), 40);
  EXPECT_EQ(one.f.at("total_pixels"), W * H);
  EXPECT_EQ(one.f.at("expected_size"), json::array({W, H}));
  // RMSE over the RGB channels: one channel of one pixel off by 40.
  EXPECT_NEAR(one.f.at("rmse").get<double>(), std::sqrt(40.0 * 40.0 / (3.0 * W * H)), 0.5e-6);
  EXPECT_GT(one.f.at("psnr_db").get<double>(), 0);
  EXPECT_EQ(one.f.at("passed"), json(false));  // a JSON boolean, not 0

  Figures same = figures({expected_, png("same.png", grey())});
  EXPECT_TRUE(same.f.at("psnr_db").is_null());  // infinite
  EXPECT_TRUE(same.f.at("changed_region").is_null());
  EXPECT_EQ(same.f.at("passed"), json(true));
}

TEST_F(CompareCli, SizesDifferIsADifferenceSaidAsSuch) {
  const std::string small = png("small.png", grey(100, 50, 40), 50, 40);
  const auto r = compare({expected_, small});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.out, "sizes differ")) << r.out;
  EXPECT_TRUE(contains(r.out, expected_ + " is " + std::to_string(W) + "x" + std::to_string(H)))
      << r.out;
  EXPECT_TRUE(contains(r.out, small + " is 50x40")) << r.out;
  Figures f = figures({expected_, small});
  EXPECT_EQ(f.exit_code, 1);
  EXPECT_EQ(f.f.at("same_size"), json(false));
  EXPECT_EQ(f.f.at("actual_size"), json::array({50, 40}));
  EXPECT_TRUE(f.f.at("rmse").is_null());
}

TEST_F(CompareCli, DiffWritesAHeatMapPng) {
  std::vector<std::uint8_t> actual = grey();
  poke(actual, 7, 9, 60);
  const std::string diff = path("diff.png");
  const auto r = compare({expected_, png("a.png", actual), "--diff", diff});
  // One pixel is within 0.1 %, but the map still shows it.
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // An 8-bit RGBA, non-interlaced PNG: IHDR's bit depth, colour type and interlace method.
  std::ifstream in(diff, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  ASSERT_GE(bytes.size(), 29u);
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  EXPECT_EQ(int(bytes[24]), 8);  // bits per channel
  EXPECT_EQ(int(bytes[25]), 6);  // RGBA
  EXPECT_EQ(int(bytes[28]), 0);  // not interlaced
  ImageRGBA8 map;
  ASSERT_NO_THROW(map = readPng(diff));
  ASSERT_EQ(map.width, W);
  ASSERT_EQ(map.height, H);
  const std::uint8_t* hot = map.pixel(7, 9);
  const std::uint8_t* cold = map.pixel(0, 0);
  EXPECT_EQ(hot[0], 255);       // the changed pixel is marked in red/yellow/white
  EXPECT_LT(cold[0], 100 / 2);  // the rest is a dimmed copy of the expected frame
  EXPECT_EQ(cold[0], cold[1]);
}

TEST_F(CompareCli, UnreadableFilesAreExit2AndNamed) {
  const std::string missing = path("nope.png");
  const auto gone = compare({expected_, missing});
  EXPECT_EQ(gone.exit_code, 2);
  EXPECT_TRUE(contains(gone.err, missing)) << gone.err;
  EXPECT_EQ(gone.out, "");

  const std::string text = path("text.png");
  std::ofstream(text) << "not an image\n";
  const auto not_png = compare({text, expected_});
  EXPECT_EQ(not_png.exit_code, 2);
  EXPECT_TRUE(contains(not_png.err, text + ": not a PNG")) << not_png.err;

  const std::string truncated = path("truncated.png");
  {
    std::ifstream in(expected_, std::ios::binary);
    const std::string whole{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    ASSERT_GT(whole.size(), 60u);  // so that cutting it at 60 bytes does cut it
    std::ofstream(truncated, std::ios::binary) << whole.substr(0, 60);
  }
  const auto cut = compare({expected_, truncated});
  EXPECT_EQ(cut.exit_code, 2);
  EXPECT_TRUE(contains(cut.err, truncated)) << cut.err;
  EXPECT_EQ(test::lines(trimmed(cut.err)).size(), 1u) << cut.err;
}

TEST_F(CompareCli, UnwritableDiffIsExit2AndLeavesNothing) {
  const fs::path diff = dir_ / "no-such-dir" / "diff.png";
  const auto r = compare({expected_, png("b.png", grey()), "--diff", diff.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, diff.string())) << r.err;
  EXPECT_FALSE(fs::exists(diff.parent_path()));
}

TEST_F(CompareCli, BadUsageIsExit2) {
  EXPECT_EQ(compare({expected_}).exit_code, 2);
  EXPECT_EQ(compare({expected_, expected_, "--bogus"}).exit_code, 2);
  EXPECT_EQ(compare({expected_, expected_, "--tolerance", "300"}).exit_code, 2);
  EXPECT_EQ(compare({expected_, expected_, "--max-bad-percent"}).exit_code, 2);
}

}  // namespace
}  // namespace phong
