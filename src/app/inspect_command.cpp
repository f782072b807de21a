// `phong-demo inspect INPUT --pixel X Y`: every vector and factor of the equations at one pixel
// (headless/inspect.h).
#include <iostream>

#include "app/command_line.h"
#include "app/commands.h"
#include "app/scene_options.h"
#include "headless/inspect.h"
#include "scene/scene_json.h"

namespace phong {
namespace {

const char kUsage[] = "usage: phong-demo inspect INPUT --pixel X Y [--step N] [options]";
const char kDescription[] =
    "Explains one pixel: renders INPUT (a scene file, a model, or a lesson's step N) as 'render'\n"
    "does, finds the surface point under pixel (X, Y), counted from the image's top-left corner\n"
    "as image viewers count, and prints P, N, V, each light's L, d, f_att, s, N·L, R, R·V and\n"
    "terms, the sum, the 8-bit value the CPU reference gives and the GPU's pixel\n"
    "(docs/inspector.md). A pixel on the background prints that it is; a pixel outside the image,\n"
    "or a lesson without --step, is bad usage.";

}  // namespace

std::optional<InspectJob> parseInspectCommand(const std::vector<std::string>& args, bool* json) {
  InspectJob job;
  std::vector<std::string> inputs;
  std::vector<int> pixel;
  CLI::App app;
  setUpCommand(app, kUsage, kDescription);
  app.add_option("input", inputs, "a scene file or a model")->type_name("INPUT");
  app.add_option("--pixel", pixel, "the pixel, from the image's top-left corner")
      ->expected(2)
      ->allow_extra_args(false)  // "--pick 100 100 scene.json": the scene is not a third value
      ->check(integerIn(0, kMaxRenderEdge))
      ->type_name("X Y");
  app.add_flag("--json", *json, "print one JSON object (docs/inspector.md lists its fields)");
  app.add_option("--step", job.step, "INPUT is a lesson: inspect its step N (from 1) as its slide")
      ->check(integerIn(1, 1000))
      ->type_name("N");
  app.add_flag("--captions", job.captions,
               "with --step: the step laid out as its captioned slide (render --captions, and "
               "the viewer, leave the caption's band under a grid)");
  app.add_flag("--code", job.code,
               "with --step: the step laid out beside its code, as render --code draws it");
  std::string show;
  app.add_option("--show", show, "also the value and colour of this false-colour map there")
      ->type_name("MAP");
  SceneOptions scene;
  addSceneOptions(app, scene);
  if (!parseCommandLine(app, "inspect", args)) return std::nullopt;
  if (!show.empty()) {
    try {
      job.map = parseMapSpec(show);
    } catch (const Error& error) {
      throw UsageError("inspect", error.what());
    }
  }
  finishSceneOptions(scene, "inspect");
  if (inputs.size() != 1) throw UsageError("inspect", "needs one scene or model");
  if (pixel.size() != 2) throw UsageError("inspect", "needs --pixel X Y");
  job.input = inputs.front();
  job.x = pixel[0];
  job.y = pixel[1];
  scene.copyInto(job);
  return job;
}

int runInspectCommand(const std::vector<std::string>& args) {
  bool json = false;
  const std::optional<InspectJob> job = parseInspectCommand(args, &json);
  if (!job) return kExitOk;
  PixelReport report;
  try {
    report = inspectPixel(*job);
  } catch (const InspectBadUsage& error) {
    throw UsageError("inspect", error.what());
  }
  std::cout << (json ? formatPixelReportJson(report) : formatPixelReport(report));
  return kExitOk;
}

}  // namespace phong
