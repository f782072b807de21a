#include "viewer/shader_trial.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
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

// The scene as a file the trial can read: the mesh by its absolute path.
std::string writeTrialScene(const Scene& scene) {
  Scene trial = scene;
  std::error_code ec;
  trial.mesh = fs::absolute(scene.mesh_path, ec).string();
  const std::string text = sceneToJson(trial);
  const std::string path =
      (fs::temp_directory_path() / ("phong-trial-" + std::to_string(::getpid()) + ".json"))
          .string();
  writeFileAtomic(path, std::vector<std::uint8_t>(text.begin(), text.end()));
  return path;
}

// The trial's scene file, removed however the trial ends.
struct TrialScene {
  std::string path;
  TrialScene() = default;
  TrialScene(const TrialScene&) = delete;
  TrialScene& operator=(const TrialScene&) = delete;
  ~TrialScene() {
    std::error_code ec;
    if (!path.empty()) fs::remove(path, ec);
  }
};

}  // namespace

std::string trialShader(const Scene& scene, const std::string& fragment_path, int width, int height,
                        double timeout_s) {
  const std::string self = executablePath();
  if (self.empty()) return "";  // nowhere to try it: the viewer builds it as before
  TrialScene trial_scene;
  try {
    trial_scene.path = writeTrialScene(scene);
  } catch (const Error&) {
    return "";
  }
  const std::string& scene_path = trial_scene.path;
  ChildSpec spec;
  const std::string size[] = {std::to_string(std::max(width, 1)),
                              std::to_string(std::max(height, 1))};
  spec.argv = {self, "render", scene_path, "--shader", fragment_path, "-o", "/dev/null"};
  spec.argv.insert(spec.argv.end(), {"--width", size[0], "--height", size[1]});
  spec.output = ChildSpec::Output::Discard;
  spec.timeout_s = timeout_s;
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
