#include "assets/gltf_element_names.h"

namespace phong::gltf {

std::string elementName(const char* array, std::size_t index) {
  return std::string(array) + "[" + std::to_string(index) + "]";
}

std::string primitiveName(int mesh, int primitive) {
  return "meshes[" + std::to_string(mesh) + "].primitives[" + std::to_string(primitive) + "]";
}

std::string printable(std::string_view text, bool quoted) {
  constexpr std::size_t kMaxShown = 80;
  std::string out = quoted ? "'" : "";
  for (std::size_t i = 0; i < text.size() && i < kMaxShown; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    out += (c < 0x20 || c == 0x7f) ? '?' : char(c);
  }
  if (text.size() > kMaxShown) out += "...";
  return quoted ? out + "'" : out;
}

}  // namespace phong::gltf
