#include "assets/gltf_loader.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <numeric>
#include <utility>

#include <tiny_gltf.h>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "assets/gltf_validate.h"
#include "util/error.h"

namespace phong {
namespace {

using tinygltf::Accessor;
using tinygltf::Model;

// --- accessors: every range read here was proven by gltf::validateModel --------------------------

double readComponent(const std::uint8_t* bytes, int type, bool normalized) {
  // Normalised integers map to [0, 1] or [-1, 1] as glTF 2.0 §3.11 specifies.
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const auto value = static_cast<std::int8_t>(bytes[0]);
      return normalized ? std::max(value / 127.0, -1.0) : value;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalized ? bytes[0] / 255.0 : bytes[0];
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t value;
      std::memcpy(&value, bytes, sizeof value);
      return normalized ? std::max(value / 32767.0, -1.0) : value;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t value;
      std::memcpy(&value, bytes, sizeof value);
      return normalized ? value / 65535.0 : value;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t value;
      std::memcpy(&value, bytes, sizeof value);
      return value;
    }
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float value;
      std::memcpy(&value, bytes, sizeof value);
      return value;
    }
    default:
      return 0.0;
  }
}

const std::uint8_t* viewData(const Model& model, int view_index, std::size_t offset) {
  const tinygltf::BufferView& view = model.bufferViews[view_index];
  return model.buffers[view.buffer].data.data() + view.byteOffset + offset;
}

// One value per component. Attributes and indices are never matrices, so there is no padding.
template <class T>
std::vector<T> readAccessor(const Model& model, int index, const std::string& path) {
  const Accessor& accessor = model.accessors[index];
  const std::size_t width = tinygltf::GetNumComponentsInType(std::uint32_t(accessor.type));
  const std::size_t component = gltf::elementSize(accessor) / width;
  const int type = accessor.componentType;
  // Without a bufferView the accessor is all zeros, perhaps patched by its sparse part (§3.6.2.3).
  std::vector<T> values(accessor.count * width, T(0));
  if (accessor.bufferView != -1) {
    const std::uint8_t* base = viewData(model, accessor.bufferView, accessor.byteOffset);
    const std::size_t stride = model.bufferViews[accessor.bufferView].byteStride != 0
                                   ? model.bufferViews[accessor.bufferView].byteStride
                                   : width * component;
    for (std::size_t i = 0; i < accessor.count; ++i) {
      for (std::size_t c = 0; c < width; ++c) {
        values[i * width + c] =
            T(readComponent(base + i * stride + c * component, type, accessor.normalized));
      }
    }
  }
  if (!accessor.sparse.isSparse) return values;
  const auto& sparse = accessor.sparse;
  const std::size_t index_size =
      tinygltf::GetComponentSizeInBytes(std::uint32_t(sparse.indices.componentType));
  const std::uint8_t* indices =
      viewData(model, sparse.indices.bufferView, sparse.indices.byteOffset);
  const std::uint8_t* patch = viewData(model, sparse.values.bufferView, sparse.values.byteOffset);
  std::uint64_t previous = 0;
  for (std::size_t k = 0; k < std::size_t(sparse.count); ++k) {
    const auto target =
        std::uint64_t(readComponent(indices + k * index_size, sparse.indices.componentType, false));
    if (target >= accessor.count || (k > 0 && target <= previous)) {
      throw Error(path, "accessors[" + std::to_string(index) + "].sparse: index " +
                            std::to_string(target) + " (at " + std::to_string(k) +
                            ") is out of range or not increasing");
    }
    previous = target;
    for (std::size_t c = 0; c < width; ++c) {
      values[target * width + c] =
          T(readComponent(patch + (k * width + c) * component, type, accessor.normalized));
    }
  }
  return values;
}

std::vector<float> readFloats(const Model& model, int index, const std::string& path) {
  std::vector<float> values = readAccessor<float>(model, index, path);
  gltf::checkFinite(values, index, path);
  return values;
}

using Floats = std::shared_ptr<const std::vector<float>>;

// Primitives often share one large vertex accessor: it is read once.
class AttributeCache {
 public:
  AttributeCache(const Model& model, const std::string& path) : model_(model), path_(path) {}

