#include "viewer/shader_trial.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "scene/scene_json.h"
#include "util/error.h"
#include "util/files.h"

extern char** environ;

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

}  // namespace

std::string trialShader(const Scene& scene, const std::string& fragment_path, int width, int height,
                        double timeout_s) {
  std::error_code ec;
  const std::string self = fs::read_symlink("/proc/self/exe", ec).string();
  if (ec) return "";  // nowhere to try it: the viewer builds it as before
  std::string scene_path;
  try {
    scene_path = writeTrialScene(scene);
  } catch (const Error&) {
    return "";
  }
  std::vector<std::string> args = {self,
                                   "render",
                                   scene_path,
                                   "--shader",
                                   fragment_path,
                                   "-o",
                                   "/dev/null",
                                   "--width",
                                   std::to_string(std::max(width, 1)),
                                   "--height",
                                   std::to_string(std::max(height, 1))};
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t child = -1;
  const int failed = posix_spawn(&child, self.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  std::string verdict;
  if (failed == 0) {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    int status = 0;
    while (true) {
      const pid_t done = ::waitpid(child, &status, WNOHANG);
      if (done == child) {
        if (WIFSIGNALED(status)) {
          verdict = "crashed the driver (signal " + std::to_string(WTERMSIG(status)) +
                    ") drawing one " + std::to_string(width) + "x" + std::to_string(height) +
                    " frame in a trial process";
        }
        break;
      }
      if (done < 0 && errno != EINTR) break;
      if (std::chrono::steady_clock::now() >= deadline) {
        ::kill(child, SIGKILL);
        while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
        }
        char text[160];
        std::snprintf(text, sizeof text,
                      "timed out after %g s drawing one %dx%d frame in a trial process (a loop "
                      "that never ends?)",
                      timeout_s, width, height);
        verdict = text;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  fs::remove(scene_path, ec);
  return verdict;
}

}  // namespace phong
