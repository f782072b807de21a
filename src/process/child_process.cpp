#include "process/child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <new>

#include "util/error.h"
#include "util/interrupt.h"

namespace phong {
namespace {

using Clock = std::chrono::steady_clock;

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

// A work child's exit code for a std::bad_alloc: outside what any command returns.
constexpr int kChildOutOfMemory = 121;
// An exec child's exit code when the program could not be started (as a shell says it).
constexpr int kCannotExec = 127;

void closeFd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

void writeAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the parent is gone: nothing to tell
    done += std::size_t(n);
  }
}

std::string systemError(const std::string& what) { return what + ": " + std::strerror(errno); }

// A pollable descriptor that becomes readable when the child exits (Linux 5.3); -1 where the
// kernel has none, and the wait then looks every few milliseconds.
int openPidFd(pid_t pid) {
#ifdef SYS_pidfd_open
  const long fd = ::syscall(SYS_pidfd_open, pid, 0);
  return fd < 0 ? -1 : int(fd);
#else
  (void)pid;
  return -1;
#endif
}

// The lifeline: a pipe whose write end this process alone holds (close-on-exec, and closed at
// once in every child it forks). A watchdog waits on the read end: end of file means this
// process has ended, however it ended, and the watchdog kills the child's group. PDEATHSIG
// ends the child itself; the watchdog also ends what the child started, which PDEATHSIG,
// cleared at fork, does not reach.
int lifeline[2] = {-1, -1};

void makeLifeline() {
  if (lifeline[1] >= 0) return;
  if (::pipe2(lifeline, O_CLOEXEC) != 0) {
    throw Error("", systemError("cannot make a pipe for a child process"));
  }
}

// The watchdog, forked beside the child and put in its group: it blocks until the lifeline's
// end of file, then kills the group, itself included. Only async-signal-safe calls.
[[noreturn]] void watchOver(pid_t child) {
  ::setpgid(0, child);
  forgetInterruptWatchInChild();  // a signal to the group ends it, as it ends the child
  // Nothing of the parent's is held open but the lifeline's read end, as descriptor 3: not
  // the write end, not the other children's pipes, not the viewer's window.
  if (lifeline[0] != 3) ::dup2(lifeline[0], 3);
  ::close_range(4, ~0U, 0);
  char byte;
  while (::read(3, &byte, 1) < 0 && errno == EINTR) {
  }
  ::killpg(child, SIGKILL);
  ::_exit(0);
}

// In the child, between fork and its work or exec: only async-signal-safe calls (the parent
// may have threads: the viewer's driver has).
void becomeChild(pid_t parent, const ChildSpec& spec, int out_fd, int err_fd) {
  ::setpgid(0, 0);                     // its own group: killing the group ends all it starts
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // dies with the parent, kill -9 of it included
  if (::getppid() != parent) ::_exit(kCannotExec);  // the parent died before the line above
  ::close(lifeline[1]);  // only the parent holds the lifeline: its end is the watchdog's signal
  ::close(lifeline[0]);
  lifeline[0] = lifeline[1] = -1;  // a work child that runs children of its own makes its own
  forgetInterruptWatchInChild();
  if (spec.memory_bytes > 0 && !kAddressSanitizer) {
    const rlimit memory{rlim_t(spec.memory_bytes), rlim_t(spec.memory_bytes)};
    ::setrlimit(RLIMIT_AS, &memory);
  }
  const rlimit no_core{0, 0};
  ::setrlimit(RLIMIT_CORE, &no_core);  // a crashing driver leaves no core file behind
  if (out_fd >= 0) ::dup2(out_fd, STDOUT_FILENO);
  if (err_fd >= 0) ::dup2(err_fd, STDERR_FILENO);
}

