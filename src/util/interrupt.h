// Ctrl+C, `kill` and a closed terminal (SIGINT, SIGTERM, SIGHUP) asked of a long piece of work:
// while an InterruptWatch lives, those signals are recorded instead of ending the process, so
// that the work can stop where it stands, end its children and remove its temporaries as the
// error unwinds. One watch at a time; nested ones share the first's record. A signal the
// process was started ignoring (`nohup`: SIGHUP) stays ignored.
#pragma once

#include <array>
#include <csignal>
#include <string>

#include "util/error.h"

namespace phong {

class InterruptWatch {
 public:
  InterruptWatch();
  ~InterruptWatch();
  InterruptWatch(const InterruptWatch&) = delete;
  InterruptWatch& operator=(const InterruptWatch&) = delete;

  // The signal that arrived (SIGINT, SIGTERM or SIGHUP), 0 while none has.
  static int signal();
  // A descriptor that becomes readable when one arrives, for poll() beside a child's pipes.
  static int readableOnSignal();
  // Empties it (a signal that was not one of the three, or already dealt with).
  static void drainWakeUps();

 private:
  bool outermost_ = false;
  std::array<struct sigaction, 3> previous_{};
};

// In a child forked while a watch lives, before its own work: the signals end it again, as they
// would any process, and its watches start afresh. Async-signal-safe.
void forgetInterruptWatchInChild();

// "Ctrl+C", "SIGTERM", "SIGHUP": the signal as the user gave it.
std::string interruptName(int signal);

// The work was stopped by a signal: "interrupted (Ctrl+C): nothing was graded". Exit 1, as every
// stopped command.
class Interrupted : public Error {
 public:
  Interrupted(int signal, const std::string& consequence)
      : Error("", "interrupted (" + interruptName(signal) + "): " + consequence), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

}  // namespace phong
