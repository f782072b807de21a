// `phong-demo compare EXPECTED.png ACTUAL.png`: which pixels changed and by how much.
#include <iostream>

#include "app/cli.h"
#include "assets/image_diff.h"
#include "util/error.h"

namespace phong {
namespace {

const char kCompareHelp[] =
    "usage: phong-demo compare EXPECTED.png ACTUAL.png [options]\n"
    "\n"
    "Prints the largest channel difference, how many pixels differ by more than the tolerance,\n"
    "RMSE, PSNR and the bounding box of the changed region.\n"
    "\n"
    "options:\n"
    "  --tolerance T         per channel, out of 255 (default 3)\n"
    "  --max-bad-percent P   share of pixels allowed over the tolerance (default 0.1)\n"
    "  --diff DIFF.png       write a heat map of the difference over a dimmed EXPECTED\n"
    "  --json                print the figures as JSON\n"
    "\n"
    "exit codes: 0 within the thresholds, 1 the images differ (sizes included), 2 a file cannot\n"
    "be read or is not a PNG, DIFF.png cannot be written, or bad usage\n";

}  // namespace

int runCompare(ArgumentList& args) {
  std::vector<std::string> files;
  int tolerance = 3;
  double max_bad_percent = 0.1;
  std::string diff_path;
  bool json = false;
  while (!args.done()) {
    const std::string arg = args.take();
    if (arg == "-h" || arg == "--help") {
      std::cout << kCompareHelp;
      return kExitOk;
    } else if (arg == "--tolerance") {
      tolerance = args.intValue(arg, 0, 255);
    } else if (arg == "--max-bad-percent") {
      max_bad_percent = args.numberValue(arg, 0.0, 100.0);
    } else if (arg == "--diff") {
      diff_path = args.value(arg);
    } else if (arg == "--json") {
      json = true;
    } else if (!arg.empty() && arg[0] == '-') {
      args.fail("unknown option '" + arg + "'");
    } else {
      files.push_back(arg);
    }
  }
  if (files.size() != 2) args.fail("needs EXPECTED.png and ACTUAL.png");

  ImageRGBA8 expected, actual;
  try {
    expected = readPng(files[0]);
    actual = readPng(files[1]);
  } catch (const Error& error) {
    // An unreadable input is exit 2, not "different" (1): the comparison never happened.
    std::cerr << "phong-demo: error: " << error.what() << "\n";
    return kExitUsage;
  }
  const ImageDiff diff = compareImages(expected, actual, tolerance);
  if (!diff_path.empty()) {
    try {
      writePngAtomic(diffHeatMap(expected, actual, tolerance), diff_path);
    } catch (const Error& error) {
      // Exit 1 must keep meaning "the images differ": a script acts on it.
      std::cerr << "phong-demo: error: " << error.what() << "\n";
      return kExitUsage;
    }
  }
  if (json) {
    std::cout << formatDiffJson(diff, tolerance, max_bad_percent);
  } else {
    if (!diff.same_size) {
      std::cout << "sizes differ: " << files[0] << " is " << expected.width << "x"
                << expected.height << ", " << files[1] << " is " << actual.width << "x"
                << actual.height << "\n";
    } else {
      std::cout << formatDiffText(diff, tolerance);
    }
    std::cout << (diff.passes(max_bad_percent) ? "same" : "DIFFERENT") << " (at most "
              << max_bad_percent << "% of pixels may differ by more than " << tolerance << ")\n";
  }
  return diff.passes(max_bad_percent) ? kExitOk : kExitFailure;
}

}  // namespace phong
