// Built when the viewer is off (PHONG_BUILD_VIEWER=OFF): says so instead of opening a window.
#include "app/commands.h"
#include "util/error.h"

namespace phong {

int runViewCommand(const std::vector<std::string>&) {
  throw Error("",
              "this build has no viewer (configure with -DPHONG_BUILD_VIEWER=ON); "
              "use 'phong-demo render' to render headless");
}

}  // namespace phong
