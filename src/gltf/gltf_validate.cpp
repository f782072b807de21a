#include "gltf/gltf_validate.h"

#include <cmath>
#include <initializer_list>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include "gltf/gltf_element_names.h"
#include "gltf/gltf_limits.h"
#include "gltf/gltf_validate_parts.h"
#include "util/error.h"

namespace phong::gltf {
namespace {

// A sparse accessor's byteOffset is an int in tinygltf 2.7 (Debian 12) and a size_t in 2.9
// (Debian 13): negative only where it can be.
template <typename Offset>
bool negative(Offset offset) {
  if constexpr (std::is_signed_v<Offset>) {
    return offset < 0;
  } else {
    return false;
  }
}

using tinygltf::Accessor;
using tinygltf::Model;

// "begin..end", where end may lie beyond 64 bits: offsets in the file are unsigned 64-bit JSON.
std::string range(std::uint64_t begin, bool end_fits, std::uint64_t end) {
  return std::to_string(begin) + ".." + (end_fits ? std::to_string(end) : "(beyond 2^64)");
}

// Buffers, accessors, meshes, materials and textures: every range and type the conversion reads.
class DataValidator : public ModelChecker {
 public:
  using ModelChecker::ModelChecker;

  void checkBufferViews() const {
    for (std::size_t i = 0; i < model_.bufferViews.size(); ++i) {
      const tinygltf::BufferView& view = model_.bufferViews[i];
      const std::string element = elementName("bufferViews", i);
      checkRef(view.buffer, model_.buffers.size(), element, "buffer", "buffers", false);
      if (view.byteLength == 0) fail(element, "byteLength is 0");
      const std::uint64_t buffer_size = model_.buffers[view.buffer].data.size();
      std::uint64_t end = 0;
      const bool fits = !__builtin_add_overflow(view.byteOffset, view.byteLength, &end);
      if (!fits || end > buffer_size) {
        fail(element, "range " + range(view.byteOffset, fits, end) + " exceeds buffer " +
                          std::to_string(view.buffer) + " (length " + std::to_string(buffer_size) +
                          ")");
      }
      if (view.byteStride != 0 &&
          (view.byteStride < 4 || view.byteStride > 252 || view.byteStride % 4 != 0)) {
        fail(element,
             "byteStride " + std::to_string(view.byteStride) + " is not a multiple of 4 in 4..252");
      }
    }
  }

  void checkAccessors() const {
    for (std::size_t i = 0; i < model_.accessors.size(); ++i) {
      const Accessor& accessor = model_.accessors[i];
      const std::string element = elementName("accessors", i);
      const int type = accessor.componentType;
      if (type != kByte && type != kUnsignedByte && type != kShort && type != kUnsignedShort &&
          type != kUnsignedInt && type != kFloat) {
        fail(element, "invalid componentType " + std::to_string(type));
      }
      if (tinygltf::GetNumComponentsInType(std::uint32_t(accessor.type)) <= 0) {
        fail(element, "invalid type " + std::to_string(accessor.type));
      }
      if (accessor.count == 0) fail(element, "count is 0");
      // Also bounds accessors without a bufferView, which stand for count zeros.
      if (accessor.count > kMaxVertices) {
        fail(element, "count " + std::to_string(accessor.count) + " exceeds the limit of " +
                          std::to_string(kMaxVertices));
      }
      if (accessor.normalized && (type == kFloat || type == kUnsignedInt)) {
        fail(element, "normalized " + componentName(type) + " is not allowed");
      }
      const std::uint64_t size = elementSize(accessor);
      if (accessor.bufferView != -1) checkStridedRange(accessor, element, size);
      if (accessor.sparse.isSparse) checkSparse(accessor, element, size);
    }
  }

  void checkMeshes() const {
    for (std::size_t m = 0; m < model_.meshes.size(); ++m) {
      for (std::size_t p = 0; p < model_.meshes[m].primitives.size(); ++p) {
        checkPrimitive(model_.meshes[m].primitives[p], primitiveName(int(m), int(p)));
      }
    }
  }

