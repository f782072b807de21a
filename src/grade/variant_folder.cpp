#include "grade/variant_folder.h"

#include <signal.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "util/error.h"
#include "util/files.h"

namespace fs = std::filesystem;

namespace phong {

namespace {

std::string& variantRoot() {
  static std::string root;
  return root;
}

// mkdtemp under `parent`: a name no one can take or predict.
std::string madeTemporaryFolder(const fs::path& parent) {
  std::string pattern = (parent / "phong_grade_XXXXXX").string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  if (::mkdtemp(name.data()) == nullptr) {
    throw Error(pattern, std::string("cannot make a temporary folder: ") + std::strerror(errno));
  }
  return name.data();
}

// The grading folders of graders that are gone: ours (same user), holding an `owner` pid that
// no process has.
void removeDeadGradersFolders(const fs::path& temp) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(temp, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("phong_grade_", 0) != 0 || !entry.is_directory(ec)) continue;
    struct stat info;
    if (::lstat(entry.path().c_str(), &info) != 0 || info.st_uid != ::getuid()) continue;
    std::FILE* owner = std::fopen((entry.path() / "owner").c_str(), "r");
    if (owner == nullptr) continue;  // not a root of ours: a VariantFolder, or another's
    long pid = 0;
    const bool read = std::fscanf(owner, "%ld", &pid) == 1;
    std::fclose(owner);
    if (read && pid > 0 && ::kill(pid_t(pid), 0) != 0 && errno == ESRCH) {
      fs::remove_all(entry.path(), ec);
    }
  }
}

}  // namespace

VariantRootScope::VariantRootScope(const std::string& folder) : previous_(variantRoot()) {
  variantRoot() = folder;
}

VariantRootScope::~VariantRootScope() { variantRoot() = previous_; }

GradeTempRoot::GradeTempRoot() {
  std::error_code ec;
  const fs::path temp = fs::temp_directory_path(ec);
  removeDeadGradersFolders(temp);
  path_ = madeTemporaryFolder(temp);
  const std::string pid = std::to_string(::getpid()) + "\n";
  writeFileAtomic(path_ + "/owner", std::vector<std::uint8_t>(pid.begin(), pid.end()));
}

GradeTempRoot::~GradeTempRoot() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

VariantFolder::VariantFolder() {
  std::error_code ec;
  const fs::path parent =
      variantRoot().empty() ? fs::temp_directory_path(ec) : fs::path(variantRoot());
  path_ = madeTemporaryFolder(parent);
}

VariantFolder::~VariantFolder() {
  // The variants were read as inputs; once gone, their inodes may be a report's next file.
  for (const std::string& written : written_paths_) allowReplacingInput(written);
  std::error_code ec;
  fs::remove_all(path_, ec);
}

std::string VariantFolder::write(const std::string& name, const std::string& text) {
  std::string safe;
  for (char c : name.substr(0, 80)) {
    safe += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
  }
  const std::string path =
      path_ + "/" + std::to_string(written_paths_.size()) + "-" + safe + ".frag";
  writeFileAtomic(path, std::vector<std::uint8_t>(text.begin(), text.end()));
  written_paths_.push_back(path);
  return path;
}

}  // namespace phong
