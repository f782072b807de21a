#include "util/interrupt.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>

namespace phong {
namespace {

constexpr std::array<int, 3> kSignals = {SIGINT, SIGTERM, SIGHUP};

std::atomic<int> arrived{0};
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
    ::sigaction(kSignals[i], &action, &previous_[i]);
  }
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

void forgetInterruptWatchInChild() {
  struct sigaction action = {};
  action.sa_handler = SIG_DFL;
  sigemptyset(&action.sa_mask);
  for (const int signal : kSignals) ::sigaction(signal, &action, nullptr);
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
