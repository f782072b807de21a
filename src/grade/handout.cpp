#include "grade/handout.h"

#include <stdlib.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "grade/kit_frames.h"
#include "util/error.h"
#include "util/files.h"
#include "util/paths.h"

namespace phong {
namespace {

namespace fs = std::filesystem;

// What the kit holds: its file, and where in the data folder it comes from.
struct KitFile {
  const char* name;
  const char* source;
};
constexpr KitFile kKit[] = {{"phong.frag", "/assets/kit/phong.frag"},
                            {"contract.glsl", "/shaders/contract.glsl"},
                            {"README.md", "/assets/kit/README.md"}};

}  // namespace

std::vector<std::string> writeHandout(const std::string& folder) {
  std::error_code ec;
  if (fs::exists(fs::symlink_status(folder, ec)) &&
      (!fs::is_directory(folder, ec) || !fs::is_empty(folder, ec))) {
    throw Error(folder, "exists and is not an empty folder: handout writes a kit of its own");
  }
  const std::string data = dataDirectory();
  // Every file read before anything is written: a data folder that lacks one loses nothing.
  std::vector<std::string> texts;
  for (const KitFile& file : kKit) {
    texts.push_back(readFileText(data + file.source, kMiB, "kit files"));
  }
  // "kit/" as a shell completes it: the folder kit, beside which the kit is made.
  fs::path target = fs::absolute(folder, ec).lexically_normal();
  if (target.filename().empty()) target = target.parent_path();
  std::string pattern =
      (target.parent_path() / ("." + target.filename().string() + "-XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    throw Error(folder, std::string("cannot make the kit beside it: ") + std::strerror(errno));
  }
  // mkdtemp's folder is the owner's alone; a kit is for others to read (as the umask allows).
  const mode_t mask = ::umask(0);
  ::umask(mask);
  fs::permissions(pattern, fs::perms(0777 & ~mask), ec);
  std::vector<std::string> written;
  try {
    for (std::size_t i = 0; i < texts.size(); ++i) {
      writeFileAtomic(pattern + "/" + kKit[i].name,
                      std::vector<std::uint8_t>(texts[i].begin(), texts[i].end()));
      written.push_back(kKit[i].name);
    }
    // The self-check's data: the solution's frame of each graded case, and the known mistakes'.
    for (const std::string& file : writeKitFrames(pattern, GradeJob{})) written.push_back(file);
    fs::rename(pattern, target);  // an empty folder given: the kit takes its place
  } catch (const fs::filesystem_error& error) {
    fs::remove_all(pattern, ec);
    throw Error(folder, std::string("cannot write the kit: ") + error.code().message());
  } catch (...) {
    fs::remove_all(pattern, ec);
    throw;
  }
  return written;
}

}  // namespace phong
