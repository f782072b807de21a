#include "asset_json.h"

#include <algorithm>

namespace phong::make_assets {
namespace {

void format(const Json& json, int depth, std::string& out) {
  const std::string indent(2 * (depth + 1), ' '), closing(2 * depth, ' ');
  if (json.is_object() && !json.empty()) {
    out += "{\n";
    bool first = true;
    for (const auto& [key, value] : json.items()) {
      out += first ? "" : ",\n";
      out += indent + Json(key).dump() + ": ";
      format(value, depth + 1, out);
      first = false;
    }
    out += "\n" + closing + "}";
  } else if (json.is_array() && !json.empty() &&
             std::any_of(json.begin(), json.end(),
                         [](const Json& e) { return e.is_structured(); })) {
    out += "[\n";
    for (std::size_t i = 0; i < json.size(); ++i) {
      out += (i == 0 ? "" : ",\n") + indent;
      format(json[i], depth + 1, out);
    }
    out += "\n" + closing + "]";
  } else if (json.is_array()) {
    out += "[";
    for (std::size_t i = 0; i < json.size(); ++i) out += (i == 0 ? "" : ", ") + json[i].dump();
    out += "]";
  } else {
    out += json.dump();
  }
}

}  // namespace

std::string formatJson(const Json& json) {
  std::string out;
  format(json, 0, out);
  return out + "\n";
}

}  // namespace phong::make_assets
