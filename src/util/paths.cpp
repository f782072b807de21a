#include "util/paths.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>

#include "util/error.h"

namespace fs = std::filesystem;

namespace phong {

bool fileExists(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

std::string parentDirectory(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? "." : parent.string();
}

std::string resolvePath(const std::string& base_dir, const std::string& path) {
  const fs::path p(path);
  if (p.is_absolute() || base_dir.empty()) return p.lexically_normal().string();
  return (fs::path(base_dir) / p).lexically_normal().string();
}

std::string fileExtensionLower(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

static bool holdsData(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir / "shaders", ec) && fs::is_directory(dir / "assets", ec);
}

std::string executablePath() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? "" : self.string();
}

std::string dataDirectory() {
  if (const char* env = std::getenv("PHONG_DEMO_DATA_DIR"); env != nullptr && *env != '\0') {
    if (!holdsData(env)) {
      throw Error(env, "PHONG_DEMO_DATA_DIR does not hold shaders/ and assets/");
    }
    return env;
  }
  const std::string self = executablePath();
  if (!self.empty()) {
    const fs::path exe_dir = fs::path(self).parent_path();
    for (const fs::path& candidate : {exe_dir / "..", exe_dir / ".." / "share" / "phong-demo"}) {
      if (holdsData(candidate)) {
        // "/a/build/.." is "/a/" once normal: no trailing '/', so that paths joined to it read
        // as one ("/a/assets/...", not "/a//assets/...").
        std::string folder = candidate.lexically_normal().string();
        if (folder.size() > 1 && folder.back() == '/') folder.pop_back();
        return folder;
      }
    }
  }
  if (holdsData(PHONG_SOURCE_DIR)) return PHONG_SOURCE_DIR;
  throw Error("", "cannot find shaders/ and assets/ (set PHONG_DEMO_DATA_DIR)");
}

std::string shaderDirectory() { return dataDirectory() + "/shaders"; }

std::string defaultScenePath() { return dataDirectory() + "/assets/scenes/default.json"; }

}  // namespace phong
