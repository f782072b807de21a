// Command-line plumbing shared by the subcommands: the exit codes, usage errors, option parsing.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace phong {

enum ExitCode { kExitOk = 0, kExitFailure = 1, kExitUsage = 2 };

// Bad usage: printed as `phong-demo: <message>` plus a pointer to --help, exit code 2.
class UsageError : public std::runtime_error {
 public:
  UsageError(const std::string& command, const std::string& message)
      : std::runtime_error(message), command_(command) {}
  const std::string& command() const { return command_; }

 private:
  std::string command_;
};

// Walks argv of one subcommand: options with values, flags, positional arguments.
class ArgumentList {
 public:
  ArgumentList(std::string command, std::vector<std::string> args)
      : command_(std::move(command)), args_(std::move(args)) {}

  bool done() const { return next_ >= args_.size(); }
  const std::string& peek() const { return args_[next_]; }
  std::string take() { return args_[next_++]; }
  // The value after an option; a UsageError when it is missing.
  std::string value(const std::string& option);
  int intValue(const std::string& option, int min, int max);
  double numberValue(const std::string& option, double min, double max);
  [[noreturn]] void fail(const std::string& message) const { throw UsageError(command_, message); }

 private:
  std::string command_;
  std::vector<std::string> args_;
  std::size_t next_ = 0;
};

int runRender(ArgumentList& args);
int runCompare(ArgumentList& args);
int runView(ArgumentList& args);

// Entry point of the program: dispatches to the subcommands, maps errors to exit codes.
int runCli(int argc, char** argv);

}  // namespace phong
