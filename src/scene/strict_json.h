// JSON as the project's files are read: nlohmann-json, plus what it lets through. A key twice in
// one object is refused (nlohmann keeps the last silently), and every nlohmann error becomes one
// line naming the file and, where it happened inside a value, its path (`camera.fov_y_deg: number
// out of range` for 1e309). Containers nested deeper than kMaxJsonDepth (util/limits.h) are
// refused as they open. Every JSON the project reads goes through here (glTF through its
// prescan, with the same limit).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "util/error.h"

namespace phong {

// Thrown by parseStrictJson for a document nested deeper than kMaxJsonDepth: a caller that
// tries another reading of a text that is not JSON (a bare word) must not hide this one.
class JsonTooDeep : public Error {
 public:
  using Error::Error;
};

// Throws phong::Error(file, "<path>: <what>") or Error(file, "invalid JSON: <where>: <what>").
nlohmann::json parseStrictJson(const std::string& text, const std::string& file);

}  // namespace phong