  Floats get(int accessor) {
    if (accessor == -1) return nullptr;
    Floats& values = values_[accessor];
    if (!values) values = std::make_shared<std::vector<float>>(readFloats(model_, accessor, path_));
    return values;
  }

 private:
  const Model& model_;
  const std::string& path_;
  std::map<int, Floats> values_;
};

// --- primitives ----------------------------------------------------------------------------------

const char* modeName(int mode) {
  static const char* const kNames[] = {"POINTS",    "LINES",          "LINE_LOOP",   "LINE_STRIP",
                                       "TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
  return kNames[mode];
}

// Exactly the triangles of glTF 2.0 §3.7.2.1, winding included.
std::vector<std::uint32_t> triangleList(const std::vector<std::uint32_t>& v, int mode) {
  if (mode == TINYGLTF_MODE_TRIANGLES) return v;
  std::vector<std::uint32_t> out;
  if (v.size() < 3) return out;
  out.reserve(3 * (v.size() - 2));
  for (std::size_t i = 0; i + 2 < v.size(); ++i) {
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      out.insert(out.end(), {v[i], v[i + 1 + i % 2], v[i + 2 - i % 2]});
    } else {
      out.insert(out.end(), {v[i + 1], v[i + 2], v[0]});
    }
  }
  return out;
}

// One glTF primitive, read and triangulated once however many nodes instance it; mesh space.
struct MeshPrimitive {
  bool drawn = false;
  Floats positions;  // xyz per vertex
  Floats normals;    // xyz per vertex, or null
  Floats texcoords;  // uv per vertex, or null
  std::vector<std::uint32_t> triangles;
  int material = -1;
};

MeshPrimitive readPrimitive(const Model& model, int mesh, int index, AttributeCache& attributes,
                            const std::string& path, std::vector<std::string>& warnings) {
  const tinygltf::Primitive& primitive = model.meshes[mesh].primitives[index];
  const std::string name = gltf::primitiveName(mesh, index);
  MeshPrimitive out;
  if (primitive.mode < TINYGLTF_MODE_TRIANGLES) {
    warnings.push_back(name + ": " + modeName(primitive.mode) +
                       " skipped (only triangles are drawn)");
    return out;
  }
  const auto attribute = [&](const char* semantic) {
    const auto found = primitive.attributes.find(semantic);
    return found == primitive.attributes.end() ? -1 : found->second;
  };
  out.positions = attributes.get(attribute("POSITION"));
  out.normals = attributes.get(attribute("NORMAL"));
  out.texcoords = attributes.get(attribute("TEXCOORD_0"));
  const std::size_t vertex_count = out.positions->size() / 3;
  std::vector<std::uint32_t> indices;
  if (primitive.indices != -1) {
    indices = readAccessor<std::uint32_t>(model, primitive.indices, path);
    gltf::checkIndexValues(indices, vertex_count, name, path);
  } else {
    indices.resize(vertex_count);
    std::iota(indices.begin(), indices.end(), 0u);
  }
  out.triangles = triangleList(indices, primitive.mode);
  if (out.triangles.empty()) {
    warnings.push_back(name + ": skipped (no complete triangle)");
    return out;
  }
  out.material = primitive.material;
  out.drawn = true;
  return out;
}

// A degenerate triangle or a singular transform has no direction to light; any unit normal keeps
// NaN out of the shader.
glm::vec3 unitOrZ(const glm::dvec3& v) {
  const double length = glm::length(v);
  return length > 0.0 && std::isfinite(length) ? glm::vec3(v / length) : glm::vec3(0, 0, 1);
}

