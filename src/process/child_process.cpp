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
#include <ctime>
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

// Whether a process has ended: no such pid, or a zombie (killed, not yet reaped by whoever
// inherited it). Async-signal-safe.
bool processGone(pid_t pid) {
  if (::kill(pid, 0) != 0 && errno == ESRCH) return true;
  char path[32] = "/proc/";
  char digits[16];
  int n = 0;
  for (long value = pid; value > 0 && n < 15; value /= 10) digits[n++] = char('0' + value % 10);
  int at = 6;
  while (n > 0) path[at++] = digits[--n];
  std::memcpy(path + at, "/stat", 6);
  const int fd = ::open(path, O_RDONLY | O_CLOEXEC);
  if (fd < 0) return true;
  char stat[512];
  const ssize_t got = ::read(fd, stat, sizeof stat - 1);
  ::close(fd);
  if (got <= 0) return true;
  // "pid (name) S ...": the state follows the last ')'.
  const char* state = nullptr;
  for (ssize_t i = 0; i < got; ++i) {
    if (stat[i] == ')') state = stat + i;
  }
  return state == nullptr || state + 2 >= stat + got || state[2] == 'Z' || state[2] == 'X';
}

// `name` under `parent_fd` and everything in it, with system calls only (a watchdog may be
// forked from a process with threads). Symbolic links are removed, never followed.
void removeTree(int parent_fd, const char* name, int depth) {
  if (::unlinkat(parent_fd, name, 0) == 0 || errno != EISDIR || depth > 16) return;
  const int fd = ::openat(parent_fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
  // linux_dirent64, as getdents64(2) gives it.
  struct Entry {
    std::uint64_t inode;
    std::int64_t offset;
    unsigned short length;
    unsigned char type;
    char name[1];
  };
  alignas(Entry) char buffer[4096];
  // Removing while reading may skip an entry: passes until the folder goes.
  for (int pass = 0; pass < 4; ++pass) {
    ::lseek(fd, 0, SEEK_SET);
    long got;
    while ((got = ::syscall(SYS_getdents64, fd, buffer, sizeof buffer)) > 0) {
      for (long at = 0; at < got;) {
        const Entry* entry = reinterpret_cast<const Entry*>(buffer + at);
        at += entry->length;
        const char* n = entry->name;
        if (n[0] == '.' && (n[1] == '\0' || (n[1] == '.' && n[2] == '\0'))) continue;
        removeTree(fd, n, depth + 1);
      }
    }
    if (::unlinkat(parent_fd, name, AT_REMOVEDIR) == 0) break;
  }
  ::close(fd);
}

// The watchdog, forked beside the child and put in its group: it blocks until the lifeline's
// end of file, then kills the group, itself included; where the child had a folder to remove,
// it kills the child first, waits until it is gone and removes the folder. Only
// async-signal-safe calls.
[[noreturn]] void watchOver(pid_t child, const char* folder) {
  ::setpgid(0, child);
  forgetInterruptWatchInChild();  // a signal to the group ends it, as it ends the child
  // Nothing of the parent's is held open but the lifeline's read end, as descriptor 3: not
  // the write end, not the other children's pipes, not the viewer's window.
  if (lifeline[0] != 3) ::dup2(lifeline[0], 3);
  ::close_range(4, ~0U, 0);
  char byte;
  while (::read(3, &byte, 1) < 0 && errno == EINTR) {
  }
  if (folder[0] != '\0') {
    ::kill(child, SIGKILL);
    const timespec a_moment{0, 10 * 1000 * 1000};
    for (int i = 0; i < 500 && !processGone(child); ++i) ::nanosleep(&a_moment, nullptr);
    removeTree(AT_FDCWD, folder, 0);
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
  std::vector<ChildPhase> phases;
  std::size_t phase = 0;
  double phase_cpu_start = 0;
  Clock::time_point phase_started;
  clockid_t cpu_clock{};
  bool has_cpu_clock = false;
  double last_cpu = 0;

  // Its CPU time so far, every thread's (the last reading once it can no longer be read).
  double cpuSeconds() {
    timespec t{};
    if (has_cpu_clock && ::clock_gettime(cpu_clock, &t) == 0) {
      last_cpu = double(t.tv_sec) + double(t.tv_nsec) * 1e-9;
    }
    return last_cpu;
  }
  bool timedOut(Clock::time_point now) const {
    return timeout_s > 0 && now - started >= std::chrono::duration<double>(timeout_s);
  }
  bool inPhase() const { return phase < phases.size(); }
  // Past its phase's CPU bound (1), wall-clock bound (2), or neither (0).
  int overPhase(Clock::time_point now) {
    if (!inPhase()) return 0;
    const ChildPhase& bound = phases[phase];
    if (bound.cpu_s > 0 && cpuSeconds() - phase_cpu_start >= bound.cpu_s) return 1;
    if (bound.wall_s > 0 && now - phase_started >= std::chrono::duration<double>(bound.wall_s)) {
      return 2;
    }
    return 0;
  }
  // The progress lines read so far: the last one said, or the next phase started.
  void takeProgress() {
    for (std::size_t end; (end = progress_text.find('\n')) != std::string::npos;) {
      std::string line = progress_text.substr(0, end);
      progress_text.erase(0, end + 1);
      if (line == kNextChildPhase) {
        ++phase;
        phase_cpu_start = cpuSeconds();
        phase_started = Clock::now();
      } else {
        outcome.progress = std::move(line);
      }
    }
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
      if (&fd == &progress) takeProgress();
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
    const double cpu = cpuSeconds();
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
    takeProgress();
    outcome.phase = phase;
    outcome.phase_cpu_s = std::max(cpu - phase_cpu_start, 0.0);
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
  child->phases = spec.phases;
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
  child->started = child->phase_started = Clock::now();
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
  if (watchdog == 0) watchOver(pid, spec.remove_if_orphaned.c_str());
  if (watchdog > 0) ::setpgid(watchdog, pid);  // as the watchdog does
  // No watchdog (no process to be had): PDEATHSIG still ends the child with this process.
  child->watchdog = watchdog;
  child->pid_fd = openPidFd(pid);
  child->has_cpu_clock = ::clock_getcpuclockid(pid, &child->cpu_clock) == 0;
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
      // A child that has ended ended in time, whatever its CPU time reads now.
      const bool ended = child.exited();
      const int over = ended ? 0 : child.overPhase(now);
      const bool timed_out = !ended && (over != 0 || child.timedOut(now));
      if (!timed_out && !ended) continue;
      child.finish(timed_out);
      child.outcome.over_cpu = over == 1;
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
      if (child->inPhase())
        wait_s = std::min(wait_s, 0.05);  // its CPU time, read 20 times a second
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
