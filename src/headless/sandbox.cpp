#include "headless/sandbox.h"

#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <new>

#include "util/error.h"

namespace phong {
namespace {

// Built with AddressSanitizer (scripts/sanitize.sh): no address-space limit can hold its shadow.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

// The child's exit code for a std::bad_alloc: outside what any command returns.
constexpr int kChildOutOfMemory = 121;

void writeAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the parent is gone: nothing to tell
    done += std::size_t(n);
  }
}

[[noreturn]] void runChild(const std::function<int(const SandboxProgress&)>& work,
                           const SandboxLimits& limits, int progress_fd) {
  ::setpgid(0, 0);           // its own group: the parent's kill reaches whatever it starts
  if (!kAddressSanitizer) {  // ASan's shadow memory is terabytes of address space
    const rlimit memory{rlim_t(limits.memory_bytes), rlim_t(limits.memory_bytes)};
    ::setrlimit(RLIMIT_AS, &memory);
  }
  const rlimit no_core{0, 0};
  ::setrlimit(RLIMIT_CORE, &no_core);  // a crashing driver leaves no core file behind
  int code = kExitFailure;
  try {
    code = work([progress_fd](const std::string& where) { writeAll(progress_fd, where + "\n"); });
  } catch (const std::bad_alloc&) {
    code = kChildOutOfMemory;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "phong-demo: error: %s\n", error.what());
    code = kExitFailure;
  }
  std::fflush(stdout);
  std::fflush(stderr);
  ::_exit(code);  // no atexit handlers, no destructors of the parent's statics
}

const char* signalName(int signal) {
  switch (signal) {
    case SIGSEGV:
      return "SIGSEGV";
    case SIGABRT:
      return "SIGABRT";
    case SIGBUS:
      return "SIGBUS";
    case SIGFPE:
      return "SIGFPE";
    case SIGILL:
      return "SIGILL";
    case SIGKILL:
      return "SIGKILL";
    default:
      return "a signal";
  }
}

}  // namespace

SandboxResult runSandboxed(const std::function<int(const SandboxProgress&)>& work,
                           const SandboxLimits& limits) {
  int fds[2];
  if (::pipe(fds) != 0) throw Error("", std::string("cannot make a pipe: ") + std::strerror(errno));
  std::fflush(stdout);
  std::fflush(stderr);
  const auto start = std::chrono::steady_clock::now();
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw Error("", std::string("cannot start a child process: ") + std::strerror(errno));
  }
  if (child == 0) {
    ::close(fds[0]);
    runChild(work, limits, fds[1]);
  }
  ::close(fds[1]);
  ::setpgid(child, child);  // as the child does: whichever runs first

  SandboxResult result;
  std::string pending;
  const auto deadline = start + std::chrono::duration<double>(limits.timeout_s);
  bool open = true, timed_out = false;
  while (open) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    pollfd wait{fds[0], POLLIN, 0};
    const int ready = ::poll(&wait, 1, int(std::min<long long>(left.count(), 1000)));
    if (ready < 0 && errno != EINTR) break;
    if (ready <= 0) continue;
    char buffer[512];
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n <= 0) {
      open = n < 0 && errno == EINTR;  // end of file: the child has exited (or closed it)
      continue;
    }
    pending.append(buffer, std::size_t(n));
    for (std::size_t end; (end = pending.find('\n')) != std::string::npos;) {
      result.where = pending.substr(0, end);
      pending.erase(0, end + 1);
    }
  }
  ::close(fds[0]);
  int status = 0;
  if (timed_out) {
    ::kill(-child, SIGKILL);
    ::kill(child, SIGKILL);
  } else {
    // The pipe closed: the child is exiting. Give it the rest of the time to finish.
    while (true) {
      const pid_t done = ::waitpid(child, &status, WNOHANG);
      if (done == child) break;
      if (std::chrono::steady_clock::now() >= deadline) {
        timed_out = true;
        ::kill(-child, SIGKILL);
        ::kill(child, SIGKILL);
        break;
      }
      ::usleep(2000);
    }
  }
  if (timed_out) {
    while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
    }
    ::kill(-child, SIGKILL);  // anything it started
    result.outcome = SandboxResult::Outcome::TimedOut;
  } else if (WIFSIGNALED(status)) {
    result.outcome = SandboxResult::Outcome::Crashed;
    result.signal = WTERMSIG(status);
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == kChildOutOfMemory) {
    result.outcome = SandboxResult::Outcome::OutOfMemory;
  } else {
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : kExitFailure;
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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
      return std::string("crashed (") + signalName(result.signal) + ")" + where + text;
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
