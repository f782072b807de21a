#include "scene/animation.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "scene/scene_json.h"
#include "scene/scene_overrides.h"
#include "scene/strict_json.h"
#include "util/error.h"
#include "util/text.h"

namespace phong {
namespace {

using nlohmann::json;

[[noreturn]] void bad(const std::string& spec, const std::string& what) {
  throw Error("--animate", printable(spec) + ": " + what);
}

// A number or an array of numbers: what a sweep can interpolate.
json sweepEnd(const std::string& text, const std::string& spec) {
  json value;
  try {
    value = parseStrictJson(text, "--animate");
  } catch (const Error&) {
    bad(spec, "'" + text + "' is not a number or an array of numbers");
  }
  const auto numeric = [](const json& v) { return v.is_number(); };
  if (numeric(value)) return value;
  if (value.is_array() && !value.empty()) {
    for (const json& item : value) {
      if (!numeric(item)) bad(spec, "'" + text + "' is not an array of numbers");
    }
    return value;
  }
  bad(spec, "'" + text + "' is not a number or an array of numbers");
}

glm::vec3 vector3(const std::string& text, const std::string& spec, const char* what) {
  json value;
  try {
    value = parseStrictJson("[" + text + "]", "--animate");
  } catch (const Error&) {
    bad(spec, std::string(what) + " must be X,Y,Z");
  }
  if (value.size() != 3 || !value[0].is_number() || !value[1].is_number() ||
      !value[2].is_number()) {
    bad(spec, std::string(what) + " must be X,Y,Z");
  }
  return glm::vec3(value[0].get<float>(), value[1].get<float>(), value[2].get<float>());
}

AnimationSpec parseOrbit(const std::string& text) {
  AnimationSpec spec;
  spec.kind = AnimationSpec::Kind::Orbit;
  spec.text = text;
  std::vector<std::string> parts;
  std::string part;
  for (std::istringstream in(text.substr(6)); std::getline(in, part, ':');) parts.push_back(part);
  if (parts.empty() || parts[0].empty()) bad(text, "orbit: needs a target, camera or lights[N]");
  if (parts[0] == "camera") {
    spec.light = -1;
  } else if (parts[0].rfind("lights[", 0) == 0 && parts[0].back() == ']') {
    const std::string digits = parts[0].substr(7, parts[0].size() - 8);
    if (digits.empty() || digits.size() > 3 ||
        digits.find_first_not_of("0123456789") != std::string::npos) {
      bad(text, "the target must be camera or lights[N]");
    }
    spec.light = std::stoi(digits);
  } else {
    bad(text, "the target must be camera or lights[N], not '" + parts[0] + "'");
  }
  for (std::size_t i = 1; i < parts.size(); ++i) {
    const std::size_t equals = parts[i].find('=');
    const std::string key = parts[i].substr(0, equals);
    const std::string value = equals == std::string::npos ? "" : parts[i].substr(equals + 1);
    if (key == "axis") {
      spec.axis = vector3(value, text, "axis");
      if (glm::length(spec.axis) < 1e-6f) bad(text, "the axis must not be the zero vector");
    } else if (key == "center") {
      spec.center = vector3(value, text, "center");
    } else if (key == "turns") {
      char* end = nullptr;
      spec.turns = std::strtof(value.c_str(), &end);
      if (value.empty() || *end != '\0' || !std::isfinite(spec.turns)) {
        bad(text, "turns must be a number");
      }
    } else {
      bad(text, "unknown orbit setting '" + key + "' (axis, center, turns)");
    }
  }
  return spec;
}

json lerp(const json& a, const json& b, float t, const std::string& spec) {
  if (a.is_number() && b.is_number()) {
    return a.get<double>() + (b.get<double>() - a.get<double>()) * double(t);
  }
  if (!a.is_array() || !b.is_array() || a.size() != b.size()) {
    bad(spec, "both ends must be numbers, or arrays of one length");
  }
  json out = json::array();
  for (std::size_t i = 0; i < a.size(); ++i) out.push_back(lerp(a[i], b[i], t, spec));
  return out;
}

glm::vec3 turned(const glm::vec3& v, float angle, const glm::vec3& axis) {
  return glm::vec3(glm::rotate(glm::mat4(1.0f), angle, glm::normalize(axis)) * glm::vec4(v, 0.0f));
}

}  // namespace

AnimationSpec parseAnimationSpec(const std::string& text) {
  if (!validUtf8(text)) bad(text, "not valid UTF-8");
  if (text.rfind("orbit:", 0) == 0) return parseOrbit(text);
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0) {
    bad(text, "must be PATH=A:B (a sweep) or orbit:TARGET[:axis=X,Y,Z][:center=X,Y,Z][:turns=T]");
  }
  AnimationSpec spec;
  spec.text = text;
  spec.path = text.substr(0, equals);
  const std::string range = text.substr(equals + 1);
  const std::size_t colon = range.find(':');
  if (colon == std::string::npos) bad(text, "a sweep needs FROM:TO after the '='");
  spec.from = range.substr(0, colon);
  spec.to = range.substr(colon + 1);
  lerp(sweepEnd(spec.from, text), sweepEnd(spec.to, text), 0.0f, text);  // checks the shapes
  return spec;
}

