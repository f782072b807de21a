// The one strict reader of the project's JSON files (scenes, lessons): every key known, every
// type checked, each error naming the file and the field by its JSON path
// ("scene.json: lights[2].cutoff_deg: must be a number"). Parsing itself (depth and size limits)
// is scene/strict_json.h.
#pragma once

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <string>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "util/error.h"
#include "util/text.h"

namespace phong {

class JsonReader {
 public:
  using json = nlohmann::json;

  explicit JsonReader(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw Error(file_, path + ": " + what);
  }

  // An object whose every key is one of `allowed`.
  void expectObject(const json& value, const std::string& path,
                    std::initializer_list<const char*> allowed) const {
    if (!value.is_object()) fail(path.empty() ? "top level" : path, "must be an object");
    for (const auto& item : value.items()) {
      bool known = false;
      for (const char* key : allowed) known = known || item.key() == key;
      if (!known) fail(join(path, printable(item.key(), false)), "unknown key");
    }
  }

  float number(const json& value, const std::string& path) const {
    if (!value.is_number()) fail(path, "must be a number");
    const double number = value.get<double>();
    if (!std::isfinite(number) || std::fabs(number) > 3.0e38) fail(path, "must be finite");
    return float(number);
  }

  int integer(const json& value, const std::string& path) const {
    if (!value.is_number_integer()) fail(path, "must be an integer");
    // Above INT64_MAX an unsigned value would wrap as long long.
    if (value.is_number_unsigned() && value.get<unsigned long long>() > INT32_MAX) {
      fail(path, "is out of range");
    }
    const auto number = value.get<long long>();
    if (number < INT32_MIN || number > INT32_MAX) fail(path, "is out of range");
    return int(number);
  }

  bool boolean(const json& value, const std::string& path) const {
    if (!value.is_boolean()) fail(path, "must be true or false");
    return value.get<bool>();
  }

  std::string string(const json& value, const std::string& path) const {
    if (!value.is_string()) fail(path, "must be a string");
    return value.get<std::string>();
  }

  // One line of readable text: no control characters, not empty, at most `limit` bytes.
  std::string text(const json& value, const std::string& path, std::size_t limit) const {
    const std::string out = string(value, path);
    if (out.find_first_not_of(" \t") == std::string::npos) fail(path, "must not be empty");
    for (unsigned char c : out) {
      if (c < 0x20 || c == 0x7f) fail(path, "must be one line, without control characters");
    }
    if (out.size() > limit) {
      fail(path, "is " + std::to_string(out.size()) + " bytes; at most " + std::to_string(limit));
    }
    return out;
  }

  glm::vec3 vec3(const json& value, const std::string& path) const {
    if (!value.is_array() || value.size() != 3) fail(path, "must be an array of 3 numbers");
    return {number(value[0], path + "[0]"), number(value[1], path + "[1]"),
            number(value[2], path + "[2]")};
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

 private:
  std::string file_;
};

}  // namespace phong
