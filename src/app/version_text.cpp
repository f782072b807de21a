#include "app/version_text.h"

#include <cstdio>

#include "app/build_info.h"

namespace phong {

std::string versionText() {
  using namespace build_info;
  std::string text = std::string("phong-demo ") + kVersion + " (" + kBuildType + ", " + kCompiler +
                     ")\nbuilt against:\n";
  for (const Library& library : kLibraries) {
    const bool built = library.version[0] != '\0';
    char line[160];
    std::snprintf(line, sizeof line, "  %-14s %-10s %s\n", library.name,
                  built ? library.version : "not built", library.note);
    text += line;
  }
  return text;
}

}  // namespace phong
