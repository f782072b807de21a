#include "grade/sandbox.h"

#include <cstdio>

namespace phong {

SandboxResult runSandboxed(const std::function<int(const ChildProgress&)>& work,
                           const SandboxLimits& limits) {
  ChildSpec spec;
  spec.work = work;
  spec.timeout_s = limits.timeout_s;
  spec.memory_bytes = limits.memory_bytes;
  const ChildOutcome child = runChild(spec, "nothing was graded");
  SandboxResult result;
  result.where = child.progress;
  result.seconds = child.seconds;
  switch (child.kind) {
    case ChildOutcome::Kind::Exited:
      result.exit_code = child.exit_code;
      break;
    case ChildOutcome::Kind::TimedOut:
      result.outcome = SandboxResult::Outcome::TimedOut;
      break;
    case ChildOutcome::Kind::Signalled:
      result.outcome = SandboxResult::Outcome::Crashed;
      result.signal = child.signal;
      break;
    case ChildOutcome::Kind::OutOfMemory:
      result.outcome = SandboxResult::Outcome::OutOfMemory;
      break;
  }
  return result;
}

std::string describeUnfinished(const SandboxResult& result, const SandboxLimits& limits) {
  const std::string where = result.where.empty() ? "" : " in " + result.where;
  char text[160];
  switch (result.outcome) {
    case SandboxResult::Outcome::TimedOut:
      std::snprintf(text, sizeof text, "timed out after %g s", limits.timeout_s);
      return text + where + " (a loop that never ends?)";
    case SandboxResult::Outcome::Crashed:
      // Memory the driver could not get often ends in a crash, not an error: the limit is said.
      std::snprintf(text, sizeof text, " (the memory limit is %llu MiB)",
                    static_cast<unsigned long long>(limits.memory_bytes >> 20));
      return "crashed (" + signalName(result.signal) + ")" + where + text;
    case SandboxResult::Outcome::OutOfMemory:
      std::snprintf(text, sizeof text, "ran out of memory (the limit is %llu MiB)",
                    static_cast<unsigned long long>(limits.memory_bytes >> 20));
      return text + where;
    case SandboxResult::Outcome::Finished:
      break;
  }
  return "finished";
}

}  // namespace phong
