// `phong-demo compare EXPECTED.png ACTUAL.png`: which pixels changed and by how much.
#include <iostream>

#include "app/command_line.h"
#include "app/commands.h"
#include "image/image.h"
#include "image/image_diff.h"
#include "util/error.h"
#include "util/files.h"

namespace phong {
namespace {

const char kUsage[] = "usage: phong-demo compare EXPECTED.png ACTUAL.png [options]";
const char kDescription[] =
    "Prints the largest channel difference, how many pixels differ by more than the tolerance,\n"
    "RMSE, PSNR and the bounding box of the changed region.\n"
    "\n"
    "exit codes: 0 within the thresholds, 1 the images differ (sizes included), 2 a file cannot\n"
    "be read or is not a PNG, DIFF.png cannot be written or is one of the inputs, or bad usage";

// An unreadable input, or a diff that cannot be written, is exit 2, not "different" (1): the
// comparison never happened, and a script acts on 1.
int failUnread(const Error& error) {
  std::cerr << "phong-demo: error: " << error.what() << "\n";
  return kExitUsage;
}

}  // namespace

int runCompareCommand(const std::vector<std::string>& args) {
  std::vector<std::string> files;
  int tolerance = 3;
  double max_bad_percent = 0.1;
  std::string diff_path;
  bool json = false;
  CLI::App app;
  setUpCommand(app, kUsage, kDescription);
  app.add_option("files", files, "EXPECTED.png ACTUAL.png")->type_name("PNG");
  app.add_option("--tolerance", tolerance, "per channel, out of 255 (default 3)")
      ->check(integerIn(0, 255))
      ->type_name("T");
  app.add_option("--max-bad-percent", max_bad_percent,
                 "share of pixels allowed over the tolerance (default 0.1)")
      ->check(numberIn(0.0, 100.0))
      ->type_name("P");
  int edge_gradient = 0;
  app.add_option("--edges", edge_gradient,
                 "the fuzzy comparison: pixels on an edge of either image (a Sobel gradient of "
                 "G/255 or more, and their neighbours) are judged apart, against "
                 "--max-edge-percent (default 0: every pixel alike)")
      ->check(integerIn(0, 255))
      ->type_name("G");
  double max_edge_percent = 100.0;
  app.add_option("--max-edge-percent", max_edge_percent,
                 "with --edges: share of all pixels that may be edge pixels over the tolerance "
                 "(default 100)")
      ->check(numberIn(0.0, 100.0))
      ->type_name("P");
  app.add_option("--diff", diff_path,
                 "write a heat map of the difference over a dimmed EXPECTED (with --edges, the "
                 "edges blue)")
      ->type_name("DIFF.png");
  app.add_flag("--json", json, "print the figures as JSON");
  if (!parseCommandLine(app, "compare", args)) return kExitOk;
  if (files.size() != 2) throw UsageError("compare", "needs EXPECTED.png and ACTUAL.png");

  ImageRGBA8 expected, actual;
  try {
    if (!diff_path.empty()) refuseOverwritingInputs(diff_path, files);
    expected = readPng(files[0]);
    actual = readPng(files[1]);
  } catch (const Error& error) {
    return failUnread(error);
  }
  const ImageDiff diff = compareImages(expected, actual, tolerance, edge_gradient);
  const bool passes = diff.passes(max_bad_percent, max_edge_percent);
  if (!diff_path.empty()) {
    try {
      writePngAtomic(toleranceHeatMap(expected, actual, tolerance, edge_gradient), diff_path);
    } catch (const Error& error) {
      return failUnread(error);
    }
  }
  if (json) {
    std::cout << formatDiffJson(diff, tolerance, max_bad_percent, max_edge_percent);
  } else {
    if (!diff.same_size) {
      std::cout << "sizes differ: " << files[0] << " is " << expected.width << "x"
                << expected.height << ", " << files[1] << " is " << actual.width << "x"
                << actual.height << "\n";
    } else {
      std::cout << formatDiffText(diff, tolerance);
    }
    const char* verdict = passes            ? (diff.max_channel_diff == 0 ? "identical" : "same")
                          : !diff.same_size ? "DIFFERENT (sizes)"
                          : diff.rgb_same   ? "DIFFERENT (alpha only)"
                                            : "DIFFERENT";
    std::cout << verdict << " (at most " << max_bad_percent << "% of pixels"
              << (diff.fuzzy ? " off the edges" : "") << " may differ by more than " << tolerance;
    if (diff.fuzzy) std::cout << ", and " << max_edge_percent << "% on them";
    std::cout << ")\n";
  }
  return passes ? kExitOk : kExitFailure;
}

}  // namespace phong
