// A temporary path no other run can share: two test runs on one machine (two build trees, two CI
// jobs) must not delete each other's files, and a folder another user left in /tmp must not
// fail this run. Under $TMPDIR when set.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <random>
#include <string>

namespace phong::test {

inline std::filesystem::path uniqueTempPath(const std::string& name) {
  static std::random_device random;
  return std::filesystem::temp_directory_path() /
         (name + "-" + std::to_string(::getpid()) + "-" + std::to_string(random() & 0xffffff));
}

}  // namespace phong::test
