// One error type for every layer: which file, and what is wrong with it.
// Library code throws it; main() catches it, prints one line and picks the exit code.
#pragma once

#include <stdexcept>
#include <string>

namespace phong {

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
