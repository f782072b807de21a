// A parent for process_test.py: starts one child through the runner (process/child_process.h)
// and prints what the test needs, one line each.
//
//   child_probe work-loop     a forked child that loops; prints "child PID", then waits
//   child_probe exec-loop     /bin/sh looping, with a `sleep` of its own in its group; likewise
//   child_probe timeout       a looping child under a 0.5 s limit; prints "timed-out PID"
//   child_probe outcomes      exit codes, a signal, capture, progress; prints one line each
//   child_probe phases        phases bounded in CPU time: a child that sleeps 2 s of a 0.5 s
//                             phase then loops in the next; prints its outcome and phase
//   child_probe orphan FOLDER a looping child whose FOLDER the watchdog removes should this
//                             process die first; prints "started", then waits
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstring>
#include <string>

#include "process/child_process.h"
#include "util/error.h"

namespace {

using phong::ChildOutcome;
using phong::ChildSpec;

const char* kindName(ChildOutcome::Kind kind) {
  switch (kind) {
    case ChildOutcome::Kind::Exited:
      return "exited";
    case ChildOutcome::Kind::Signalled:
      return "signalled";
    case ChildOutcome::Kind::TimedOut:
      return "timed-out";
    case ChildOutcome::Kind::OutOfMemory:
      return "out-of-memory";
  }
  return "?";
}

ChildSpec looping(bool exec) {
  ChildSpec spec;
  if (exec) {
    spec.argv = {"/bin/sh", "-c", "sleep 987654 & echo sleeping $!; while :; do :; done"};
  } else {
    spec.work = [](const phong::ChildProgress& progress) {
      progress("looping");
      for (volatile unsigned i = 0;; i = i + 1) {
      }
      return 0;
    };
  }
  return spec;
}

// Waits for the one child; a signal to this process ends it first (phong::Interrupted).
int waitForLoop(bool exec) {
  phong::ChildGroup group("stopped");
  group.start(looping(exec));
  std::printf("started\n");
  std::fflush(stdout);
  const auto [id, outcome] = group.waitAny();
  std::printf("ended %d %s\n", id, kindName(outcome.kind));
  return 0;
}

void printOutcome(const char* name, const ChildOutcome& outcome) {
  std::printf("%s %s exit=%d signal=%d out=[%s] err=[%s] progress=[%s]\n", name,
              kindName(outcome.kind), outcome.exit_code, outcome.signal, outcome.out.c_str(),
              outcome.err.c_str(), outcome.progress.c_str());
}

int outcomes() {
  ChildSpec exits;
  exits.argv = {"/bin/sh", "-c", "echo to-out; echo to-err >&2; exit 7"};
  exits.output = ChildSpec::Output::Capture;
  printOutcome("exec", phong::runChild(exits, "stopped"));

  ChildSpec work;
  work.output = ChildSpec::Output::Capture;
  work.work = [](const phong::ChildProgress& progress) {
    progress("first");
    progress("second");
    std::printf("work-out");
    return 5;
  };
  printOutcome("work", phong::runChild(work, "stopped"));

  ChildSpec crash;
  crash.work = [](const phong::ChildProgress&) {
    std::raise(SIGSEGV);
    return 0;
  };
  printOutcome("crash", phong::runChild(crash, "stopped"));

  ChildSpec memory;
  memory.memory_bytes = std::uint64_t(256) << 20;
  memory.work = [](const phong::ChildProgress&) {
    std::string big(std::size_t(1) << 30, 'x');  // past the 256 MiB limit: std::bad_alloc
    return int(big.size() & 1);
  };
  printOutcome("memory", phong::runChild(memory, "stopped"));

  ChildSpec missing;
  missing.argv = {"/nonexistent/program"};
  printOutcome("missing", phong::runChild(missing, "stopped"));
  return 0;
}

// A phase's CPU bound is not wall-clock time: sleeping 2 s uses none of a 0.5 s phase. The next
// phase, a loop, is killed at its own 0.5 s of CPU time.
int phases() {
  ChildSpec spec;
  spec.phases = {{0.5, 30}, {0.5, 30}};
  spec.work = [](const phong::ChildProgress& progress) {
    progress("sleeping");
    ::sleep(2);
    progress(phong::kNextChildPhase);
    progress("looping");
    for (volatile unsigned i = 0;; i = i + 1) {
    }
    return 0;
  };
  const ChildOutcome outcome = phong::runChild(spec, "stopped");
  std::printf("phases %s phase=%zu over_cpu=%d cpu=%.2f seconds=%.2f progress=[%s]\n",
              kindName(outcome.kind), outcome.phase, int(outcome.over_cpu), outcome.phase_cpu_s,
              outcome.seconds, outcome.progress.c_str());
  return 0;
}

int orphan(const std::string& folder) {
  phong::ChildGroup group("stopped");
  ChildSpec spec = looping(false);
  spec.remove_if_orphaned = folder;
  group.start(spec);
  std::printf("started\n");
  std::fflush(stdout);
  group.waitAny();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  try {
    if (mode == "work-loop") return waitForLoop(false);
    if (mode == "exec-loop") return waitForLoop(true);
    if (mode == "outcomes") return outcomes();
    if (mode == "phases") return phases();
    if (mode == "orphan" && argc > 2) return orphan(argv[2]);
    if (mode == "timeout") {
      ChildSpec spec = looping(true);
      spec.timeout_s = 1.0;
      printOutcome("timeout", phong::runChild(spec, "stopped"));
      return 0;
    }
  } catch (const phong::Error& error) {
    std::printf("error %s\n", error.what());
    std::fflush(stdout);
    return 1;
  }
  std::fprintf(stderr,
               "usage: child_probe work-loop|exec-loop|timeout|outcomes|phases|orphan FOLDER\n");
  return 2;
}
