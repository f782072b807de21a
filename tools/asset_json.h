// JSON output shared by the glTF and scene writers.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace phong::make_assets {

using Json = nlohmann::ordered_json;  // keys stay in the order written, so files read top-down

// Two-space indentation like dump(2), except that arrays of numbers, strings or booleans stay on
// one line ("position": [0, 4, 6]), which keeps scene files short enough to edit by hand.
std::string formatJson(const Json& json);

}  // namespace phong::make_assets