PrimitiveData bake(const MeshPrimitive& local, const glm::dmat4& world, const std::string& name,
                   const std::string& path) {
  const glm::dmat3 linear(world);
  const glm::dmat3 normal_matrix = glm::inverseTranspose(linear);
  std::vector<std::uint32_t> triangles = local.triangles;
  // A mirroring transform turns counter-clockwise faces clockwise (§3.7.2.1); baked, they must
  // be turned back.
  if (glm::determinant(linear) < 0.0) {
    for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
      std::swap(triangles[t + 1], triangles[t + 2]);
    }
  }
  PrimitiveData out;
  out.material = local.material;
  out.has_texcoords = local.texcoords != nullptr;
  const auto vertex = [&](std::uint32_t i) {
    Vertex v;
    const float* p = &(*local.positions)[3 * std::size_t(i)];
    v.position = glm::vec3(world * glm::dvec4(p[0], p[1], p[2], 1.0));
    if (!std::isfinite(v.position.x) || !std::isfinite(v.position.y) ||
        !std::isfinite(v.position.z)) {
      throw Error(path, name + ": node transform makes positions non-finite");
    }
    if (local.normals) {
      const float* n = &(*local.normals)[3 * std::size_t(i)];
      v.normal = unitOrZ(normal_matrix * glm::dvec3(n[0], n[1], n[2]));
    }
    if (out.has_texcoords) v.texcoord = glm::make_vec2(&(*local.texcoords)[2 * std::size_t(i)]);
    return v;
  };
  if (local.normals) {
    // Only the vertices the triangles use, in file order: primitives often share one big accessor.
    constexpr std::uint32_t kUnused = UINT32_MAX;
    std::vector<std::uint32_t> remap(local.positions->size() / 3, kUnused);
    for (std::uint32_t i : triangles) remap[i] = 0;
    std::uint32_t next = 0;
    for (std::size_t i = 0; i < remap.size(); ++i) {
      if (remap[i] == kUnused) continue;
      remap[i] = next++;
      out.vertices.push_back(vertex(std::uint32_t(i)));
    }
    out.indices.reserve(triangles.size());
    for (std::uint32_t i : triangles) out.indices.push_back(remap[i]);
    return out;
  }
  // No normals: each triangle gets its own three vertices and its face normal (flat shading).
  out.vertices.reserve(triangles.size());
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
    Vertex a = vertex(triangles[t]), b = vertex(triangles[t + 1]), c = vertex(triangles[t + 2]);
    a.normal = b.normal = c.normal = unitOrZ(
        glm::cross(glm::dvec3(b.position - a.position), glm::dvec3(c.position - a.position)));
    out.vertices.insert(out.vertices.end(), {a, b, c});
  }
  out.indices.resize(out.vertices.size());
  std::iota(out.indices.begin(), out.indices.end(), 0u);
  return out;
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

// --- the node hierarchy (validated: each node lies below exactly one root) -----------------------

std::vector<int> parents(const Model& model) {
  std::vector<int> parent(model.nodes.size(), -1);
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    for (int child : model.nodes[i].children) parent[child] = int(i);
  }
  return parent;
}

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
  std::vector<int> stack = gltf::drawnRoots(model);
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

// A skinned mesh ignores its node's transform (glTF 2.0 §3.7.3.3): its joints place it. In the
// bind pose every joint matrix (joint world × inverse bind) is the same rigid transform, and that
// is what this returns; a rest pose other than the bind pose would need real skinning.
glm::dmat4 skinPlacement(const Model& model, int index, const std::vector<glm::dmat4>& world,
                         const std::string& path, std::vector<std::string>& warnings) {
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
                         "]: the rest pose is not the bind pose; drawn rigidly with joint 0");
      break;
    }
  }
  return placement;
}

// --- the file ------------------------------------------------------------------------------------

std::vector<std::uint8_t> readModelFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw Error(path, std::string("cannot open: ") + std::strerror(errno));
  const std::streamoff size = in.tellg();
  if (size < 0) throw Error(path, "cannot read (not a regular file?)");
  if (std::uint64_t(size) > gltf::kMaxFileBytes) {
    throw Error(path, "larger than " + std::to_string(gltf::kMaxFileBytes >> 20) + " MiB");
  }
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), size)) throw Error(path, "cannot read");
  return bytes;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(begin, end - begin);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) out.push_back(std::move(line));
    begin = end + 1;
  }
  return out;
}

