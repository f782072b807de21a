#include "viewer/shader_trial.h"

#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "process/child_process.h"
#include "scene/scene_json.h"
#include "util/error.h"
#include "util/files.h"
#include "util/interrupt.h"
#include "util/paths.h"

namespace phong {
namespace {

namespace fs = std::filesystem;

// The trial's scene, as a file in a folder of its own (mkdtemp: a name no one can take or
// predict), removed however the trial ends: by this process, or by the trial's watchdog where
// this process is killed first.
struct TrialScene {
  std::string folder, path;
  explicit TrialScene(const Scene& scene) {
    std::error_code ec;
    std::string pattern = (fs::temp_directory_path(ec) / "phong-trial-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw Error(pattern, "cannot make a folder");
    folder = pattern;
    Scene trial = scene;
    trial.mesh = fs::absolute(scene.mesh_path, ec).string();  // read from anywhere
    const std::string text = sceneToJson(trial);
    path = folder + "/scene.json";
    try {
      writeFileAtomic(path, std::vector<std::uint8_t>(text.begin(), text.end()));
    } catch (const Error&) {
      fs::remove_all(folder, ec);
      throw;
    }
  }
  TrialScene(const TrialScene&) = delete;
  TrialScene& operator=(const TrialScene&) = delete;
  ~TrialScene() {
    std::error_code ec;
    fs::remove_all(folder, ec);
  }
};

}  // namespace

std::string trialShader(const Scene& scene, const std::string& fragment_path, int width, int height,
                        double timeout_s) {
  const std::string self = executablePath();
  if (self.empty()) return "";  // nowhere to try it: the viewer builds it as before
  std::unique_ptr<TrialScene> trial_scene;
  try {
    trial_scene = std::make_unique<TrialScene>(scene);
  } catch (const Error&) {
    return "";  // nowhere to write it: the viewer builds it as before
  }
  const std::string& scene_path = trial_scene->path;
  ChildSpec spec;
  const std::string size[] = {std::to_string(std::max(width, 1)),
                              std::to_string(std::max(height, 1))};
  spec.argv = {self, "render", scene_path, "--shader", fragment_path, "-o", "/dev/null"};
  spec.argv.insert(spec.argv.end(), {"--width", size[0], "--height", size[1]});
  spec.output = ChildSpec::Output::Discard;
  spec.timeout_s = timeout_s;
  spec.remove_if_orphaned = trial_scene->folder;
  std::string verdict;
  try {
    const ChildOutcome trial = runChild(spec, "the edited shader was not taken");
    char frame[80];
    std::snprintf(frame, sizeof frame, "drawing one %dx%d frame in a trial process", width, height);
    if (trial.kind == ChildOutcome::Kind::Signalled) {
      verdict = "crashed the driver (" + signalName(trial.signal) + ") " + frame;
    } else if (trial.kind == ChildOutcome::Kind::TimedOut) {
      char limit[40];
      std::snprintf(limit, sizeof limit, "%g s", timeout_s);
      verdict =
          std::string("timed out after ") + limit + " " + frame + " (a loop that never ends?)";
    }
  } catch (const Interrupted&) {
    throw;  // Ctrl+C while the trial ran: the viewer stops, the trial with it
  } catch (const Error&) {
    // No child could be made: the viewer builds the shader as before.
  }
  return verdict;
}

}  // namespace phong
