// libFuzzer target: glTF and GLB through loadGltf, from a file as a user's model arrives (the
// loader reads paths). External URIs resolve inside a private folder that holds nothing else.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

#include "gltf/gltf_loader.h"
#include "util/error.h"
#include "util/files.h"

namespace {

std::string privateFolder() {
  static std::string folder = [] {
    char name[] = "/tmp/phong_fuzz_gltf_XXXXXX";
    return std::string(::mkdtemp(name) != nullptr ? name : "/tmp");
  }();
  return folder;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  const std::string path = privateFolder() + (binary ? "/model.glb" : "/model.gltf");
  try {
    phong::writeFileAtomic(path, std::vector<std::uint8_t>(data, data + size));
    (void)phong::loadGltf(path);
  } catch (const phong::Error&) {
  }
  return 0;
}