  void checkMaterials() const {
    for (std::size_t i = 0; i < model_.materials.size(); ++i) {
      const tinygltf::Material& material = model_.materials[i];
      const std::string element = elementName("materials", i);
      const tinygltf::PbrMetallicRoughness& pbr = material.pbrMetallicRoughness;
      checkTextureInfo(element, "baseColorTexture", pbr.baseColorTexture.index);
      checkTextureInfo(element, "metallicRoughnessTexture", pbr.metallicRoughnessTexture.index);
      checkTextureInfo(element, "emissiveTexture", material.emissiveTexture.index);
      checkTextureInfo(element, "normalTexture", material.normalTexture.index);
      checkTextureInfo(element, "occlusionTexture", material.occlusionTexture.index);
      if (pbr.baseColorFactor.size() != 4 || !allFinite(pbr.baseColorFactor)) {
        fail(element, "baseColorFactor must be 4 finite numbers");
      }
      if (material.emissiveFactor.size() != 3 || !allFinite(material.emissiveFactor)) {
        fail(element, "emissiveFactor must be 3 finite numbers");
      }
    }
  }

  void checkTextures() const {
    for (std::size_t i = 0; i < model_.textures.size(); ++i) {
      const std::string element = elementName("textures", i);
      checkRef(model_.textures[i].source, model_.images.size(), element, "source", "images");
      checkRef(model_.textures[i].sampler, model_.samplers.size(), element, "sampler", "samplers");
    }
    for (std::size_t i = 0; i < model_.samplers.size(); ++i) {
      const tinygltf::Sampler& sampler = model_.samplers[i];
      const std::string element = elementName("samplers", i);
      const auto one_of = [&](int value, std::initializer_list<int> allowed, const char* name) {
        for (int ok : allowed) {
          if (value == ok) return;
        }
        fail(element, std::string("invalid ") + name + " " + std::to_string(value));
      };
      one_of(sampler.wrapS, {33071, 33648, 10497}, "wrapS");
      one_of(sampler.wrapT, {33071, 33648, 10497}, "wrapT");
      one_of(sampler.magFilter, {-1, 9728, 9729}, "magFilter");
      one_of(sampler.minFilter, {-1, 9728, 9729, 9984, 9985, 9986, 9987}, "minFilter");
    }
    for (std::size_t i = 0; i < model_.images.size(); ++i) {
      const tinygltf::Image& image = model_.images[i];
      checkRef(image.bufferView, model_.bufferViews.size(), elementName("images", i), "bufferView",
               "bufferViews");
      // tinygltf only warns when an external image cannot be read.
      if (image.image.empty()) {
        fail(elementName("images", i),
             "no image data" + (image.uri.empty()
                                    ? std::string()
                                    : " (uri " + printable(image.uri) + " not found)"));
      }
    }
  }

 private:
  // Tightly packed data: sparse indices and values ignore any byteStride.
  void checkPacked(const std::string& element, int view_index, std::uint64_t offset,
                   std::uint64_t count, std::uint64_t element_size) const {
    checkRef(view_index, model_.bufferViews.size(), element, "bufferView", "bufferViews", false);
    const std::uint64_t view_length = model_.bufferViews[view_index].byteLength;
    std::uint64_t bytes = 0, end = 0;
    const bool fits = !__builtin_mul_overflow(count, element_size, &bytes) &&
                      !__builtin_add_overflow(offset, bytes, &end);
    if (!fits || end > view_length) {
      fail(element, "range " + range(offset, fits, end) + " exceeds bufferView " +
                        std::to_string(view_index) + " (length " + std::to_string(view_length) +
                        ")");
    }
  }

  void checkStridedRange(const Accessor& accessor, const std::string& element,
                         std::uint64_t size) const {
    checkRef(accessor.bufferView, model_.bufferViews.size(), element, "bufferView", "bufferViews");
    const tinygltf::BufferView& view = model_.bufferViews[accessor.bufferView];
    const std::uint64_t component_size =
        tinygltf::GetComponentSizeInBytes(std::uint32_t(accessor.componentType));
    const std::uint64_t stride = view.byteStride != 0 ? view.byteStride : size;
    if (stride < size || stride % component_size != 0) {
      fail(element, "byteStride " + std::to_string(stride) + " of bufferView " +
                        std::to_string(accessor.bufferView) + " does not fit elements of " +
                        std::to_string(size) + " bytes");
    }
    std::uint64_t span = 0, end = 0;
    const bool fits = !__builtin_mul_overflow(stride, accessor.count - 1, &span) &&
                      !__builtin_add_overflow(span, size, &span) &&
                      !__builtin_add_overflow(accessor.byteOffset, span, &end);
    if (!fits || end > view.byteLength) {
      fail(element, "range " + range(accessor.byteOffset, fits, end) + " exceeds bufferView " +
                        std::to_string(accessor.bufferView) + " (length " +
                        std::to_string(view.byteLength) + ")");
    }
  }

