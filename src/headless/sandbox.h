// A piece of work run in a child process of its own (fork, no exec), bounded in time and memory:
// a student's shader that never ends, crashes the driver or exhausts memory takes the child
// with it, never the grader (llvmpipe has no watchdog: a shader that loops hangs the process
// that draws it). The child reports where it is through a pipe, so that a timeout can say in
// which case it happened.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace phong {

struct SandboxLimits {
  double timeout_s = 20.0;
  // The child's address space (RLIMIT_AS); not set in an AddressSanitizer build, whose shadow
  // memory no such limit holds.
  std::uint64_t memory_bytes = std::uint64_t(4) << 30;
};

struct SandboxResult {
  enum class Outcome { Finished, TimedOut, Crashed, OutOfMemory };
  Outcome outcome = Outcome::Finished;
  int exit_code = 0;   // Finished: what the work returned
  int signal = 0;      // Crashed: the signal that ended the child
  std::string where;   // the last progress the child reported ("" when none)
  double seconds = 0;  // how long the child ran
};

// Called in the child to say where it is: one short line ("case spot_only").
using SandboxProgress = std::function<void(const std::string&)>;

// Runs `work` in a forked child and waits for it at most `limits.timeout_s`, then kills it. The
// child's stdout and stderr are the parent's. Call it before the process has started threads or
// made a GL context. `work` returns the child's exit code; a std::bad_alloc escaping it is
// OutOfMemory, a signal Crashed. Throws phong::Error when no child can be made.
SandboxResult runSandboxed(const std::function<int(const SandboxProgress&)>& work,
                           const SandboxLimits& limits);

// "timed out after 20 s in case spot_only", "crashed (SIGSEGV) in case ...", "ran out of memory
// (4096 MiB) in case ...": what a result that did not finish says.
std::string describeUnfinished(const SandboxResult& result, const SandboxLimits& limits);

}  // namespace phong
