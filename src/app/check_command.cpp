// `phong-demo check LESSON.json`: measures every claim of a lesson's steps on the frames render
// would write (headless/lesson_claims.h) and says, claim by claim, what was measured.
#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>

#include "app/command_line.h"
#include "app/commands.h"
#include "app/scene_options.h"
#include "headless/headless_renderer.h"
#include "headless/lesson_claims.h"
#include "scene/lesson.h"
#include "scene/scene_json.h"
#include "slide/lesson_slides.h"
#include "util/error.h"
#include "util/files.h"

namespace phong {
namespace {

const char kUsage[] = "usage: phong-demo check LESSON.json [options]";
const char kDescription[] =
    "Checks what a lesson's captions claim (each step's \"claims\", docs/lessons.md) on the\n"
    "frames 'render' would write: the model's brightest channel, which tile is brighter, a\n"
    "map's range over a region (the CPU reference at every pixel), where two tiles differ.\n"
    "Prints one line per claim with what was measured; exit 1 when any does not hold.";

}  // namespace

int runCheckCommand(const std::vector<std::string>& args) {
  std::vector<std::string> inputs;
  CLI::App app;
  setUpCommand(app, kUsage, kDescription);
  app.add_option("input", inputs, "a lesson file")->type_name("LESSON.json");
  SceneOptions scene;
  addSceneOptions(app, scene);
  bool captions = false;
  app.add_flag("--captions", captions,
               "measure the slides as render --captions lays them out (a grid above the "
               "caption's band), as the viewer shows them");
  bool code = false;
  app.add_flag("--code", code,
               "measure the slides as render --code lays them out (the frame "
               "beside the step's code)");
  if (!parseCommandLine(app, "check", args)) return kExitOk;
  finishSceneOptions(scene, "check");
  if (inputs.size() != 1) throw UsageError("check", "needs one lesson file");
  const std::string& input = inputs.front();
  if (!isLessonFile(input)) {
    checkReadable(input, kMaxSceneFileBytes, "lesson files");
    throw Error(input, "is not a lesson (its top level has no \"steps\"): check takes a lesson");
  }
  RenderJob job;
  scene.copyInto(job);
  job.inputs = {input};
  job.captions = captions;
  job.code = code;
  const Lesson lesson = loadLesson(input);
  std::map<std::string, ModelData> models;
  std::vector<Slide> slides = loadLessonSlides(lesson, models, job.load);
  HeadlessRenderer renderer(1, 1, job.headless);
  for (auto& [path, model] : models) renderer.adoptModel(path, std::move(model));
  const std::vector<ClaimResult> results =
      checkLessonClaims(renderer, lesson, std::move(slides), job);
  int failed = 0, claims = 0, warnings = 0, last_step = -1;
  std::vector<bool> claimed(lesson.steps.size(), false);
  for (const ClaimResult& result : results) {
    if (result.step != last_step) {
      std::printf("step %d: %s\n", result.step + 1,
                  lesson.steps[std::size_t(result.step)].title.c_str());
      last_step = result.step;
    }
    const bool claim = result.verdict == ClaimResult::Verdict::Claim;
    const char* verdict = !claim
                              ? (result.verdict == ClaimResult::Verdict::Warns ? "warns" : "shows")
                          : result.holds ? "holds"
                                         : "FAILS";
    std::printf("  %s  %s\n", verdict, result.sentence.c_str());
    if (claim) {
      claimed[std::size_t(result.step)] = true;
      ++claims;
      if (!result.holds) ++failed;
    }
    if (result.verdict == ClaimResult::Verdict::Warns) ++warnings;
  }
  const int steps = int(std::count(claimed.begin(), claimed.end(), true));
  const int without = int(lesson.steps.size()) - steps;
  const auto count = [](int n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
  };
  const int held = claims - failed;
  std::printf(
      "%s: %d of %s %s, on %s%s%s\n", input.c_str(), held, count(claims, "claim", "claims").c_str(),
      held == 1 ? "holds" : "hold", count(steps, "step", "steps").c_str(),
      without > 0 ? (" (" + count(without, "step claims", "steps claim") + " nothing)").c_str()
                  : "",
      warnings > 0 ? ("; " + count(warnings, "warning", "warnings")).c_str() : "");
  return failed == 0 ? kExitOk : kExitFailure;
}

}  // namespace phong
