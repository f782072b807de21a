// libFuzzer target: the mistake catalogue (grade/mistake_catalogue.h), parsed and each mistake
// applied to a small shader text. Anything may be refused with phong::Error; nothing else.
#include <cstddef>
#include <cstdint>
#include <string>

#include "grade/mistake_catalogue.h"
#include "util/error.h"

namespace {

const char kShader[] =
    "vec3 N = normalize(vNormalEye);\n"
    "vec3 L = normalize(toLight);\n"
    "if (useAmbient) color += ambient * Kd;\n";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    for (const phong::Mistake& mistake : phong::parseMistakeCatalogue(
             std::string(reinterpret_cast<const char*>(data), size), "mistakes.json")) {
      try {
        (void)phong::applyMistake(mistake, kShader, "mistakes.json", "phong.frag");
      } catch (const phong::Error&) {
      }
    }
  } catch (const phong::Error&) {
  }
  return 0;
}
