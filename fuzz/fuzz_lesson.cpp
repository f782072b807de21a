// libFuzzer target: lesson files (scene/lesson.h), their steps, captions and `set` paths. Any
// input may be refused with phong::Error; nothing else may escape, crash or trip a sanitizer.
#include <cstddef>
#include <cstdint>
#include <string>

#include "scene/lesson.h"
#include "util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const phong::Lesson lesson =
        phong::parseLesson(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
    for (int i = 0; i < int(lesson.steps.size()); ++i) (void)phong::stepFileStem(lesson, i);
  } catch (const phong::Error&) {
  }
  return 0;
}