  void checkSparse(const Accessor& accessor, const std::string& element, std::uint64_t size) const {
    const auto& sparse = accessor.sparse;
    const std::string where = element + ".sparse";
    if (sparse.count < 1 || std::uint64_t(sparse.count) > accessor.count) {
      fail(where, "count " + std::to_string(sparse.count) + " is outside 1.." +
                      std::to_string(accessor.count));
    }
    const int index_type = sparse.indices.componentType;
    if (index_type != kUnsignedByte && index_type != kUnsignedShort && index_type != kUnsignedInt) {
      fail(where, "indices must be unsigned byte, short or int, not " + componentName(index_type));
    }
    if (negative(sparse.indices.byteOffset) || negative(sparse.values.byteOffset)) {
      fail(where, "negative byteOffset");
    }
    checkPacked(where + ".indices", sparse.indices.bufferView,
                std::uint64_t(sparse.indices.byteOffset), std::uint64_t(sparse.count),
                tinygltf::GetComponentSizeInBytes(std::uint32_t(index_type)));
    checkPacked(where + ".values", sparse.values.bufferView,
                std::uint64_t(sparse.values.byteOffset), std::uint64_t(sparse.count), size);
  }

  void checkAttributeType(const std::string& element, const std::string& semantic, int index,
                          int type, bool allow_normalized_integers) const {
    const Accessor& accessor = model_.accessors[index];
    const int component = accessor.componentType;
    const bool float_ok = component == kFloat && !accessor.normalized;
    const bool integer_ok = allow_normalized_integers && accessor.normalized &&
                            (component == kUnsignedByte || component == kUnsignedShort);
    if (accessor.type != type || !(float_ok || integer_ok)) {
      fail(element, semantic + " accessor " + std::to_string(index) + " is " +
                        typeName(accessor.type) + " of " +
                        (accessor.normalized ? "normalized " : "") + componentName(component) +
                        ", expected " + typeName(type) + " of float" +
                        (allow_normalized_integers ? " or normalized unsigned byte/short" : ""));
    }
  }

  void checkPrimitive(const tinygltf::Primitive& primitive, const std::string& element) const {
    const std::size_t accessors = model_.accessors.size();
    if (primitive.mode < TINYGLTF_MODE_POINTS || primitive.mode > TINYGLTF_MODE_TRIANGLE_FAN) {
      fail(element, "invalid mode " + std::to_string(primitive.mode));
    }
    for (const auto& [semantic, index] : primitive.attributes) {
      checkRef(index, accessors, element, semantic + " accessor", "accessors", false);
    }
    for (std::size_t t = 0; t < primitive.targets.size(); ++t) {
      for (const auto& [semantic, index] : primitive.targets[t]) {
        checkRef(index, accessors, element + ".targets[" + std::to_string(t) + "]",
                 semantic + " accessor", "accessors", false);
      }
    }
    checkRef(primitive.material, model_.materials.size(), element, "material", "materials");
    const auto position = primitive.attributes.find("POSITION");
    if (position == primitive.attributes.end()) fail(element, "has no POSITION attribute");
    checkAttributeType(element, "POSITION", position->second, TINYGLTF_TYPE_VEC3, false);
    const auto normal = primitive.attributes.find("NORMAL");
    if (normal != primitive.attributes.end()) {
      checkAttributeType(element, "NORMAL", normal->second, TINYGLTF_TYPE_VEC3, false);
    }
    const auto texcoord = primitive.attributes.find("TEXCOORD_0");
    if (texcoord != primitive.attributes.end()) {
      checkAttributeType(element, "TEXCOORD_0", texcoord->second, TINYGLTF_TYPE_VEC2, true);
    }
    const std::size_t vertex_count = model_.accessors[position->second].count;
    for (const auto& [semantic, index] : primitive.attributes) {
      if (model_.accessors[index].count != vertex_count) {
        fail(element, semantic + " count " + std::to_string(model_.accessors[index].count) +
                          " differs from POSITION count " + std::to_string(vertex_count));
      }
    }
    std::size_t element_count = vertex_count;
    if (primitive.indices != -1) {
      checkRef(primitive.indices, accessors, element, "indices accessor", "accessors");
      const Accessor& indices = model_.accessors[primitive.indices];
      const int type = indices.componentType;
      if (indices.type != TINYGLTF_TYPE_SCALAR || indices.normalized ||
          (type != kUnsignedByte && type != kUnsignedShort && type != kUnsignedInt)) {
        fail(element, "indices accessor " + std::to_string(primitive.indices) + " is " +
                          typeName(indices.type) + " of " +
                          (indices.normalized ? "normalized " : "") + componentName(type) +
                          ", expected SCALAR of unsigned byte, short or int");
      }
      element_count = indices.count;
    }
    if (primitive.mode == TINYGLTF_MODE_TRIANGLES && element_count % 3 != 0) {
      fail(element,
           "TRIANGLES with " + std::to_string(element_count) + " vertices, not a multiple of 3");
    }
  }

