// The one way this program runs a child process: a student's grading in a sandbox, the class
// run's `grade FILE` of each student, the viewer's trial of an edited shader. Each child:
//
// - is bounded in time (killed at its limit) and in memory (RLIMIT_AS), and makes no core file;
// - is the leader of a process group of its own, and the whole group is killed when it ends,
//   times out, or is given up, so that nothing it started is left;
// - dies with its parent, however the parent ends: PR_SET_PDEATHSIG kills it when the parent is
//   killed (kill -9 included) or crashes, and while a ChildGroup waits, Ctrl+C, SIGTERM and
//   SIGHUP kill every child before the parent unwinds (util/interrupt.h);
// - has its output inherited, captured or discarded.
//
// fork, exec and posix_spawn appear nowhere else in src/ (tests/tree/layering_test.py).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace phong {

class InterruptWatch;

// Called in a work child to say where it is: one short line ("case spot_only"), or
// kNextChildPhase to start the next of its phases (ChildSpec::phases).
using ChildProgress = std::function<void(const std::string&)>;
inline constexpr char kNextChildPhase[] = "\x1enext phase";

// One phase of a work child's time. CPU time is every thread's, as the kernel counts it: the
// same however loaded the machine, where wall-clock time stretches with the load. Wall-clock
// time is the bound still where the work waits on something else (a GPU driver's draw).
struct ChildPhase {
  double cpu_s = 0;   // 0: no bound
  double wall_s = 0;  // 0: no bound
};

struct ChildSpec {
  // A program: argv[0] is its path (executablePath() for this program itself). Or, when argv is
  // empty, `work`: a part of this process run in a forked child with no exec. That fork must
  // happen before the process has started threads or made a GL context. `work` returns the
  // child's exit code; a std::bad_alloc escaping it ends the child as OutOfMemory.
  std::vector<std::string> argv;
  std::function<int(const ChildProgress&)> work;
  enum class Output { Inherit, Capture, Discard };
  Output output = Output::Inherit;  // stdout and stderr alike
  double timeout_s = 0;             // wall-clock seconds, the whole child; 0: no limit
  // A work child's phases, in order: the first runs from its start, each kNextChildPhase starts
  // the next (a child past its last phase has no bound but timeout_s). Past a phase's bound the
  // child is killed (ChildOutcome::TimedOut, with the phase).
  std::vector<ChildPhase> phases;
  // A folder the child works in that the parent removes after it: where the parent dies first
  // (kill -9 included), the watchdog removes it once the child is dead. "" : none.
  std::string remove_if_orphaned;
  // RLIMIT_AS; 0: none. Not set in an AddressSanitizer build, whose shadow memory no such limit
  // holds.
  std::uint64_t memory_bytes = 0;
};

struct ChildOutcome {
  enum class Kind { Exited, Signalled, TimedOut, OutOfMemory };
  Kind kind = Kind::Exited;
  int exit_code = 0;     // Exited: its exit status
  int signal = 0;        // Signalled: the signal that ended it
  std::string out, err;  // Output::Capture: what it wrote
  std::string progress;  // a work child: the last line it reported ("" when none)
  double seconds = 0;    // how long it ran
  // A work child with phases: the phase it was in when it ended (0 first), the CPU seconds it
  // used in that phase, and whether it was killed for that phase's CPU bound (else, TimedOut,
  // for wall-clock time).
  std::size_t phase = 0;
  double phase_cpu_s = 0;
  bool over_cpu = false;
};

// The children this process waits for. Destroying the group (an error unwinding, a return)
// kills and reaps every child still running.
class ChildGroup {
 public:
  // `on_interrupt` completes the message of a Ctrl+C while waiting: "nothing was graded".
  explicit ChildGroup(std::string on_interrupt);
  ~ChildGroup();
  ChildGroup(const ChildGroup&) = delete;
  ChildGroup& operator=(const ChildGroup&) = delete;

  // Starts a child; returns its id (0, 1, 2, ... in the order started). Throws phong::Error when
  // no child can be made.
  int start(const ChildSpec& spec);
  std::size_t running() const;
  // Waits until one running child ends (or is killed at its time limit) and says which and how.
  // A SIGINT, SIGTERM or SIGHUP meanwhile kills every child and throws phong::Interrupted.
  std::pair<int, ChildOutcome> waitAny();

 private:
  struct Child;
  std::string on_interrupt_;
  std::vector<std::unique_ptr<Child>> children_;
  int next_id_ = 0;
  std::unique_ptr<InterruptWatch> watch_;  // while the group lives
};

// One child, started and waited for.
ChildOutcome runChild(const ChildSpec& spec, const std::string& on_interrupt);

// "SIGSEGV", "SIGKILL", ...: a signal's name as the manual pages give it.
std::string signalName(int signal);

}  // namespace phong
