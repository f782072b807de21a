// JSON as the project's files are read: nlohmann-json, plus what it lets through. A key twice in
// one object is refused (nlohmann keeps the last silently), and every nlohmann error becomes one
// line naming the file and, where it happened inside a value, its path (`camera.fov_y_deg: number
// out of range` for 1e309).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace phong {

// Throws phong::Error(file, "<path>: <what>") or Error(file, "invalid JSON: <where>: <what>").
nlohmann::json parseStrictJson(const std::string& text, const std::string& file);

}  // namespace phong