  void checkTextureInfo(const std::string& element, const char* field, int index) const {
    checkRef(index, model_.textures.size(), element, std::string(field) + " index", "textures");
  }
};

}  // namespace

std::string componentName(int component_type) {
  static const char* const kNames[] = {"byte", "unsigned byte", "short", "unsigned short",
                                       "int",  "unsigned int",  "float"};
  if (component_type >= kByte && component_type <= kFloat) return kNames[component_type - kByte];
  return "component type " + std::to_string(component_type);
}

std::string typeName(int type) {
  static const std::map<int, const char*> kNames = {
      {TINYGLTF_TYPE_SCALAR, "SCALAR"}, {TINYGLTF_TYPE_VEC2, "VEC2"}, {TINYGLTF_TYPE_VEC3, "VEC3"},
      {TINYGLTF_TYPE_VEC4, "VEC4"},     {TINYGLTF_TYPE_MAT2, "MAT2"}, {TINYGLTF_TYPE_MAT3, "MAT3"},
      {TINYGLTF_TYPE_MAT4, "MAT4"}};
  const auto found = kNames.find(type);
  return found != kNames.end() ? found->second : "type " + std::to_string(type);
}

bool allFinite(const std::vector<double>& values) {
  for (double value : values) {
    if (!std::isfinite(value)) return false;
  }
  return true;
}

void validateModel(const Model& model, const std::string& path) {
  const DataValidator data(model, path);
  data.checkBufferViews();
  data.checkAccessors();
  data.checkMeshes();
  checkNodeGraph(model, path);
  data.checkMaterials();
  data.checkTextures();
  checkDrawBudget(model, path);
  checkReadBudget(model, path);
}

std::uint64_t elementSize(const Accessor& accessor) {
  const int component = tinygltf::GetComponentSizeInBytes(std::uint32_t(accessor.componentType));
  const int components = tinygltf::GetNumComponentsInType(std::uint32_t(accessor.type));
  if (component <= 0 || components <= 0) return 0;
  // Matrix columns start on 4-byte boundaries (glTF 2.0 §3.6.2.4).
  if (accessor.type == TINYGLTF_TYPE_MAT2 && component == 1) return 8;
  if (accessor.type == TINYGLTF_TYPE_MAT3 && component == 1) return 12;
  if (accessor.type == TINYGLTF_TYPE_MAT3 && component == 2) return 24;
  return std::uint64_t(component) * std::uint64_t(components);
}

void checkFinite(const std::vector<float>& values, int accessor, const std::string& path) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw Error(path, elementName("accessors", std::size_t(accessor)) + ": value " +
                            std::to_string(i) + " is not finite");
    }
  }
}

void checkIndexValues(const std::vector<std::uint32_t>& indices, std::size_t vertex_count,
                      const std::string& primitive, const std::string& path) {
  for (std::size_t i = 0; i < indices.size(); ++i) {
    if (indices[i] >= vertex_count) {
      throw Error(path, primitive + ": index " + std::to_string(indices[i]) + " (at " +
                            std::to_string(i) + ") is out of range (" +
                            std::to_string(vertex_count) + " vertices)");
    }
  }
}

}  // namespace phong::gltf