Model parse(const std::string& path, std::vector<std::string>& warnings) {
  const std::vector<std::uint8_t> file = readModelFile(path);
  const bool binary = file.size() >= 4 && std::memcmp(file.data(), "glTF", 4) == 0;
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".glb" && !binary) throw Error(path, "not a binary glTF (no 'glTF' magic)");
  gltf::GlbLayout glb;
  if (binary) glb = gltf::checkGlbContainer(file, path);
  const auto* text = reinterpret_cast<const char*>(file.data());
  gltf::checkDocument(binary ? std::string_view(text + glb.json_offset, glb.json_size)
                             : std::string_view(text, file.size()),
                      path);

  Model model;
  gltf::LoadContext context;
  context.folder = std::filesystem::absolute(path).parent_path().lexically_normal().string();
  context.model = &model;
  tinygltf::TinyGLTF parser;
  parser.SetFsCallbacks(gltf::confinedFileSystem(context));
  parser.SetImageLoader(&gltf::loadImage, &context);
  std::string err, warn;
  bool parsed = false;
  try {
    parsed = binary ? parser.LoadBinaryFromMemory(&model, &err, &warn, file.data(),
                                                  unsigned(glb.glb_size), context.folder)
                    : parser.LoadASCIIFromString(&model, &err, &warn, text, unsigned(file.size()),
                                                 context.folder);
  } catch (const std::exception& e) {  // e.g. std::out_of_range on an empty image data URI
    throw Error(path, std::string("tinygltf failed: ") + e.what());
  }
  if (!context.refused.empty()) throw Error(path, context.refused);
  const std::vector<std::string> errors = lines(err);
  if (!parsed) throw Error(path, errors.empty() ? "tinygltf could not parse the file" : errors[0]);
  for (const std::string& line : lines(warn)) warnings.push_back("tinygltf: " + line);
  for (const std::string& line : errors) warnings.push_back("tinygltf: " + line);
  return model;
}

}  // namespace

ModelData loadGltf(const std::string& path) {
  ModelData out;
  Model model = parse(path, out.warnings);
  gltf::validateModel(model, path);
  for (const std::string& extension : model.extensionsUsed) {
    out.warnings.push_back("extension " + extension + " is ignored");
  }
  if (!model.animations.empty()) out.warnings.push_back("animations are ignored (rest pose)");

  const std::vector<glm::dmat4> world = worldMatrices(model);
  std::map<int, glm::dmat4> skins;
  AttributeCache attributes(model, path);
  std::map<std::pair<int, int>, MeshPrimitive> cache;
  bool morphed = false;
  for (int index : drawOrder(model)) {
    const tinygltf::Node& node = model.nodes[index];
    if (node.mesh == -1) continue;
    glm::dmat4 placement = world[index];
    if (node.skin != -1) {
      auto skin = skins.find(node.skin);
      if (skin == skins.end()) {
        skin = skins.emplace(node.skin, skinPlacement(model, node.skin, world, path, out.warnings))
                   .first;
      }
      placement = skin->second;
    }
    const auto& primitives = model.meshes[node.mesh].primitives;
    for (int p = 0; p < int(primitives.size()); ++p) {
      morphed = morphed || !primitives[p].targets.empty();
      const auto key = std::make_pair(node.mesh, p);
      auto cached = cache.find(key);
      if (cached == cache.end()) {
        cached =
            cache.emplace(key, readPrimitive(model, node.mesh, p, attributes, path, out.warnings))
                .first;
      }
      if (!cached->second.drawn) continue;
      out.primitives.push_back(
          bake(cached->second, placement, gltf::primitiveName(node.mesh, p), path));
    }
  }
  if (!skins.empty()) out.warnings.push_back("skins are ignored (drawn in the bind pose)");
  if (morphed) out.warnings.push_back("morph targets are ignored (base geometry)");
  if (out.primitives.empty()) throw Error(path, "no triangle primitives in the drawn scene");

  bool first = true;
  for (const PrimitiveData& primitive : out.primitives) {
    for (const Vertex& vertex : primitive.vertices) {
      out.bounds.min = first ? vertex.position : glm::min(out.bounds.min, vertex.position);
      out.bounds.max = first ? vertex.position : glm::max(out.bounds.max, vertex.position);
      first = false;
    }
  }
  gltf::convertMaterials(model, out);
  return out;
}

}  // namespace phong
