// Watches the shaders/ folder with inotify for saved shader files and says when to reload.
// The folder, not the files: editors save by writing a new file and renaming it over the old
// one, which a watch on the old file's inode never sees. Polled without blocking once a frame;
// a burst of events (temp file, write, rename) becomes one reload after a quiet time.
#pragma once

#include <chrono>
#include <string>

namespace phong {

class ShaderWatch {
 public:
  using Clock = std::chrono::steady_clock;

  // Starts watching; when inotify is unavailable, active() is false and error() says why.
  explicit ShaderWatch(std::string folder,
                       std::chrono::milliseconds debounce = std::chrono::milliseconds(100));
  ~ShaderWatch();
  ShaderWatch(const ShaderWatch&) = delete;
  ShaderWatch& operator=(const ShaderWatch&) = delete;

  // Drains pending events. True once per burst, when a shader file (.vert, .frag, .glsl; not
  // hidden editor files) changed and nothing happened for the debounce time since.
  bool poll(Clock::time_point now = Clock::now());

  bool active() const { return fd_ >= 0; }
  const std::string& error() const { return error_; }
  const std::string& folder() const { return folder_; }

 private:
  void addWatch(Clock::time_point now);
  void drain(Clock::time_point now);

  std::string folder_;
  std::chrono::milliseconds debounce_;
  int fd_ = -1;
  int watch_ = -1;  // -1 when the folder went away; re-added once a second
  bool pending_ = false;
  Clock::time_point last_change_{};
  Clock::time_point last_attempt_{};
  std::string error_;
};

// True for names of files a shader reload should follow: "phong.frag", not ".phong.frag.swp",
// "phong.frag~" or "4913".
bool isShaderFileName(const std::string& name);

}  // namespace phong
