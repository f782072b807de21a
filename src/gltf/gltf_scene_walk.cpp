#include "gltf/gltf_scene_walk.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gltf/gltf_validate.h"
#include "util/error.h"
#include "util/memory.h"

namespace phong::gltf {
namespace {

using tinygltf::Model;

// A degenerate triangle or a singular transform has no direction to light; any unit normal keeps
// NaN out of the shader.
glm::vec3 unitOrZ(const glm::dvec3& v) {
  const double length = glm::length(v);
  return length > 0.0 && std::isfinite(length) ? glm::vec3(v / length) : glm::vec3(0, 0, 1);
}

glm::dmat4 localTransform(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) return glm::make_mat4(node.matrix.data());  // column-major
  glm::dmat4 transform(1.0);
  if (node.translation.size() == 3) {
    transform = glm::translate(transform, glm::make_vec3(node.translation.data()));
  }
  if (node.rotation.size() == 4) {
    const auto& q = node.rotation;  // glTF stores x, y, z, w
    transform *= glm::mat4_cast(glm::normalize(glm::dquat(q[3], q[0], q[1], q[2])));
  }
  if (node.scale.size() == 3) transform = glm::scale(transform, glm::make_vec3(node.scale.data()));
  return transform;
}

// The hierarchy was validated: each node lies below exactly one root.
std::vector<int> parents(const Model& model) {
  std::vector<int> parent(model.nodes.size(), -1);
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    for (int child : model.nodes[i].children) parent[child] = int(i);
  }
  return parent;
}

}  // namespace

std::vector<glm::dmat4> worldMatrices(const Model& model) {
  const std::vector<int> parent = parents(model);
  std::vector<glm::dmat4> world(model.nodes.size(), glm::dmat4(1.0));
  std::vector<int> stack;
  for (std::size_t i = 0; i < parent.size(); ++i) {
    if (parent[i] == -1) stack.push_back(int(i));
  }
  while (!stack.empty()) {
    const int node = stack.back();
    stack.pop_back();
    const glm::dmat4 above = parent[node] == -1 ? glm::dmat4(1.0) : world[parent[node]];
    world[node] = above * localTransform(model.nodes[node]);
    for (int child : model.nodes[node].children) stack.push_back(child);
  }
  return world;
}

// The drawn nodes depth-first in file order, so that primitives come out in a stable order.
std::vector<int> drawOrder(const Model& model) {
  std::vector<int> order;
  std::vector<int> stack = drawnRoots(model);
  std::reverse(stack.begin(), stack.end());
  while (!stack.empty()) {
    const int node = stack.back();
    stack.pop_back();
    order.push_back(node);
    const std::vector<int>& children = model.nodes[node].children;
    stack.insert(stack.end(), children.rbegin(), children.rend());
  }
  return order;
}

namespace {

// Why a joint matrix cannot place a mesh, or "" when it can.
std::string unusable(const glm::dmat4& m) {
  double largest = 0.0;
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (!std::isfinite(m[c][r])) return "a value that is not finite";
      largest = std::max(largest, std::abs(m[c][r]));
    }
  }
  const double determinant = std::abs(glm::determinant(glm::dmat3(m)));
  char text[96];
  if (largest > 1e6) {
    std::snprintf(text, sizeof text, "a value of %.3g", largest);
    return text;
  }
  if (determinant < 1e-12 || determinant > 1e12) {
    std::snprintf(text, sizeof text, "a scale (determinant) of %.3g", determinant);
    return text;
  }
  return "";
}

}  // namespace

std::optional<glm::dmat4> skinPlacement(const Model& model, int index,
                                        const std::vector<glm::dmat4>& world,
                                        const std::string& path,
                                        std::vector<std::string>& warnings) {
  const tinygltf::Skin& skin = model.skins[index];
  std::vector<float> inverse_binds;
  if (skin.inverseBindMatrices != -1) {
    inverse_binds = readFloats(model, skin.inverseBindMatrices, path);
  }
  const auto joint_matrix = [&](std::size_t j) {
    const glm::dmat4 inverse_bind = inverse_binds.empty()
                                        ? glm::dmat4(1.0)
                                        : glm::dmat4(glm::make_mat4(&inverse_binds[16 * j]));
    return world[skin.joints[j]] * inverse_bind;
  };
  const glm::dmat4 placement = joint_matrix(0);
  if (const std::string why = unusable(placement); !why.empty()) {
    warnings.push_back(
        "skins[" + std::to_string(index) + "]" +
        (inverse_binds.empty() ? std::string(".joints[0]") : ".inverseBindMatrices[0]") +
        ": joint 0's matrix has " + why +
        ": the skin is left out, its meshes drawn where their nodes stand");
    return std::nullopt;
  }
  for (std::size_t j = 1; j < skin.joints.size(); ++j) {
    const glm::dmat4 other = joint_matrix(j);
    double difference = 0.0, size = 1.0;
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) {
        difference = std::max(difference, std::abs(other[c][r] - placement[c][r]));
        size = std::max(size, std::abs(placement[c][r]));
      }
    }
    if (difference > 1e-4 * size) {
      warnings.push_back("skins[" + std::to_string(index) +
                         "]: not applied (no skinning), and the rest pose is not the bind pose: "
                         "its meshes drawn rigidly with joint 0");
      return placement;
    }
  }
  warnings.push_back("skins[" + std::to_string(index) +
                     "]: not applied (no skinning): its meshes drawn rigidly, in the bind pose, "
                     "which is their rest pose");
  return placement;
}

