// A student's grading run in a child process of its own (process/child_process.h, forked with
// no exec), bounded in time and memory: a shader that never ends, crashes the driver or exhausts
// memory takes the child with it, never the grader (llvmpipe has no watchdog: a shader that
// loops hangs the process that draws it). The child reports where it is, so that a timeout can
// say in which case it happened; Ctrl+C, SIGTERM or the grader's death end it too.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "process/child_process.h"

namespace phong {

struct SandboxLimits {
  double timeout_s = 20.0;
  std::uint64_t memory_bytes = std::uint64_t(4) << 30;  // the child's address space (RLIMIT_AS)
};

struct SandboxResult {
  enum class Outcome { Finished, TimedOut, Crashed, OutOfMemory };
  Outcome outcome = Outcome::Finished;
  int exit_code = 0;   // Finished: what the work returned
  int signal = 0;      // Crashed: the signal that ended the child
  std::string where;   // the last progress the child reported ("" when none)
  double seconds = 0;  // how long the child ran
};

// Runs `work` in a forked child and waits for it at most `limits.timeout_s`, then kills it. The
// child's stdout and stderr are the parent's. Call it before the process has started threads or
// made a GL context. Throws phong::Error when no child can be made, phong::Interrupted on
// Ctrl+C (the child ended first).
SandboxResult runSandboxed(const std::function<int(const ChildProgress&)>& work,
                           const SandboxLimits& limits);

// "timed out after 20 s in case spot_only", "crashed (SIGSEGV) in case ...", "ran out of memory
// (4096 MiB) in case ...": what a result that did not finish says.
std::string describeUnfinished(const SandboxResult& result, const SandboxLimits& limits);

}  // namespace phong