SceneSequence::SceneSequence(const Scene& base, std::vector<AnimationSpec> specs, std::string file)
    : specs_(std::move(specs)), file_(std::move(file)), from_(base), to_(base) {
  SceneOverrides from, to;
  for (const AnimationSpec& spec : specs_) {
    if (spec.kind != AnimationSpec::Kind::Sweep) continue;
    from.sets.emplace_back(spec.path, sweepEnd(spec.from, spec.text).dump());
    to.sets.emplace_back(spec.path, sweepEnd(spec.to, spec.text).dump());
  }
  applySceneOverrides(from_, from, file_, "the sweep's start");
  applySceneOverrides(to_, to, file_, "the sweep's end");
  for (const AnimationSpec& spec : specs_) {
    if (spec.kind == AnimationSpec::Kind::Orbit && spec.light >= int(base.lights.size())) {
      throw Error(file_, spec.text + ": the scene has " + std::to_string(base.lights.size()) +
                             " lights (lights[0] to lights[" +
                             std::to_string(int(base.lights.size()) - 1) + "])");
    }
  }
  // A sweep changes numbers only; one whose ends differ in a whole number cannot be mixed.
  if (from_.render.width != to_.render.width || from_.render.height != to_.render.height) {
    throw Error(file_,
                "--animate: render.width and render.height are whole numbers: they cannot "
                "be swept (give each size its own render)");
  }
}

Scene SceneSequence::at(int frame, int frames) const {
  // Sweeps end on their last value; orbits stop one step short of a whole turn.
  const float sweep_t = frames > 1 ? float(frame) / float(frames - 1) : 0.0f;
  const float orbit_t = frames > 0 ? float(frame) / float(frames) : 0.0f;
  Scene scene = mixScenes(from_, to_, sweep_t);
  for (const AnimationSpec& spec : specs_) {
    if (spec.kind != AnimationSpec::Kind::Orbit) continue;
    const float angle = 2.0f * 3.14159265358979f * spec.turns * orbit_t;
    const glm::vec3 center = spec.center.value_or(scene.camera.target);
    if (spec.light < 0) {
      scene.camera.position = center + turned(scene.camera.position - center, angle, spec.axis);
      continue;
    }
    if (spec.light >= int(scene.lights.size())) {
      throw Error(file_, spec.text + ": the scene has " + std::to_string(scene.lights.size()) +
                             " lights (lights[0] to lights[" +
                             std::to_string(int(scene.lights.size()) - 1) + "])");
    }
    Light& light = scene.lights[std::size_t(spec.light)];
    light.position = center + turned(light.position - center, angle, spec.axis);
    light.direction = turned(light.direction, angle, spec.axis);
  }
  try {
    validateScene(scene, file_);
  } catch (const Error& error) {
    throw Error(file_, error.message() + " (frame " + std::to_string(frame + 1) + " of " +
                           std::to_string(frames) + ")");
  }
  return scene;
}

namespace {

std::string shortNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", std::fabs(value) < 5e-4 ? 0.0 : value);
  return text;
}

// A sweep's value at t: a number, or "(a, b, c)".
std::string sweepValue(const AnimationSpec& spec, float t) {
  const json from = sweepEnd(spec.from, spec.text), to = sweepEnd(spec.to, spec.text);
  const auto mix = [t](const json& a, const json& b) {
    return (1.0 - double(t)) * a.get<double>() + double(t) * b.get<double>();
  };
  if (from.is_number()) return shortNumber(mix(from, to));
  std::string out = "(";
  for (std::size_t i = 0; i < from.size() && i < to.size(); ++i) {
    out += (i ? ", " : "") + shortNumber(mix(from[i], to[i]));
  }
  return out + ")";
}

std::string orbitTarget(const AnimationSpec& spec) {
  return spec.light < 0 ? "the camera" : "lights[" + std::to_string(spec.light) + "]";
}

}  // namespace

std::string SceneSequence::title() const {
  std::string out;
  for (const AnimationSpec& spec : specs_) {
    if (!out.empty()) out += "; ";
    if (spec.kind == AnimationSpec::Kind::Sweep) {
      out += spec.path + " from " + sweepValue(spec, 0.0f) + " to " + sweepValue(spec, 1.0f);
    } else {
      out += orbitTarget(spec) + " orbits " + shortNumber(spec.turns) +
             (std::fabs(spec.turns) == 1.0f ? " turn" : " turns");
    }
  }
  return out;
}

std::string SceneSequence::describe(int frame, int frames) const {
  const float sweep_t = frames > 1 ? float(frame) / float(frames - 1) : 0.0f;
  const float orbit_t = frames > 0 ? float(frame) / float(frames) : 0.0f;
  std::string out;
  for (const AnimationSpec& spec : specs_) {
    if (!out.empty()) out += "; ";
    if (spec.kind == AnimationSpec::Kind::Sweep) {
      out += spec.path + " = " + sweepValue(spec, sweep_t);
    } else {
      out += orbitTarget(spec) + " turned " + shortNumber(360.0 * spec.turns * orbit_t) + "°";
    }
  }
  return out + " (frame " + std::to_string(frame + 1) + " of " + std::to_string(frames) + ")";
}

}  // namespace phong