BakedPrimitive bake(const MeshPrimitive& local, const glm::dmat4& world, const std::string& name,
                    const std::string& path) {
  const glm::dmat3 linear(world);
  const glm::dmat3 normal_matrix = glm::inverseTranspose(linear);
  // A mirroring transform turns counter-clockwise faces clockwise (§3.7.2.1); baked, they must
  // be turned back. Otherwise the triangles are read where they are.
  const bool mirrored = glm::determinant(linear) < 0.0;
  std::vector<std::uint32_t> turned;
  if (mirrored) {
    turned = local.triangles;
    for (std::size_t t = 0; t + 2 < turned.size(); t += 3) std::swap(turned[t + 1], turned[t + 2]);
  }
  const std::vector<std::uint32_t>& triangles = mirrored ? turned : local.triangles;
  BakedPrimitive baked;
  PrimitiveData& out = baked.primitive;
  out.material = local.material;
  out.has_texcoords = local.texcoords != nullptr;
  // Most models place their meshes with no transform: then a position is copied as it is (the
  // product by the identity is exact), which on a million-triangle model is most of the bake.
  const bool identity = world == glm::dmat4(1.0);
  const auto vertex = [&](std::uint32_t i) {
    Vertex v;
    const float* p = &(*local.positions)[3 * std::size_t(i)];
    v.position =
        identity ? glm::make_vec3(p) : glm::vec3(world * glm::dvec4(p[0], p[1], p[2], 1.0));
    if (!std::isfinite(v.position.x) || !std::isfinite(v.position.y) ||
        !std::isfinite(v.position.z)) {
      throw Error(path, name + ": node transform makes positions non-finite");
    }
    if (local.normals) {
      const float* n = &(*local.normals)[3 * std::size_t(i)];
      const glm::dvec3 normal(n[0], n[1], n[2]);
      v.normal = unitOrZ(identity ? normal : normal_matrix * normal);
    }
    if (out.has_texcoords) v.texcoord = glm::make_vec2(&(*local.texcoords)[2 * std::size_t(i)]);
    return v;
  };
  // Only the vertices the triangles use, in file order (primitives often share one big
  // accessor), each placed once.
  std::vector<Vertex> placed;
  reserveLarge(placed, local.vertices.size());
  for (std::uint32_t i : local.vertices) placed.push_back(vertex(i));
  // Over the vertices placed once: the flat expansion below only repeats them.
  if (!placed.empty()) baked.bounds = {placed.front().position, placed.front().position};
  for (const Vertex& v : placed) {
    baked.bounds.min = glm::min(baked.bounds.min, v.position);
    baked.bounds.max = glm::max(baked.bounds.max, v.position);
  }
  if (local.normals) {
    out.vertices = std::move(placed);
    out.indices = mirrored ? std::move(turned) : triangles;
    return baked;
  }
  // No normals: each triangle gets its own three vertices and its face normal (flat shading).
  reserveLarge(out.vertices, triangles.size());
  // The second half of the vertices' pages is mapped on another thread while this one fills
  // the first: on a million triangles the kernel's zeroing of fresh pages is most of the bake.
  const std::size_t half = triangles.size() / 2;
  const PopulateInBackground second_half(out.vertices.data() + half,
                                         (triangles.size() - half) * sizeof(Vertex));
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
    Vertex a = placed[triangles[t]], b = placed[triangles[t + 1]], c = placed[triangles[t + 2]];
    a.normal = b.normal = c.normal = unitOrZ(
        glm::cross(glm::dvec3(b.position - a.position), glm::dvec3(c.position - a.position)));
    out.vertices.push_back(a);
    out.vertices.push_back(b);
    out.vertices.push_back(c);
  }
  return baked;  // no indices: three by three
}

}  // namespace phong::gltf
