#include "video/video_encoder.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

#include "util/error.h"
#include "util/paths.h"
#include "video/encoder_module.h"

namespace phong {
namespace {

// The module's one entry point, found once.
MakeFrameEncoderFunction encoderFactory(const std::string& name) {
  static void* module = nullptr;
  static std::string tried;
  if (module == nullptr) {
    namespace fs = std::filesystem;
    const fs::path exe_dir = fs::path(executablePath()).parent_path();
    std::vector<fs::path> candidates;
    if (const char* path = std::getenv("PHONG_ENCODERS_MODULE"); path != nullptr && *path) {
      candidates.emplace_back(path);
    } else {
      candidates = {exe_dir / kEncoderModuleName,
                    exe_dir / ".." / "lib" / "phong-demo" / kEncoderModuleName};
    }
    tried.clear();
    for (const fs::path& candidate : candidates) {
      module = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (module != nullptr) break;
      tried += (tried.empty() ? "" : "; ") + std::string(dlerror());
    }
    if (module == nullptr) {
      throw Error(name, "cannot open the video encoders (" + tried + ")");
    }
  }
  auto factory =
      reinterpret_cast<MakeFrameEncoderFunction>(dlsym(module, kEncoderModuleEntryPoint));
  if (factory == nullptr) throw Error(name, "the video encoders' module lacks its entry point");
  return factory;
}

}  // namespace

std::unique_ptr<FrameEncoder> makeFrameEncoder(VideoFormat format, int width, int height, int fps,
                                               const std::string& name) {
  return std::unique_ptr<FrameEncoder>(encoderFactory(name)(int(format), width, height, fps, name));
}

}  // namespace phong
