#include "viewer/shader_watch.h"

#include <sys/inotify.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace phong {
namespace {

bool endsWith(const std::string& text, const char* suffix) {
  const std::size_t n = std::strlen(suffix);
  return text.size() >= n && text.compare(text.size() - n, n, suffix) == 0;
}

constexpr std::uint32_t kChangeMask = IN_CLOSE_WRITE | IN_MOVED_TO | IN_CREATE;
constexpr std::uint32_t kGoneMask = IN_DELETE_SELF | IN_MOVE_SELF;  // then IN_IGNORED comes

}  // namespace

bool isShaderFileName(const std::string& name) {
  if (name.empty() || name[0] == '.') return false;
  return endsWith(name, ".vert") || endsWith(name, ".frag") || endsWith(name, ".glsl");
}

ShaderWatch::ShaderWatch(std::string folder, std::chrono::milliseconds debounce)
    : folder_(std::move(folder)), debounce_(debounce) {
  fd_ = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (fd_ < 0) {
    error_ = std::string("inotify: ") + std::strerror(errno) + " (shaders are not watched)";
    return;
  }
  addWatch(Clock::now());
}

ShaderWatch::~ShaderWatch() {
  if (fd_ >= 0) close(fd_);
}

void ShaderWatch::addWatch(Clock::time_point now) {
  last_attempt_ = now;
  watch_ = inotify_add_watch(fd_, folder_.c_str(), kChangeMask | kGoneMask);
  if (watch_ < 0) {
    error_ = folder_ + ": cannot watch (" + std::strerror(errno) + ")";
  } else {
    error_.clear();
  }
}

void ShaderWatch::drain(Clock::time_point now) {
  // inotify hands out whole events; a buffer aligned for inotify_event holds many.
  alignas(inotify_event) char buffer[8192];
  for (;;) {
    const ssize_t length = read(fd_, buffer, sizeof buffer);
    if (length <= 0) return;  // EAGAIN: nothing more for now
    for (ssize_t offset = 0; offset < length;) {
      const auto* event = reinterpret_cast<const inotify_event*>(buffer + offset);
      offset += ssize_t(sizeof(inotify_event) + event->len);
      if (event->mask & IN_Q_OVERFLOW) {
        // Events were dropped: something changed, no telling what.
        pending_ = true;
        last_change_ = now;
        continue;
      }
      if (event->wd != watch_) continue;
      if (event->mask & (kGoneMask | IN_IGNORED)) {
        // The folder was deleted or moved (a checkout that replaces it): watch it again when it
        // is back, and reload then, since every file may have changed.
        watch_ = -1;
        continue;
      }
      if ((event->mask & kChangeMask) && event->len > 0 && isShaderFileName(event->name)) {
        pending_ = true;
        last_change_ = now;
      }
    }
  }
}

bool ShaderWatch::poll(Clock::time_point now) {
  if (fd_ < 0) return false;
  if (watch_ < 0 && now - last_attempt_ >= std::chrono::seconds(1)) {
    addWatch(now);
    if (watch_ >= 0) {
      pending_ = true;
      last_change_ = now;
    }
  }
  drain(now);
  if (pending_ && now - last_change_ >= debounce_) {
    pending_ = false;
    return true;
  }
  return false;
}

}  // namespace phong
