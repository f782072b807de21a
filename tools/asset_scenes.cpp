#include "asset_scenes.h"

#include <cmath>
#include <initializer_list>

#include <glm/glm.hpp>

#include "asset_json.h"

namespace phong::make_assets {
namespace {

// Whole numbers are written without ".0", so the files read as if written by hand.
Json number(double value) {
  if (std::floor(value) == value && std::abs(value) < 1e9) return static_cast<long long>(value);
  return value;
}

Json vec(std::initializer_list<double> values) {
  Json array = Json::array();
  for (double v : values) array.push_back(number(v));
  return array;
}

// The unit direction from `from` towards `to`, rounded to 4 decimals so the file stays readable.
Json aim(glm::dvec3 from, glm::dvec3 to) {
  const glm::dvec3 d = glm::normalize(to - from);
  auto round4 = [](double x) { return std::round(x * 1e4) / 1e4; };
  return vec({round4(d.x), round4(d.y), round4(d.z)});
}

const Json kNoSpecular = vec({0, 0, 0});

Json pointLight(const char* name, Json position, Json diffuse, Json specular, Json attenuation) {
  return {{"type", "point"},    {"name", name},         {"position", position},
          {"diffuse", diffuse}, {"specular", specular}, {"attenuation", attenuation},
          {"enabled", true}};
}

Json directionalLight(const char* name, Json direction, Json diffuse) {
  return {{"type", "directional"},   {"name", name},
          {"direction", direction},  {"diffuse", diffuse},
          {"specular", kNoSpecular}, {"enabled", true}};
}

Json spotLight(const char* name, Json position, Json direction, Json diffuse, double cutoff_deg,
               double exponent, Json attenuation) {
  return {{"type", "spot"},
          {"name", name},
          {"position", position},
          {"direction", direction},
          {"diffuse", diffuse},
          {"specular", kNoSpecular},
          {"cutoff_deg", number(cutoff_deg)},
          {"exponent", number(exponent)},
          {"attenuation", attenuation},
          {"enabled", true}};
}

struct View {
  Json position, target;
  double fov_y_deg;
};

Json scene(const std::string& mesh, Json rotation_deg, const View& view, Json lights,
           Json background) {
  return {{"mesh", mesh},
          {"transform",
           {{"translation", vec({0, 0, 0})}, {"rotation_deg", rotation_deg}, {"scale", 1.0}}},
          {"camera",
           {{"position", view.position},
            {"target", view.target},
            {"up", vec({0, 1, 0})},
            {"fov_y_deg", number(view.fov_y_deg)},
            {"near", 0.1},
            {"far", 100}}},
          {"ambient", vec({0.1, 0.1, 0.1})},
          {"material", {{"specular", vec({1, 1, 1})}, {"shininess", 32}}},
          {"lights", lights},
          {"render", {{"width", 800}, {"height", 600}, {"background", background}}}};
}

}  // namespace

std::string defaultSceneJson() {
  // Rotated so that the front, left and top faces show, each lit mainly by one light. A flat face
  // seen from above shows a Phong highlight only for a light below the eye's mirror image, hence
  // the key light low on the right: its highlight lands on the front face's upper right.
  const Json lights = {
      pointLight("white key light, low right, with specular: highlight on the front face",
                 vec({4.5, -3.4, 0.9}), vec({0.7, 0.7, 0.7}), vec({1, 1, 1}), vec({1, 0, 0})),
      pointLight("red point light close to the left face, attenuated", vec({-2.6, 0.8, 1.6}),
                 vec({1, 0.3, 0.25}), kNoSpecular, vec({1, 0.3, 0})),
      directionalLight("blue directional light from above, mostly on the top face",
                       vec({0, -0.8, -0.6}), vec({0.25, 0.35, 0.9})),
      // Aimed at the middle of the top face (rotated +Y face: (0.171, 0.940, 0.296)).
      spotLight("green spot light on the top face", vec({0, 5, 2}),
                aim({0, 5, 2}, {0.171, 0.940, 0.296}), vec({0.4, 1, 0.2}), 15, 1, vec({1, 0, 0})),
  };
  return formatJson(scene("../models/cube.gltf", vec({20, 30, 0}),
                          {vec({0, 1.5, 6}), vec({0, 0, 0}), 45}, lights, vec({0.02, 0.02, 0.04})));
}

std::string reportSceneJson(const std::string& mesh) {
  // docs/lighting.md, "The report's scene"; light names cite the report's variables.
  const Json lights = {
      pointLight("white: the guided part's light (not in the report), point at (0, 4, 6)",
                 vec({0, 4, 6}), vec({0.6, 0.6, 0.6}), vec({1, 1, 1}), vec({1, 0, 0})),
      pointLight("red: second light Il2 at Pl2", vec({-8, 0, 0}), vec({1, 0, 0}), kNoSpecular,
                 vec({1, 0.3, 0})),
      // At the length the report wrote it: report-exact attenuates it by that length.
      directionalLight("green: directional Il3, from Pl3 = (0, 0, 6)", vec({0, 0, -6}),
                       vec({0, 1, 0})),
      spotLight("spot: Il4 at Pl4, beta = pi/10, no = 0.5", vec({0, 0, 5}), vec({0, 0, -1}),
                vec({0.3, 0.5, 0}), 18, 0.5, vec({1, 0, 0})),
  };
  // The sphere shows each light's direction as a gradient; seen from the front, its seam behind it.
  return formatJson(
      scene(mesh, vec({0, 0, 0}), {vec({0, 0, 4}), vec({0, 0, 0}), 45}, lights, vec({0, 0, 0})));
}

std::string floorSceneJson() {
  const Json lights = {
      pointLight("warm point light low over the floor, attenuated", vec({-3, 1.5, 1}),
                 vec({1, 0.7, 0.4}), vec({0.6, 0.6, 0.6}), vec({1, 0.3, 0})),
      spotLight("blue spot light, slanted down", vec({5, 6, -2}), aim({5, 6, -2}, {1.5, 0, -3}),
                vec({0.5, 0.7, 1}), 20, 1, vec({1, 0, 0})),
  };
  return formatJson(scene("../models/floor.gltf", vec({0, 0, 0}),
                          {vec({0, 10, 8}), vec({0, 0, -1}), 50}, lights, vec({0.02, 0.02, 0.04})));
}

}  // namespace phong::make_assets
