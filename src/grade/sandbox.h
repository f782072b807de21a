// A student's grading run in a child process of its own (process/child_process.h, forked with
// no exec), bounded in time and memory: a shader that never ends, crashes the driver or exhausts
// memory takes the child with it, never the grader (llvmpipe has no watchdog: a shader that
// loops hangs the process that draws it). The child reports where it is, so that a timeout can
// say in which case it happened; Ctrl+C, SIGTERM or the grader's death end it too.
//
// Its time is counted in two phases: the drawing of the student's cases (--timeout), then the
// diagnosis (--diagnosis-timeout). Each is CPU time, every thread's, so that a loaded machine
// (--jobs 8 on 2 cores) does not shorten what a student's shader may use; and each is bounded
// by kWallPerCpuSecond times as much wall-clock time, where a driver draws on a GPU and the
// process only waits.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "process/child_process.h"

namespace phong {

constexpr double kWallPerCpuSecond = 10;

struct SandboxLimits {
  double timeout_s = 20.0;            // CPU seconds drawing the student's cases may use
  double diagnosis_timeout_s = 60.0;  // CPU seconds the diagnosis after them may use
  std::uint64_t memory_bytes = std::uint64_t(4) << 30;  // the child's address space (RLIMIT_AS)
};

// How many threads llvmpipe draws one grading with, `jobs` at once: LP_NUM_THREADS where it is
// set, else this machine's cores shared among them (at least 1, at most llvmpipe's 32).
int drawingThreads(int jobs);

// The memory limit each of `jobs` gradings at once gets by default: 4 GiB, or 3/4 of this
// machine's memory shared among them where that is less; never under what a grading needs
// with drawingThreads(jobs) threads: 512 MiB and 128 MiB per thread (measured in
// docs/grading.md: glibc reserves address space for a malloc arena per thread).
std::uint64_t defaultMemoryLimit(int jobs);

// The phases of a grading's child: its cases, its diagnosis, then its outputs (unbounded: the
// child writes them once the grading is done, and is never killed half-way through them).
std::vector<ChildPhase> gradingPhases(const SandboxLimits& limits);

struct SandboxResult {
  enum class Outcome { Finished, TimedOut, Crashed, OutOfMemory };
  Outcome outcome = Outcome::Finished;
  int exit_code = 0;      // Finished: what the work returned
  int signal = 0;         // Crashed: the signal that ended the child
  std::string where;      // the last progress the child reported ("" when none)
  double seconds = 0;     // how long the child ran (wall-clock)
  std::size_t phase = 0;  // the phase it ended in (gradingPhases: 1 is the diagnosis)
  bool over_cpu = false;  // TimedOut for its phase's CPU time (else wall-clock time)
};

// Runs `work` in a forked child, bounded by `phases` and `memory_bytes`; the child starts each
// next phase with kNextChildPhase. The child's stdout and stderr are the parent's; `folder`,
// where not "", is removed by the child's watchdog should this process die first. Call it
// before the process has started threads or made a GL context. Throws phong::Error when no
// child can be made, phong::Interrupted on Ctrl+C (the child ended first).
SandboxResult runSandboxed(const std::function<int(const ChildProgress&)>& work,
                           const std::vector<ChildPhase>& phases, std::uint64_t memory_bytes,
                           const std::string& folder);

// "timed out after 20 s of CPU time in case spot_only", "crashed (SIGSEGV) in case ...", "ran
// out of memory (4096 MiB) in case ...": what a result that did not finish says, given the
// phases and memory it ran under.
std::string describeUnfinished(const SandboxResult& result, const std::vector<ChildPhase>& phases,
                               std::uint64_t memory_bytes);

}  // namespace phong
