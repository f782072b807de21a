// One error type for every layer: which file, and what is wrong with it.
// Library code throws it; main() catches it, prints one line and picks the exit code.
#pragma once

#include <stdexcept>
#include <string>

namespace phong {

// The process's exit codes, the same for every command: 0 done; 1 bad input, a failed render, or
// (compare, grade) a difference found; 2 bad usage, or an input that could not be read at all.
// 3: `grade` only, a submission that did not finish (timed out, crashed, out of memory).
enum ExitCode { kExitOk = 0, kExitFailure = 1, kExitUsage = 2, kExitUnfinished = 3 };

class Error : public std::runtime_error {
 public:
  Error(std::string file, std::string message)
      : std::runtime_error(file.empty() ? message : file + ": " + message),
        file_(std::move(file)),
        message_(std::move(message)) {}

  const std::string& file() const { return file_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  std::string message_;
};

}  // namespace phong
