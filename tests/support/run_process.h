// Running the real phong-demo binary from a test: exit code, stdout and stderr.
#pragma once

#include <string>
#include <vector>

namespace phong::test {

struct ProcessResult {
  int exit_code = -1;  // -1: did not exit normally
  std::string out;
  std::string err;
};

ProcessResult runProcess(const std::vector<std::string>& argv,
                         const std::vector<std::string>& extra_env = {});

// Lines of `text` (without the newlines).
std::vector<std::string> lines(const std::string& text);

}  // namespace phong::test
