#include "gltf/gltf_lights.h"

#include <cmath>

#include "gltf/gltf_scene_walk.h"
#include "util/error.h"
#include "util/text.h"

namespace phong::gltf {
namespace {

constexpr char kExtension[] = "KHR_lights_punctual";
constexpr double kHalfPi = 1.5707963267948966;

// The light index a node's extension names, or -1.
int nodeLight(const tinygltf::Node& node, const std::string& path, int node_index) {
  const auto found = node.extensions.find(kExtension);
  if (found == node.extensions.end()) return -1;
  const std::string element = "nodes[" + std::to_string(node_index) + "].extensions." + kExtension;
  const tinygltf::Value& value = found->second;
  if (!value.IsObject() || !value.Has("light") || !value.Get("light").IsNumber()) {
    throw Error(path, element + ": needs a light index");
  }
  const double index = value.Get("light").GetNumberAsDouble();
  if (index != std::floor(index) || index < 0 || index > 1e9) {
    throw Error(path, element + ".light: must be a light index, not " + std::to_string(index));
  }
  return int(index);
}

glm::vec3 column(const glm::dmat4& m, int c) { return glm::vec3(m[c]); }

glm::vec3 unit(const glm::vec3& v, const glm::vec3& fallback) {
  const float length = glm::length(v);
  return length > 1e-12f && std::isfinite(length) ? v / length : fallback;
}

std::string lightName(const tinygltf::Light& light, const tinygltf::Node& node) {
  return printable(!light.name.empty() ? light.name : node.name, false);
}

ModelLight readLight(const tinygltf::Model& model, int index, const tinygltf::Node& node,
                     int node_index, const glm::dmat4& world, const std::string& path,
                     std::vector<std::string>& warnings) {
  const tinygltf::Light& light = model.lights[std::size_t(index)];
  const std::string element = std::string(kExtension) + ".lights[" + std::to_string(index) + "]";
  ModelLight out;
  out.light_index = index;
  out.node_index = node_index;
  out.name = lightName(light, node);
  if (light.type == "point") {
    out.type = ModelLight::Type::Point;
  } else if (light.type == "spot") {
    out.type = ModelLight::Type::Spot;
  } else if (light.type == "directional") {
    out.type = ModelLight::Type::Directional;
  } else {
    throw Error(
        path, element + ".type: must be point, spot or directional, not " + printable(light.type));
  }
  if (!light.color.empty()) {
    if (light.color.size() != 3) throw Error(path, element + ".color: must have 3 components");
    for (int c = 0; c < 3; ++c) {
      const double v = light.color[std::size_t(c)];
      if (!std::isfinite(v) || v < 0) {
        throw Error(path, element + ".color: each component must be in [0, 1]");
      }
      if (v > 1) {
        warnings.push_back(element + " (" + out.name + "): color " + std::to_string(v) +
                           " is beyond 1, clamped");
      }
      out.color[c] = float(std::min(v, 1.0));
    }
  }
  if (!std::isfinite(light.intensity) || light.intensity < 0) {
    throw Error(path, element + ".intensity: must be >= 0");
  }
  // Phong's f_att is computed in float: 1e308 candela would be infinite there, and f_att 1.
  if (!std::isfinite(float(light.intensity))) {
    throw Error(path, element + ".intensity: " + std::to_string(light.intensity) +
                          " is beyond what a float holds (3.4e38)");
  }
  out.intensity = float(light.intensity);
  if (!std::isfinite(light.range) || light.range < 0) {
    throw Error(path, element + ".range: must be > 0 when given");
  }
  out.range = float(light.range);
  if (out.type == ModelLight::Type::Spot) {
    const double inner = light.spot.innerConeAngle, outer = light.spot.outerConeAngle;
    if (!std::isfinite(outer) || outer <= 0 || outer > kHalfPi + 1e-9) {
      throw Error(path, element + ".spot.outerConeAngle: must be in (0, pi/2]");
    }
    if (!std::isfinite(inner) || inner < 0 || inner > outer) {
      throw Error(path, element + ".spot.innerConeAngle: must be in [0, outerConeAngle]");
    }
    out.inner_cone = float(inner);
    out.outer_cone = float(outer);
  }
  out.position = glm::vec3(world[3]);
  if (!std::isfinite(out.position.x) || !std::isfinite(out.position.y) ||
      !std::isfinite(out.position.z)) {
    throw Error(path, "nodes[" + std::to_string(node_index) + "] (" + out.name +
                          "): the light's position is not finite");
  }
  // The light shines along its node's −Z; a scaled parent stretches the axis, not its way. A
  // node scaled to 0 along Z (or a singular matrix) has no −Z: said, and −Z of the world taken.
  const glm::vec3 axis = -column(world, 2);
  const float axis_length = glm::length(axis);
  if (!(axis_length > 1e-12f && std::isfinite(axis_length)) &&
      out.type != ModelLight::Type::Point) {
    warnings.push_back("nodes[" + std::to_string(node_index) + "] (" + out.name +
                       "): a zero scale or singular transform leaves the light no direction; "
                       "it shines along -Z");
  }
  out.direction = unit(axis, glm::vec3(0.0f, 0.0f, -1.0f));
  return out;
}

ModelCamera readCamera(const tinygltf::Model& model, int index, const tinygltf::Node& node,
                       const glm::dmat4& world, const std::string& path) {
  const tinygltf::Camera& camera = model.cameras[std::size_t(index)];
  const std::string element = "cameras[" + std::to_string(index) + "]";
  ModelCamera out;
  out.camera_index = index;
  out.name = printable(!camera.name.empty() ? camera.name : node.name, false);
  out.perspective = camera.type == "perspective";
  if (out.perspective) {
    const tinygltf::PerspectiveCamera& p = camera.perspective;
    if (!(p.yfov > 0 && p.yfov < 3.14159) || !(p.znear > 0) || !(p.zfar == 0 || p.zfar > p.znear)) {
      throw Error(path, element + ".perspective: needs 0 < yfov < pi, znear > 0, zfar > znear");
    }
    out.yfov = float(p.yfov);
    out.znear = float(p.znear);
    out.zfar = float(p.zfar);
  }
  out.position = glm::vec3(world[3]);
  out.forward = unit(-column(world, 2), glm::vec3(0.0f, 0.0f, -1.0f));
  out.up = unit(column(world, 1), glm::vec3(0.0f, 1.0f, 0.0f));
  return out;
}

}  // namespace

void readLightsAndCameras(const tinygltf::Model& model, const std::string& path, ModelData& out) {
  const std::vector<glm::dmat4> world = worldMatrices(model);
  for (int index : drawOrder(model)) {
    const tinygltf::Node& node = model.nodes[std::size_t(index)];
    const int light = nodeLight(node, path, index);
    if (light >= int(model.lights.size())) {
      throw Error(path, "nodes[" + std::to_string(index) + "].extensions." + kExtension +
                            ".light: " + std::to_string(light) + " is out of range (" +
                            std::to_string(model.lights.size()) + " lights)");
    }
    if (light >= 0) {
      out.lights.push_back(
          readLight(model, light, node, index, world[std::size_t(index)], path, out.warnings));
    }
    if (node.camera >= 0) {
      out.cameras.push_back(readCamera(model, node.camera, node, world[std::size_t(index)], path));
    }
  }
}

}  // namespace phong::gltf
