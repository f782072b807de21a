#include "scene/scene_overrides.h"

#include <algorithm>
#include <sstream>

#include <nlohmann/json.hpp>

#include "scene/scene_json.h"
#include "scene/strict_json.h"
#include "util/error.h"
#include "util/text.h"

namespace phong {
namespace {

using nlohmann::json;

// "lights[1].attenuation[0]" → {"lights", 1, "attenuation", 0}: keys as strings, indices as
// numbers. Throws on a malformed path.
std::vector<json> parsePath(const std::string& path, const std::string& what) {
  std::vector<json> steps;
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      const std::string digits = path.substr(i + 1, close == std::string::npos ? 0 : close - i - 1);
      if (close == std::string::npos || digits.empty() ||
          digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 6) {
        throw Error(what, "malformed index in " + printable(path));
      }
      steps.emplace_back(std::stoi(digits));
      i = close + 1;
      if (i < path.size() && path[i] == '.') ++i;
    } else {
      const std::size_t end = path.find_first_of(".[", i);
      const std::string key =
          path.substr(i, end == std::string::npos ? std::string::npos : end - i);
      if (key.empty()) throw Error(what, "malformed path " + printable(path));
      steps.emplace_back(key);
      i = end == std::string::npos ? path.size() : (path[end] == '.' ? end + 1 : end);
    }
  }
  if (steps.empty()) throw Error(what, "an empty path");
  return steps;
}

// A VALUE is JSON ([0,0,-12], 0.3, true, "x"); a bare word is taken for a string
// (lighting_model=report-exact).
json parseValue(const std::string& value, const std::string& what) {
  try {
    return parseStrictJson(value, what);
  } catch (const JsonTooDeep&) {
    throw;
  } catch (const Error&) {
    const bool word = !value.empty() && value.find_first_of("[]{},:\"") == std::string::npos;
    if (word) return json(value);
    throw Error(what, "the value " + printable(value) + " is not JSON");
  }
}

void setAt(json& document, const std::string& path, const json& value, const std::string& file,
           const std::string& what) {
  const std::vector<json> steps = parsePath(path, what);
  if (steps.front() == "mesh") {
    throw Error(file, "mesh: cannot be overridden (" + what + "): open the other model instead");
  }
  json* at = &document;
  std::string so_far;
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const json& step = steps[s];
    const bool last = s + 1 == steps.size();
    if (step.is_number()) {
      const std::size_t index = step.get<std::size_t>();
      so_far += "[" + std::to_string(index) + "]";
      if (!at->is_array()) throw Error(file, so_far + ": not an array (" + what + ")");
      if (index >= at->size()) {
        throw Error(file, so_far + ": no such element, there are " + std::to_string(at->size()) +
                              " (" + what + ")");
      }
      at = &(*at)[index];
    } else {
      const std::string key = step.get<std::string>();
      so_far += (so_far.empty() ? "" : ".") + printable(key, false);
      if (!at->is_object()) throw Error(file, so_far + ": not an object (" + what + ")");
      // A key the scene writes no value for is left to the parser, which names it "unknown key"
      // or checks the value as it would in a file (a spot's cutoff_deg on a point light...).
      at = &(*at)[key];
    }
    if (last) *at = value;
  }
}

std::string vectorJson(const std::string& xyz, const std::string& option) {
  std::string text = "[" + xyz + "]";
  try {
    const json parsed = parseStrictJson(text, option);
    if (parsed.size() == 3) return text;
  } catch (const Error&) {
  }
  throw Error(option, "must be X,Y,Z (three numbers), not " + printable(xyz));
}

}  // namespace

std::pair<std::string, std::string> splitSetArgument(const std::string& argument) {
  const std::size_t equals = argument.find('=');
  if (equals == std::string::npos || equals == 0) {
    throw Error("--set", "must be PATH=VALUE, not " + printable(argument));
  }
  if (!validUtf8(argument)) throw Error("--set", printable(argument) + ": not valid UTF-8");
  return {argument.substr(0, equals), argument.substr(equals + 1)};
}

namespace {

struct Assignment {
  std::string path;
  json value;
  std::string what;  // the option it came from, for messages
};

// Every override but --only-light (which needs the scene's light count) as (path, JSON value).
std::vector<Assignment> assignments(const SceneOverrides& overrides) {
  std::vector<Assignment> out;
  if (overrides.camera_position) {
    out.push_back({"camera.position",
                   json::parse(vectorJson(*overrides.camera_position, "--camera-position")),
                   "--camera-position " + *overrides.camera_position});
  }
  if (overrides.camera_target) {
    out.push_back({"camera.target",
                   json::parse(vectorJson(*overrides.camera_target, "--camera-target")),
                   "--camera-target " + *overrides.camera_target});
  }
  if (overrides.terms) {
    const char* names[] = {"ambient", "diffuse", "specular", "emissive"};
    std::vector<std::string> listed;
    std::string item;
    for (std::istringstream list(*overrides.terms); std::getline(list, item, ',');) {
      if (item.empty()) continue;
      bool known = false;
      for (const char* name : names) known = known || item == name;
      if (!known) {
        throw Error("--terms",
                    "knows ambient, diffuse, specular and emissive, not " + printable(item));
      }
      listed.push_back(item);
    }
    for (const char* name : names) {
      const bool on = std::find(listed.begin(), listed.end(), name) != listed.end();
      out.push_back({std::string("terms.") + name, json(on), "--terms " + *overrides.terms});
    }
  }
  for (const auto& [path, value] : overrides.sets) {
    // Named as given, but never longer than a line: a value may be megabytes.
    const std::string what = "--set " + printable(path + "=" + value, false);
    parsePath(path, what);  // a malformed path is said now, before any scene is read
    out.push_back({path, parseValue(value, what), what});
  }
  return out;
}

}  // namespace

void checkSceneOverrides(const SceneOverrides& overrides) { assignments(overrides); }

void applySceneOverrides(Scene& scene, const SceneOverrides& overrides, const std::string& file,
                         const std::string& from) {
  if (overrides.empty()) return;
  std::vector<Assignment> all;
  if (overrides.only_light) {
    const int n = *overrides.only_light;
    if (n < 0 || n >= int(scene.lights.size())) {
      throw Error(file, "--only-light " + std::to_string(n) + ": the scene has " +
                            std::to_string(scene.lights.size()) + " lights (lights[0] to lights[" +
                            std::to_string(int(scene.lights.size()) - 1) + "])");
    }
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
      all.push_back({"lights[" + std::to_string(i) + "].enabled", json(int(i) == n),
                     "--only-light " + std::to_string(n)});
    }
  }
  for (Assignment& assignment : assignments(overrides)) all.push_back(std::move(assignment));
  json document = json::parse(sceneToJson(scene));
  for (const Assignment& assignment : all) {
    setAt(document, assignment.path, assignment.value, file, assignment.what);
  }
  const std::string mesh = scene.mesh, mesh_path = scene.mesh_path;
  try {
    scene = parseScene(document.dump(), file, ".");
  } catch (const Error& error) {
    throw Error(file, error.message() + " (after " + from + ")");
  }
  scene.mesh = mesh;
  scene.mesh_path = mesh_path;
}

}  // namespace phong
