#include "gltf/gltf_accessors.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <type_traits>

#include "gltf/gltf_element_names.h"
#include "gltf/gltf_validate.h"
#include "util/error.h"
#include "util/memory.h"

namespace phong::gltf {
namespace {

using tinygltf::Accessor;
using tinygltf::Model;

// Every range read here was proven by validateModel(); the data-dependent checks are made as the
// values are read.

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
  const std::size_t component = elementSize(accessor) / width;
  const int type = accessor.componentType;
  // Without a bufferView the accessor is all zeros, perhaps patched by its sparse part (§3.6.2.3).
  std::vector<T> values;
  reserveLarge(values, accessor.count * width);
  if (accessor.bufferView != -1) {
    const std::uint8_t* base = viewData(model, accessor.bufferView, accessor.byteOffset);
    const std::size_t stride = model.bufferViews[accessor.bufferView].byteStride != 0
                                   ? model.bufferViews[accessor.bufferView].byteStride
                                   : width * component;
    // Floats read as floats, unsigned ints as unsigned ints, packed: the bytes are the values
    // (readComponent's round trip through double is exact for both), copied in one go.
    const bool same_type =
        (std::is_same_v<T, float> && type == TINYGLTF_COMPONENT_TYPE_FLOAT) ||
        (std::is_same_v<T, std::uint32_t> && type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
    if (same_type && component == sizeof(T) && stride == width * component) {
      values.resize(accessor.count * width);
      std::memcpy(values.data(), base, values.size() * sizeof(T));
    } else {
      for (std::size_t i = 0; i < accessor.count; ++i) {
        for (std::size_t c = 0; c < width; ++c) {
          values.push_back(
              T(readComponent(base + i * stride + c * component, type, accessor.normalized)));
        }
      }
    }
  } else {
    values.resize(accessor.count * width, T(0));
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

const char* modeName(int mode) {
  static const char* const kNames[] = {"POINTS",    "LINES",          "LINE_LOOP",   "LINE_STRIP",
                                       "TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
  return kNames[mode];
}

// Exactly the triangles of glTF 2.0 §3.7.2.1, winding included.
std::vector<std::uint32_t> triangleList(std::vector<std::uint32_t> v, int mode) {
  if (mode == TINYGLTF_MODE_TRIANGLES) return v;  // moved, not copied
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

// Renumbers `triangles` (accessor vertices) to index the vertices they use, which it returns in
// ascending order. Once per primitive, in time that grows with its triangles rather than with the
// accessor: a table over the accessor where that is small beside them, a sorted search otherwise.
std::vector<std::uint32_t> compact(std::vector<std::uint32_t>& triangles,
                                   std::size_t vertex_count) {
  std::vector<std::uint32_t> used;
  if (vertex_count <= 8 * triangles.size()) {
    constexpr std::uint32_t kUnused = UINT32_MAX;
    std::vector<std::uint32_t> remap(vertex_count, kUnused);
    for (std::uint32_t i : triangles) remap[i] = 0;
    for (std::size_t i = 0; i < remap.size(); ++i) {
      if (remap[i] == kUnused) continue;
      remap[i] = std::uint32_t(used.size());
      used.push_back(std::uint32_t(i));
    }
    for (std::uint32_t& i : triangles) i = remap[i];
    return used;
  }
  used = triangles;
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  for (std::uint32_t& i : triangles) {
    i = std::uint32_t(std::lower_bound(used.begin(), used.end(), i) - used.begin());
  }
  return used;
}

}  // namespace

std::vector<float> readFloats(const Model& model, int index, const std::string& path) {
  std::vector<float> values = readAccessor<float>(model, index, path);
  checkFinite(values, index, path);
  return values;
}

Floats AttributeCache::get(int accessor) {
  if (accessor == -1) return nullptr;
  Floats& values = values_[accessor];
  if (!values) values = std::make_shared<std::vector<float>>(readFloats(model_, accessor, path_));
  return values;
}

MeshPrimitive readPrimitive(const Model& model, int mesh, int index, AttributeCache& attributes,
                            const std::string& path, std::vector<std::string>& warnings) {
  const tinygltf::Primitive& primitive = model.meshes[mesh].primitives[index];
  const std::string name = primitiveName(mesh, index);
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
    checkIndexValues(indices, vertex_count, name, path);
  } else {
    indices.resize(vertex_count);
    std::iota(indices.begin(), indices.end(), 0u);
  }
  out.triangles = triangleList(std::move(indices), primitive.mode);
  if (out.triangles.empty()) {
    warnings.push_back(name + ": skipped (no complete triangle)");
    return out;
  }
  out.vertices = compact(out.triangles, vertex_count);
  out.material = primitive.material;
  out.drawn = true;
  return out;
}

}  // namespace phong::gltf
