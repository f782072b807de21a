#include "util/interrupt.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>

namespace phong {
namespace {

constexpr std::array<int, 3> kSignals = {SIGINT, SIGTERM, SIGHUP};

std::atomic<int> arrived{0};
// The dispositions the outermost watch replaced: restored when it ends, and in a child.
std::array<struct sigaction, 3> saved{};
std::atomic<int> watches{0};
// The self-pipe: the handler writes a byte, poll() sees it (a signal between a check and a
// poll() would otherwise be missed).
int wake_pipe[2] = {-1, -1};

extern "C" void onInterrupt(int signal) {
  arrived = signal;
  const int saved = errno;
  if (wake_pipe[1] >= 0) {
    const char byte = 1;
    [[maybe_unused]] const ssize_t n = ::write(wake_pipe[1], &byte, 1);
  }
  errno = saved;
}

}  // namespace

InterruptWatch::InterruptWatch() {
  if (watches++ > 0) return;  // nested: the outer watch's handlers stay
  outermost_ = true;
  arrived = 0;
  if (wake_pipe[0] < 0 && ::pipe2(wake_pipe, O_CLOEXEC | O_NONBLOCK) != 0) {
    wake_pipe[0] = wake_pipe[1] = -1;  // poll() then wakes on its own timeout only
  }
  char drained[64];
  while (wake_pipe[0] >= 0 && ::read(wake_pipe[0], drained, sizeof drained) > 0) {
  }
  struct sigaction action = {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  for (std::size_t i = 0; i < kSignals.size(); ++i) {
    ::sigaction(kSignals[i], nullptr, &previous_[i]);
    if (previous_[i].sa_handler == SIG_IGN) continue;  // nohup's SIGHUP: still ignored
    ::sigaction(kSignals[i], &action, nullptr);
  }
  saved = previous_;
}

InterruptWatch::~InterruptWatch() {
  --watches;
  if (!outermost_) return;
  for (std::size_t i = 0; i < kSignals.size(); ++i) {
    ::sigaction(kSignals[i], &previous_[i], nullptr);
  }
}

int InterruptWatch::signal() { return arrived; }

int InterruptWatch::readableOnSignal() { return wake_pipe[0]; }

void InterruptWatch::drainWakeUps() {
  char drained[64];
  while (wake_pipe[0] >= 0 && ::read(wake_pipe[0], drained, sizeof drained) > 0) {
  }
}

void forgetInterruptWatchInChild() {
  if (watches > 0) {
    for (std::size_t i = 0; i < kSignals.size(); ++i) ::sigaction(kSignals[i], &saved[i], nullptr);
  }
  if (wake_pipe[0] >= 0) ::close(wake_pipe[0]);
  if (wake_pipe[1] >= 0) ::close(wake_pipe[1]);
  wake_pipe[0] = wake_pipe[1] = -1;
  watches = 0;
  arrived = 0;
}

std::string interruptName(int signal) {
  return signal == SIGINT    ? "Ctrl+C"
         : signal == SIGTERM ? "SIGTERM"
         : signal == SIGHUP  ? "SIGHUP"
                             : "a signal";
}

}  // namespace phong