[[noreturn]] void runWork(const ChildSpec& spec, int progress_fd) {
  int code = kExitFailure;
  try {
    code =
        spec.work([progress_fd](const std::string& where) { writeAll(progress_fd, where + "\n"); });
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

}  // namespace

struct ChildGroup::Child {
  int id = 0;
  pid_t pid = -1;
  pid_t watchdog = -1;
  int pid_fd = -1;
  int out = -1, err = -1, progress = -1;  // our ends of its pipes, -1 once closed
  std::string progress_text;
  ChildOutcome outcome;
  Clock::time_point started;
  double timeout_s = 0;
  bool runs_a_program = false;  // exec'd: 121 is then its own exit code, not OutOfMemory

  bool timedOut(Clock::time_point now) const {
    return timeout_s > 0 && now - started >= std::chrono::duration<double>(timeout_s);
  }
  // Reads what one of its pipes has; closes it at its end.
  void drain(int& fd, bool block) {
    char buffer[4096];
    while (fd >= 0) {
      const ssize_t n = ::read(fd, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0 && errno == EAGAIN && !block) return;
      if (n <= 0) {
        closeFd(fd);
        return;
      }
      std::string& into = &fd == &out ? outcome.out : &fd == &err ? outcome.err : progress_text;
      into.append(buffer, std::size_t(n));
      if (!block) return;
    }
  }
  bool exited() const {
    siginfo_t info{};
    // WNOWAIT: it stays a zombie, so that its group id cannot be reused before the group is
    // killed.
    return ::waitid(P_PID, id_t(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
           info.si_pid == pid;
  }
  // Kills what is left of its group, reads its pipes to their end and reaps it.
  void finish(bool killed) {
    ::killpg(pid, SIGKILL);  // the child's group: anything it started
    if (killed) ::kill(pid, SIGKILL);
    for (int* fd : {&out, &err, &progress}) {
      if (*fd >= 0) {
        ::fcntl(*fd, F_SETFL, ::fcntl(*fd, F_GETFL) & ~O_NONBLOCK);
        drain(*fd, true);
      }
    }
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (watchdog > 0) {
      ::kill(watchdog, SIGKILL);  // in the group, already killed; again, in case it had not joined
      int ignored = 0;
      while (::waitpid(watchdog, &ignored, 0) < 0 && errno == EINTR) {
      }
    }
    closeFd(pid_fd);
    outcome.seconds = std::chrono::duration<double>(Clock::now() - started).count();
    for (std::size_t end; (end = progress_text.find('\n')) != std::string::npos;) {
      outcome.progress = progress_text.substr(0, end);
      progress_text.erase(0, end + 1);
    }
    if (killed) {
      outcome.kind = ChildOutcome::Kind::TimedOut;
    } else if (WIFSIGNALED(status)) {
      outcome.kind = ChildOutcome::Kind::Signalled;
      outcome.signal = WTERMSIG(status);
    } else if (WIFEXITED(status) && WEXITSTATUS(status) == kChildOutOfMemory && !runs_a_program) {
      outcome.kind = ChildOutcome::Kind::OutOfMemory;
    } else {
      outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : kExitFailure;
    }
  }
};

ChildGroup::ChildGroup(std::string on_interrupt)
    : on_interrupt_(std::move(on_interrupt)), watch_(std::make_unique<InterruptWatch>()) {}

ChildGroup::~ChildGroup() {
  for (const auto& child : children_) child->finish(true);
}

std::size_t ChildGroup::running() const { return children_.size(); }

int ChildGroup::start(const ChildSpec& spec) {
  makeLifeline();
  auto child = std::make_unique<Child>();
  child->id = next_id_++;
  child->timeout_s = spec.timeout_s;
  child->runs_a_program = !spec.argv.empty();
  // Everything the child needs is made here, before fork: after it, only system calls.
  std::vector<std::string> argv_text = spec.argv;
  std::vector<char*> argv;
  for (std::string& arg : argv_text) argv.push_back(arg.data());
  argv.push_back(nullptr);
  int out[2] = {-1, -1}, err[2] = {-1, -1}, progress[2] = {-1, -1};
  const auto closeAll = [&] {
    for (int* fd : {&out[0], &out[1], &err[0], &err[1], &progress[0], &progress[1]}) closeFd(*fd);
  };
  bool made = true;
  if (spec.output == ChildSpec::Output::Capture) {
    made = ::pipe2(out, O_CLOEXEC) == 0 && ::pipe2(err, O_CLOEXEC) == 0;
  } else if (spec.output == ChildSpec::Output::Discard) {
    out[1] = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    err[1] = ::fcntl(out[1], F_DUPFD_CLOEXEC, 0);
    made = out[1] >= 0 && err[1] >= 0;
  }
  if (made && spec.argv.empty()) made = ::pipe2(progress, O_CLOEXEC) == 0;
  if (!made) {
    const std::string message = systemError("cannot make a pipe for a child process");
    closeAll();
    throw Error("", message);
  }
  std::fflush(stdout);  // what is buffered here is written once, not once more by the child
  std::fflush(stderr);
  const pid_t parent = ::getpid();
  child->started = Clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) {
    const std::string message = systemError("cannot start a child process");
    closeAll();
    throw Error("", message);
  }
  if (pid == 0) {
    becomeChild(parent, spec, out[1], err[1]);
    if (spec.argv.empty()) runWork(spec, progress[1]);
    ::execv(argv[0], argv.data());
    ::_exit(kCannotExec);
  }
  ::setpgid(pid, pid);  // as the child does: whichever runs first
  child->pid = pid;
  closeFd(out[1]);  // before the watchdog's fork: it must not hold the child's pipes open
  closeFd(err[1]);
  closeFd(progress[1]);
  const pid_t watchdog = ::fork();
  if (watchdog == 0) watchOver(pid);
  if (watchdog > 0) ::setpgid(watchdog, pid);  // as the watchdog does
  // No watchdog (no process to be had): PDEATHSIG still ends the child with this process.
  child->watchdog = watchdog;
  child->pid_fd = openPidFd(pid);
  child->out = out[0];
  child->err = err[0];
  child->progress = progress[0];
  for (const int fd : {child->out, child->err, child->progress}) {
    if (fd >= 0) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
  }
  children_.push_back(std::move(child));
  return children_.back()->id;
}

std::pair<int, ChildOutcome> ChildGroup::waitAny() {
  if (children_.empty()) throw Error("", "no child process to wait for");
  while (true) {
    if (const int signal = InterruptWatch::signal(); signal != 0) {
      for (const auto& child : children_) child->finish(true);
      children_.clear();
      throw Interrupted(signal, on_interrupt_);
    }
    const Clock::time_point now = Clock::now();
    for (auto it = children_.begin(); it != children_.end(); ++it) {
      Child& child = **it;
      const bool timed_out = child.timedOut(now);
      if (!timed_out && !child.exited()) continue;
      child.finish(timed_out);
      std::pair<int, ChildOutcome> done{child.id, std::move(child.outcome)};
      children_.erase(it);
      return done;
    }
    // Sleep until a pipe has data, a child exits, a signal arrives or the nearest limit.
    std::vector<pollfd> fds;
    bool every_exit_seen = true;
    double wait_s = 1.0;
    for (const auto& child : children_) {
      for (const int fd : {child->out, child->err, child->progress, child->pid_fd}) {
        if (fd >= 0) fds.push_back({fd, POLLIN, 0});
      }
      every_exit_seen = every_exit_seen && child->pid_fd >= 0;
      if (child->timeout_s > 0) {
        const double left =
            child->timeout_s - std::chrono::duration<double>(now - child->started).count();
        wait_s = std::min(wait_s, std::max(left, 0.0));
      }
    }
    if (!every_exit_seen) wait_s = std::min(wait_s, 0.005);  // no pidfd: look every 5 ms
    if (InterruptWatch::readableOnSignal() >= 0) {
      fds.push_back({InterruptWatch::readableOnSignal(), POLLIN, 0});
    }
    const int ready = ::poll(fds.data(), nfds_t(fds.size()), int(wait_s * 1000.0) + 1);
    if (ready < 0 && errno != EINTR) throw Error("", systemError("cannot wait for a child"));
    if (InterruptWatch::signal() == 0) InterruptWatch::drainWakeUps();  // a signal not ours
    for (const auto& child : children_) {
      for (int* fd : {&child->out, &child->err, &child->progress}) child->drain(*fd, false);
    }
  }
}

ChildOutcome runChild(const ChildSpec& spec, const std::string& on_interrupt) {
  ChildGroup group(on_interrupt);
  group.start(spec);
  ChildOutcome outcome = group.waitAny().second;
  // Ctrl+C while the child's end was being read: said, not swallowed.
  if (const int signal = InterruptWatch::signal(); signal != 0)
    throw Interrupted(signal, on_interrupt);
  return outcome;
}

std::string signalName(int signal) {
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
    case SIGTERM:
      return "SIGTERM";
    case SIGINT:
      return "SIGINT";
    default:
      return "signal " + std::to_string(signal);
  }
}

}  // namespace phong
