#include "grade/sandbox.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace phong {

int drawingThreads(int jobs) {
  constexpr int kMostThreads = 32;  // llvmpipe's LP_MAX_THREADS
  if (const char* set = std::getenv("LP_NUM_THREADS"); set != nullptr && *set != '\0') {
    const int threads = std::atoi(set);
    if (threads > 0) return std::min(threads, kMostThreads);
  }
  const long cores = ::sysconf(_SC_NPROCESSORS_ONLN);
  return std::clamp(int(cores > 0 ? cores : 1) / std::max(jobs, 1), 1, kMostThreads);
}

std::uint64_t defaultMemoryLimit(int jobs) {
  constexpr std::uint64_t kMiB = std::uint64_t(1) << 20;
  const std::uint64_t needs = (512 + 128 * std::uint64_t(drawingThreads(jobs))) * kMiB;
  const std::uint64_t most = std::max<std::uint64_t>(4096 * kMiB, needs);
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return most;
  const std::uint64_t share =
      std::uint64_t(pages) * std::uint64_t(page) / 4 * 3 / std::uint64_t(std::max(jobs, 1));
  return std::clamp(share, needs, most) / kMiB * kMiB;  // whole MiB
}

std::vector<ChildPhase> gradingPhases(const SandboxLimits& limits) {
  // Then the outputs, written by the project's code alone: no bound but the child's own end.
  return {{limits.timeout_s, kWallPerCpuSecond * limits.timeout_s},
          {limits.diagnosis_timeout_s, kWallPerCpuSecond * limits.diagnosis_timeout_s},
          {0, 0}};
}

SandboxResult runSandboxed(const std::function<int(const ChildProgress&)>& work,
                           const std::vector<ChildPhase>& phases, std::uint64_t memory_bytes,
                           const std::string& folder) {
  ChildSpec spec;
  spec.work = work;
  spec.phases = phases;
  spec.memory_bytes = memory_bytes;
  spec.remove_if_orphaned = folder;
  const ChildOutcome child = runChild(spec, "nothing was graded");
  SandboxResult result;
  result.where = child.progress;
  result.seconds = child.seconds;
  result.phase = child.phase;
  result.over_cpu = child.over_cpu;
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

std::string describeUnfinished(const SandboxResult& result, const std::vector<ChildPhase>& phases,
                               std::uint64_t memory_bytes) {
  const std::string where = result.where.empty() ? "" : " in " + result.where;
  char text[160];
  switch (result.outcome) {
    case SandboxResult::Outcome::TimedOut: {
      const ChildPhase bound = result.phase < phases.size() ? phases[result.phase] : ChildPhase{};
      if (result.over_cpu) {
        std::snprintf(text, sizeof text, "timed out after %g s of CPU time", bound.cpu_s);
      } else {
        std::snprintf(text, sizeof text, "timed out after %g s (wall-clock)", bound.wall_s);
      }
      // The student's drawing: a loop, likely. The diagnosis: its own option says.
      if (result.phase == 0) return text + where + " (a loop that never ends?)";
      return text + std::string(" (--diagnosis-timeout)") + where;
    }
    case SandboxResult::Outcome::Crashed:
      // Memory the driver could not get often ends in a crash, not an error: the limit is said.
      std::snprintf(text, sizeof text, " (the memory limit is %llu MiB)",
                    static_cast<unsigned long long>(memory_bytes >> 20));
      return "crashed (" + signalName(result.signal) + ")" + where + text;
    case SandboxResult::Outcome::OutOfMemory:
      std::snprintf(text, sizeof text, "ran out of memory (the limit is %llu MiB)",
                    static_cast<unsigned long long>(memory_bytes >> 20));
      return text + where;
    case SandboxResult::Outcome::Finished:
      break;
  }
  return "finished";
}

}  // namespace phong
