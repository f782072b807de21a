#include "grade/variant_folder.h"

#include <stdlib.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <vector>

#include "util/error.h"
#include "util/files.h"

namespace fs = std::filesystem;

namespace phong {

VariantFolder::VariantFolder() {
  std::error_code ec;
  std::string pattern = (fs::temp_directory_path(ec) / "phong_grade_XXXXXX").string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  if (::mkdtemp(name.data()) == nullptr) {
    throw Error(pattern, std::string("cannot make a temporary folder: ") + std::strerror(errno));
  }
  path_ = name.data();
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
