// File-system helpers and where the program's data (shaders/, assets/) lives.
#pragma once

#include <string>

namespace phong {

bool fileExists(const std::string& path);
std::string parentDirectory(const std::string& path);  // "." for a bare file name
std::string resolvePath(const std::string& base_dir, const std::string& path);
std::string fileExtensionLower(const std::string& path);  // ".gltf", ".json", ...

// The running program's own file (/proc/self/exe); "" when the system does not say. Where its
// data and modules lie, and what a child process of the same program runs.
std::string executablePath();

// The folder holding shaders/ and assets/: $PHONG_DEMO_DATA_DIR when set, else the first of
// <exe>/.., <exe>/../share/phong-demo, the source tree the binary was built from, that has both.
std::string dataDirectory();
std::string shaderDirectory();   // dataDirectory() + "/shaders"
std::string defaultScenePath();  // dataDirectory() + "/assets/scenes/default.json"

}  // namespace phong
