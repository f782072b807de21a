// Scene → JSON in the file schema, every field written, in schema order.
#include <charconv>
#include <cstdio>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "scene/scene_json.h"
#include "util/files.h"

namespace phong {
namespace {

using Json = nlohmann::ordered_json;

// The shortest decimal that reads back as the same float: 0.3f is written "0.3", not
// "0.30000001192092896", and load → save → load stays exact.
double shortest(float value) {
  char text[32];
#if defined(_LIBCPP_VERSION) && _LIBCPP_VERSION < 15000
  // libc++ 14 (emscripten 3.1.6's, the web edition on Debian 12) has no to_chars for floats:
  // the fewest significant digits that read back as the same float, 9 at most.
  for (int digits = 1; digits <= 9; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, double(value));
    if (std::strtof(text, nullptr) == value) break;
  }
  return std::strtod(text, nullptr);
#else
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::strtod(std::string(text, result.ptr).c_str(), nullptr);
#endif
}

Json vec3(const glm::vec3& v) { return Json::array({shortest(v.x), shortest(v.y), shortest(v.z)}); }

Json lightJson(const Light& light) {
  Json j;
  j["type"] = toString(light.type);
  j["name"] = light.name;
  j["enabled"] = light.enabled;
  if (light.type != LightType::Directional) j["position"] = vec3(light.position);
  if (light.type != LightType::Point) j["direction"] = vec3(light.direction);
  j["diffuse"] = vec3(light.diffuse);
  j["specular"] = vec3(light.specular);
  if (light.type != LightType::Directional) j["attenuation"] = vec3(light.attenuation);
  if (light.type == LightType::Spot) {
    j["cutoff_deg"] = shortest(light.cutoff_deg);
    j["exponent"] = shortest(light.exponent);
  }
  return j;
}

}  // namespace

std::string sceneToJson(const Scene& scene) {
  Json j;
  j["mesh"] = scene.mesh;
  const Transform& t = scene.transform;
  j["transform"] = {{"translation", vec3(t.translation)},
                    {"rotation_deg", vec3(t.rotation_deg)},
                    {"scale", t.uniform_scale ? Json(shortest(t.scale.x)) : vec3(t.scale)}};
  const Camera& c = scene.camera;
  j["camera"] = {{"position", vec3(c.position)},
                 {"target", vec3(c.target)},
                 {"up", vec3(c.up)},
                 {"fov_y_deg", shortest(c.fov_y_deg)},
                 {"near", shortest(c.near_plane)},
                 {"far", shortest(c.far_plane)}};
  j["ambient"] = vec3(scene.ambient);
  j["material"] = {{"specular", vec3(scene.material.specular)},
                   {"shininess", shortest(scene.material.shininess)}};
  j["lights"] = Json::array();
  for (const Light& light : scene.lights) j["lights"].push_back(lightJson(light));
  j["render"] = {{"width", scene.render.width},
                 {"height", scene.render.height},
                 {"background", vec3(scene.render.background)}};
  // Written only when it is not the default: the scene files of the course stay as they were.
  if (scene.render.encoding != OutputEncoding::Linear) {
    j["render"]["encoding"] = toString(scene.render.encoding);
  }
  j["lighting_model"] = toString(scene.lighting_model);
  j["terms"] = {{"ambient", scene.terms.ambient},
                {"diffuse", scene.terms.diffuse},
                {"specular", scene.terms.specular},
                {"emissive", scene.terms.emissive}};
  return j.dump(2) + "\n";
}

void saveScene(const Scene& scene, const std::string& path) {
  const std::string text = sceneToJson(scene);
  writeFileAtomic(path, std::vector<std::uint8_t>(text.begin(), text.end()));
}

}  // namespace phong
