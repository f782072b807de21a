// `phong-demo --version` (and `render --version`, `view --version`, ...): the program's version
// and the library versions it was built against (app/build_info.h.in, filled by CMake).
#pragma once

#include <string>

namespace phong {

std::string versionText();

}  // namespace phong
