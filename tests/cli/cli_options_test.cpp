// The command line's parsers, without running a command: every option reaches its field, and bad
// usage is a UsageError whose message says which option and why (the exit code 2 and the
// one-line form are checked on the real binary in cli_render_test).
#include <gtest/gtest.h>

#include "app/command_line.h"
#include "app/commands.h"

namespace phong {
namespace {

#if PHONG_HAVE_VIEWER  // a build without the viewer (PHONG_BUILD_VIEWER=OFF) has no view parser
ViewOptions parseView(const std::vector<std::string>& args) {
  const std::optional<ViewOptions> options = parseViewCommand(args);
  if (!options) throw std::logic_error("help was printed");
  return *options;
}
#endif

std::string usageMessage(const std::vector<std::string>& args) {
  try {
    parseRenderCommand(args);
  } catch (const UsageError& error) {
    return error.what();
  }
  return "(accepted)";
}

#if PHONG_HAVE_VIEWER
TEST(ViewOptions, ParsesEveryOption) {
  const ViewOptions o =
      parseView({"scene.json", "--save-to", "out.json", "--screenshot-to", "a.png", "--width",
                 "640", "--height", "480", "--benchmark-frames", "50", "--no-vsync",
                 "--no-panel-cache", "--window-screenshot-to", "w.png"});
  EXPECT_EQ(o.input, "scene.json");
  EXPECT_EQ(o.save_to, "out.json");
  EXPECT_EQ(o.screenshot_to, "a.png");
  EXPECT_EQ(o.window_screenshot_to, "w.png");
  EXPECT_EQ(o.width, 640);
  EXPECT_EQ(o.height, 480);
  EXPECT_EQ(o.benchmark_frames, 50);
  EXPECT_FALSE(o.vsync);
  EXPECT_FALSE(o.panel_cache);
  EXPECT_TRUE(parseView({}).panel_cache);
  EXPECT_TRUE(parseView({}).vsync);
  EXPECT_EQ(parseView({}).width, 1280);
  EXPECT_EQ(parseView({}).height, 720);
  EXPECT_THROW(parseView({"--bogus"}), UsageError);
  EXPECT_THROW(parseView({"a.json", "b.json"}), UsageError);
  EXPECT_THROW(parseView({"--width", "0"}), UsageError);
  EXPECT_THROW(parseView({"--benchmark-frames"}), UsageError);
}

// --pick takes two numbers wherever it stands: the scene after it is not a third.
TEST(ViewOptions, PickTakesTwoNumbersInAnyOrder) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--pick", "100", "90", "scene.json"},
        std::vector<std::string>{"scene.json", "--pick", "100", "90"}}) {
    const ViewOptions o = parseView(args);
    EXPECT_EQ(o.input, "scene.json");
    ASSERT_TRUE(o.pick);
    EXPECT_EQ((*o.pick)[0], 100);
    EXPECT_EQ((*o.pick)[1], 90);
  }
  EXPECT_THROW(parseView({"--pick", "100"}), UsageError);
  EXPECT_THROW(parseView({"--pick", "100", "1e400"}), UsageError);
}
#endif

TEST(RenderOptions, ParsesEveryOption) {
  const std::optional<RenderJob> job =
      parseRenderCommand({"a.json", "-o", "a.png", "--width", "64", "--height", "48",
                          "--lighting-model", "report-exact", "--verbose"});
  ASSERT_TRUE(job);
  EXPECT_EQ(job->inputs, std::vector<std::string>{"a.json"});
  EXPECT_EQ(job->outputs, std::vector<std::string>{"a.png"});
  EXPECT_EQ(job->width, 64);
  EXPECT_EQ(job->height, 48);
  EXPECT_EQ(job->lighting_model, (LightingModel{Rung::Phong, Code::Report}));
  EXPECT_TRUE(job->verbose);
  const std::optional<RenderJob> many =
      parseRenderCommand({"x/a.json", "b.gltf", "--out-dir", "d"});
  ASSERT_TRUE(many);
  EXPECT_EQ(many->outputs, (std::vector<std::string>{"d/a.png", "d/b.png"}));
  EXPECT_FALSE(many->lighting_model);
}

TEST(RenderOptions, BadUsageSaysWhichOptionAndWhy) {
  EXPECT_EQ(usageMessage({"a.json", "-o", "a.png", "--width", "0"}),
            "--width: must be an integer in [1, 16384], not '0'");
  EXPECT_EQ(usageMessage({"a.json", "-o", "a.png", "--height", "big"}),
            "--height: must be an integer in [1, 16384], not 'big'");
  EXPECT_EQ(usageMessage({"a.json", "-o", "a.png", "--frobnicate"}),
            "unknown option '--frobnicate'");
  EXPECT_EQ(usageMessage({"a.json", "-o"}), "--output needs a value");
  EXPECT_EQ(usageMessage({"a.json", "-o", "a.png", "--lighting-model", "toon"}),
            "--lighting-model must be flat, gouraud, phong (also: corrected), blinn-phong or "
            "report-exact, not 'toon'");
  EXPECT_EQ(usageMessage({"a.json", "-o", "a.png", "--encoding", "gamma"}),
            "--encoding must be linear or srgb, not 'gamma'");
  EXPECT_EQ(usageMessage({}), "no input scene or model");
  EXPECT_EQ(usageMessage({"a.json"}), "give either -o OUT.png (one input) or --out-dir DIR");
  EXPECT_EQ(usageMessage({"a.json", "b.json", "-o", "a.png"}),
            "-o takes one input; use --out-dir DIR for several");
  EXPECT_EQ(usageMessage({"x/a.json", "y/a.json", "--out-dir", "d"}),
            "x/a.json and y/a.json would both write d/a.png");
}

}  // namespace
}  // namespace phong
