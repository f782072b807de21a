// What every command's parser shares: CLI11 set up the project's way, usage errors that print
// as `phong-demo: <message> (see 'phong-demo COMMAND --help')` with exit code 2, and validators
// whose messages say the valid range and the value given.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace phong {

class UsageError : public std::runtime_error {
 public:
  UsageError(const std::string& command, const std::string& message)
      : std::runtime_error(message), command_(command) {}
  const std::string& command() const { return command_; }

 private:
  std::string command_;
};

// A CLI11 app for one command: `usage` is its first help line, `description` what it does.
// --help is CLI11's, printed by parseCommandLine.
void setUpCommand(CLI::App& app, const std::string& usage, const std::string& description);

// Parses `args` (what follows the command's name). Returns false when --help was asked for
// (the help is printed on stdout); throws UsageError on bad usage, naming the option.
bool parseCommandLine(CLI::App& app, const std::string& command, std::vector<std::string> args);

// "must be an integer in [min, max], not 'x'".
CLI::Validator integerIn(long min, long max);
// "must be a number in [min, max], not 'x'".
CLI::Validator numberIn(double min, double max);

}  // namespace phong
