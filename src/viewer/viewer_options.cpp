#include "viewer/viewer_options.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "util/paths.h"

namespace phong {

std::string defaultSavePath(const std::string& opened_path) {
  const std::filesystem::path path(opened_path);
  return resolvePath(parentDirectory(opened_path), path.stem().string() + ".saved.json");
}

std::vector<std::string> openCandidates(const std::string& opened_path) {
  namespace fs = std::filesystem;
  std::vector<std::string> folders = {parentDirectory(opened_path)};
  for (const char* sub : {"/assets/scenes", "/assets/lessons", "/assets/models"}) {
    folders.push_back(dataDirectory() + sub);
  }
  // The opened file's folder first (what the user works in), then the data folder's; each
  // folder's files sorted, and a file in two of them listed once.
  std::vector<std::string> out;
  for (const std::string& folder : folders) {
    std::vector<std::string> files;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folder.empty() ? "." : folder, ec)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".json" && ext != ".gltf" && ext != ".glb") continue;
      if (!entry.is_regular_file(ec)) continue;
      files.push_back(fs::absolute(entry.path(), ec).lexically_normal().string());
    }
    std::sort(files.begin(), files.end());
    for (std::string& file : files) {
      if (std::find(out.begin(), out.end(), file) == out.end()) out.push_back(std::move(file));
    }
  }
  if (out.size() > 500) out.resize(500);
  return out;
}

std::string savePath(const ViewOptions& options, const std::string& opened_path) {
  if (!options.save_to.empty()) return options.save_to;
  if (!options.input.empty()) return defaultSavePath(opened_path);
  std::error_code ec;
  const std::filesystem::path here = std::filesystem::current_path(ec);
  return ec ? kDefaultSceneSaveName : (here / kDefaultSceneSaveName).string();
}

std::string windowTitle(const std::string& path, bool unsaved_changes) {
  const std::string shown = std::filesystem::path(path).lexically_normal().string();
  return "phong-demo \xE2\x80\x94 " + shown + (unsaved_changes ? " *" : "");
}

std::string nextNumberedPath(const std::string& folder, const std::string& prefix, int* counter) {
  for (;; ++*counter) {
    char number[16];
    std::snprintf(number, sizeof number, "%04d", *counter);
    const std::string path = resolvePath(folder, prefix + "-" + number + ".png");
    if (!std::filesystem::exists(path)) {
      ++*counter;
      return path;
    }
  }
}

}  // namespace phong
