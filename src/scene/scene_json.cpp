// Strict scene-file reading: every key known, every type and length checked, each error naming the
// field by its JSON path. Value ranges are checked by validateScene (scene_validate.cpp), which the
// viewer also uses after edits.
#include <charconv>
#include <cmath>
#include <filesystem>
#include <initializer_list>

#include <nlohmann/json.hpp>

#include "scene/json_reader.h"
#include "scene/scene_json.h"
#include "scene/strict_json.h"
#include "util/error.h"
#include "util/files.h"
#include "util/paths.h"
#include "util/text.h"

namespace phong {
namespace {

using nlohmann::json;

// Scene files are read by the project's one strict JSON reader.
using SceneReader = JsonReader;

// Reads `object[key]` into `out` through `read` when the key is present; absent keys keep defaults.
template <typename T, typename Read>
void optional(const json& object, const char* key, const std::string& path, T& out, Read read) {
  const auto it = object.find(key);
  if (it != object.end()) out = read(*it, SceneReader::join(path, key));
}

Transform readTransform(const SceneReader& r, const json& value, const std::string& path) {
  r.expectObject(value, path, {"translation", "rotation_deg", "scale"});
  Transform t;
  auto vec3 = [&](const json& v, const std::string& p) { return r.vec3(v, p); };
  optional(value, "translation", path, t.translation, vec3);
  optional(value, "rotation_deg", path, t.rotation_deg, vec3);
  const auto scale = value.find("scale");
  if (scale != value.end()) {
    const std::string scale_path = path + ".scale";
    if (scale->is_number()) {
      t.scale = glm::vec3(r.number(*scale, scale_path));
      t.uniform_scale = true;
    } else if (scale->is_array()) {
      t.scale = r.vec3(*scale, scale_path);
      t.uniform_scale = false;
    } else {
      r.fail(scale_path, "must be a number or an array of 3 numbers");
    }
  }
  return t;
}

Camera readCamera(const SceneReader& r, const json& value, const std::string& path) {
  r.expectObject(value, path, {"position", "target", "up", "fov_y_deg", "near", "far"});
  Camera c;
  auto vec3 = [&](const json& v, const std::string& p) { return r.vec3(v, p); };
  auto number = [&](const json& v, const std::string& p) { return r.number(v, p); };
  optional(value, "position", path, c.position, vec3);
  optional(value, "target", path, c.target, vec3);
  optional(value, "up", path, c.up, vec3);
  optional(value, "fov_y_deg", path, c.fov_y_deg, number);
  optional(value, "near", path, c.near_plane, number);
  optional(value, "far", path, c.far_plane, number);
  return c;
}

Light readLight(const SceneReader& r, const json& value, const std::string& path) {
  if (!value.is_object()) r.fail(path, "must be an object");
  const auto type_it = value.find("type");
  if (type_it == value.end()) r.fail(path + ".type", "is required (point, directional or spot)");
  const std::string type = r.string(*type_it, path + ".type");
  Light light;
  if (type == "point") {
    light.type = LightType::Point;
    r.expectObject(value, path,
                   {"type", "name", "enabled", "position", "diffuse", "specular", "attenuation"});
  } else if (type == "directional") {
    light.type = LightType::Directional;
    r.expectObject(value, path, {"type", "name", "enabled", "direction", "diffuse", "specular"});
  } else if (type == "spot") {
    light.type = LightType::Spot;
    r.expectObject(value, path,
                   {"type", "name", "enabled", "position", "direction", "diffuse", "specular",
                    "attenuation", "cutoff_deg", "exponent"});
  } else {
    r.fail(path + ".type", "must be point, directional or spot, not " + printable(type));
  }
  auto vec3 = [&](const json& v, const std::string& p) { return r.vec3(v, p); };
  auto number = [&](const json& v, const std::string& p) { return r.number(v, p); };
  optional(value, "name", path, light.name,
           [&](const json& v, const std::string& p) { return r.string(v, p); });
  optional(value, "enabled", path, light.enabled,
           [&](const json& v, const std::string& p) { return r.boolean(v, p); });
  optional(value, "position", path, light.position, vec3);
  optional(value, "direction", path, light.direction, vec3);
  optional(value, "diffuse", path, light.diffuse, vec3);
  optional(value, "specular", path, light.specular, vec3);
  optional(value, "attenuation", path, light.attenuation, vec3);
  optional(value, "cutoff_deg", path, light.cutoff_deg, number);
  optional(value, "exponent", path, light.exponent, number);
  return light;
}

void readScene(const SceneReader& r, const json& root, Scene& scene) {
  r.expectObject(root, "",
                 {"mesh", "transform", "camera", "ambient", "material", "lights", "render",
                  "lighting_model", "terms"});
  const auto mesh = root.find("mesh");
  if (mesh == root.end()) r.fail("mesh", "is required (a .gltf or .glb path)");
  scene.mesh = r.string(*mesh, "mesh");
  const std::string extension = fileExtensionLower(scene.mesh);
  if (extension != ".gltf" && extension != ".glb") {
    r.fail("mesh", "must be a .gltf or .glb file, not " + printable(scene.mesh));
  }
  optional(root, "transform", "", scene.transform,
           [&](const json& v, const std::string& p) { return readTransform(r, v, p); });
  optional(root, "camera", "", scene.camera,
           [&](const json& v, const std::string& p) { return readCamera(r, v, p); });
  optional(root, "ambient", "", scene.ambient,
           [&](const json& v, const std::string& p) { return r.vec3(v, p); });
  if (const auto material = root.find("material"); material != root.end()) {
    r.expectObject(*material, "material", {"specular", "shininess"});
    optional(*material, "specular", "material", scene.material.specular,
             [&](const json& v, const std::string& p) { return r.vec3(v, p); });
    optional(*material, "shininess", "material", scene.material.shininess,
             [&](const json& v, const std::string& p) { return r.number(v, p); });
  }
  if (const auto lights = root.find("lights"); lights != root.end()) {
    if (lights->is_string() && lights->get<std::string>() == kLightsFromModel) {
      scene.lights_from_model = true;  // load/load_input.cpp fills them in
    } else if (!lights->is_array()) {
      r.fail("lights", std::string("must be an array, or \"") + kLightsFromModel + "\"");
    }
  }
  if (const auto lights = root.find("lights"); lights != root.end() && lights->is_array()) {
    for (std::size_t i = 0; i < lights->size(); ++i) {
      scene.lights.push_back(readLight(r, (*lights)[i], "lights[" + std::to_string(i) + "]"));
    }
  }
  if (const auto render = root.find("render"); render != root.end()) {
    r.expectObject(*render, "render", {"width", "height", "background", "encoding"});
    auto integer = [&](const json& v, const std::string& p) { return r.integer(v, p); };
    optional(*render, "width", "render", scene.render.width, integer);
    optional(*render, "height", "render", scene.render.height, integer);
    optional(*render, "background", "render", scene.render.background,
             [&](const json& v, const std::string& p) { return r.vec3(v, p); });
    if (const auto encoding = render->find("encoding"); encoding != render->end()) {
      const auto parsed = outputEncodingFromName(r.string(*encoding, "render.encoding"));
      if (!parsed) r.fail("render.encoding", "must be \"linear\" or \"srgb\"");
      scene.render.encoding = *parsed;
    }
  }
  if (const auto model = root.find("lighting_model"); model != root.end()) {
    const auto parsed = lightingModelFromName(r.string(*model, "lighting_model"));
    if (!parsed) r.fail("lighting_model", "must be " + lightingModelNames());
    scene.lighting_model = *parsed;
  }
  if (const auto terms = root.find("terms"); terms != root.end()) {
    r.expectObject(*terms, "terms", {"ambient", "diffuse", "specular", "emissive"});
    auto boolean = [&](const json& v, const std::string& p) { return r.boolean(v, p); };
    optional(*terms, "ambient", "terms", scene.terms.ambient, boolean);
    optional(*terms, "diffuse", "terms", scene.terms.diffuse, boolean);
    optional(*terms, "specular", "terms", scene.terms.specular, boolean);
    optional(*terms, "emissive", "terms", scene.terms.emissive, boolean);
  }
}

}  // namespace

Scene parseScene(const std::string& text, const std::string& file, const std::string& base_dir) {
  const json root = parseStrictJson(text, file);
  Scene scene;
  readScene(SceneReader(file), root, scene);
  scene.mesh_path = resolvePath(base_dir, scene.mesh);
  validateScene(scene, file);
  return scene;
}

Scene loadScene(const std::string& path) {
  Scene scene = parseScene(readFileText(path, kMaxSceneFileBytes, "scene files"), path,
                           parentDirectory(path));
  try {
    checkReadable(scene.mesh_path, UINT64_MAX, "models");  // its size is the model loader's
  } catch (const Error& error) {
    const std::string what = error.message() == "not found" ? "file not found" : error.message();
    throw Error(path, "mesh: " + what + ": " + printable(scene.mesh_path, false));
  }
  return scene;
}

}  // namespace phong
