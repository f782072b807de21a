#include "gltf/gltf_document_shape.h"

#include <climits>
#include <cmath>
#include <cstdint>
#include <vector>

#include "gltf/gltf_element_names.h"
#include "util/error.h"

namespace phong::gltf {
namespace {

using nlohmann::json;

enum class Kind {
  Index,   // a non-negative integer that fits tinygltf's int
  Count,   // a non-negative integer (byteLength, count...)
  Number,  // finite
  Bool,
  String,
  Strings,    // [string...]
  Numbers,    // [number...]
  Indices,    // [index...]
  Object,     // its members as listed
  Objects,    // [object...], each with its members as listed
  IndexMap,   // {name: index...}: a primitive's attributes, a morph target
  IndexMaps,  // [IndexMap...]
};

struct Member {
  const char* name;
  Kind kind;
  bool required = false;
  const std::vector<Member>* members = nullptr;  // of an Object, or of each of Objects
  std::size_t length = 0;                        // of Numbers, where glTF fixes it (0: any)
};

// glTF 2.0's schema, for the members tinygltf reads (extensions and extras are free).
const std::vector<Member> kTextureInfo{{"index", Kind::Index, true}, {"texCoord", Kind::Count}};
const std::vector<Member> kNormalTextureInfo{
    {"index", Kind::Index, true}, {"texCoord", Kind::Count}, {"scale", Kind::Number}};
const std::vector<Member> kOcclusionTextureInfo{
    {"index", Kind::Index, true}, {"texCoord", Kind::Count}, {"strength", Kind::Number}};
// tinygltf puts a base colour or emissive factor of another length aside, with a warning of its
// own, and draws the default: refused here, since the file's colour would not be drawn.
const std::vector<Member> kPbr{{"baseColorFactor", Kind::Numbers, false, nullptr, 4},
                               {"baseColorTexture", Kind::Object, false, &kTextureInfo},
                               {"metallicFactor", Kind::Number},
                               {"roughnessFactor", Kind::Number},
                               {"metallicRoughnessTexture", Kind::Object, false, &kTextureInfo}};
const std::vector<Member> kSparseIndices{{"bufferView", Kind::Index, true},
                                         {"byteOffset", Kind::Count},
                                         {"componentType", Kind::Count, true}};
const std::vector<Member> kSparseValues{{"bufferView", Kind::Index, true},
                                        {"byteOffset", Kind::Count}};
const std::vector<Member> kSparse{{"count", Kind::Count, true},
                                  {"indices", Kind::Object, true, &kSparseIndices},
                                  {"values", Kind::Object, true, &kSparseValues}};
const std::vector<Member> kChannelTarget{{"node", Kind::Index}, {"path", Kind::String, true}};
const std::vector<Member> kChannel{{"sampler", Kind::Index, true},
                                   {"target", Kind::Object, true, &kChannelTarget}};
const std::vector<Member> kAnimationSampler{
    {"input", Kind::Index, true}, {"interpolation", Kind::String}, {"output", Kind::Index, true}};
const std::vector<Member> kPerspective{{"aspectRatio", Kind::Number},
                                       {"yfov", Kind::Number, true},
                                       {"zfar", Kind::Number},
                                       {"znear", Kind::Number, true}};
const std::vector<Member> kOrthographic{{"xmag", Kind::Number, true},
                                        {"ymag", Kind::Number, true},
                                        {"zfar", Kind::Number, true},
                                        {"znear", Kind::Number, true}};
const std::vector<Member> kPrimitive{{"attributes", Kind::IndexMap, true},
                                     {"indices", Kind::Index},
                                     {"material", Kind::Index},
                                     {"mode", Kind::Count},
                                     {"targets", Kind::IndexMaps}};

const std::vector<Member> kAsset{{"version", Kind::String, true},
                                 {"minVersion", Kind::String},
                                 {"generator", Kind::String},
                                 {"copyright", Kind::String}};
const std::vector<Member> kAccessor{{"bufferView", Kind::Index},
                                    {"byteOffset", Kind::Count},
                                    {"componentType", Kind::Count, true},
                                    {"normalized", Kind::Bool},
                                    {"count", Kind::Count, true},
                                    {"type", Kind::String, true},
                                    {"max", Kind::Numbers},
                                    {"min", Kind::Numbers},
                                    {"sparse", Kind::Object, false, &kSparse}};
const std::vector<Member> kAnimation{{"channels", Kind::Objects, true, &kChannel},
                                     {"samplers", Kind::Objects, true, &kAnimationSampler}};
const std::vector<Member> kBuffer{{"uri", Kind::String}, {"byteLength", Kind::Count, true}};
const std::vector<Member> kBufferView{{"buffer", Kind::Index, true},
                                      {"byteOffset", Kind::Count},
                                      {"byteLength", Kind::Count, true},
                                      {"byteStride", Kind::Count},
                                      {"target", Kind::Count}};
const std::vector<Member> kCamera{{"type", Kind::String, true},
                                  {"perspective", Kind::Object, false, &kPerspective},
                                  {"orthographic", Kind::Object, false, &kOrthographic}};
const std::vector<Member> kImage{
    {"uri", Kind::String}, {"mimeType", Kind::String}, {"bufferView", Kind::Index}};
const std::vector<Member> kMaterial{
    {"pbrMetallicRoughness", Kind::Object, false, &kPbr},
    {"normalTexture", Kind::Object, false, &kNormalTextureInfo},
    {"occlusionTexture", Kind::Object, false, &kOcclusionTextureInfo},
    {"emissiveTexture", Kind::Object, false, &kTextureInfo},
    {"emissiveFactor", Kind::Numbers, false, nullptr, 3},
    {"alphaMode", Kind::String},
    {"alphaCutoff", Kind::Number},
    {"doubleSided", Kind::Bool}};
const std::vector<Member> kMesh{{"primitives", Kind::Objects, true, &kPrimitive},
                                {"weights", Kind::Numbers}};
const std::vector<Member> kNode{
    {"camera", Kind::Index},   {"children", Kind::Indices},    {"skin", Kind::Index},
    {"matrix", Kind::Numbers}, {"mesh", Kind::Index},          {"rotation", Kind::Numbers},
    {"scale", Kind::Numbers},  {"translation", Kind::Numbers}, {"weights", Kind::Numbers}};
const std::vector<Member> kSampler{{"magFilter", Kind::Count},
                                   {"minFilter", Kind::Count},
                                   {"wrapS", Kind::Count},
                                   {"wrapT", Kind::Count}};
const std::vector<Member> kScene{{"nodes", Kind::Indices}};
const std::vector<Member> kSkin{{"inverseBindMatrices", Kind::Index},
                                {"skeleton", Kind::Index},
                                {"joints", Kind::Indices, true}};
const std::vector<Member> kTexture{{"sampler", Kind::Index}, {"source", Kind::Index}};

const std::vector<Member> kDocument{{"asset", Kind::Object, true, &kAsset},
                                    {"scene", Kind::Index},
                                    {"extensionsUsed", Kind::Strings},
                                    {"extensionsRequired", Kind::Strings},
                                    {"accessors", Kind::Objects, false, &kAccessor},
                                    {"animations", Kind::Objects, false, &kAnimation},
                                    {"buffers", Kind::Objects, false, &kBuffer},
                                    {"bufferViews", Kind::Objects, false, &kBufferView},
                                    {"cameras", Kind::Objects, false, &kCamera},
                                    {"images", Kind::Objects, false, &kImage},
                                    {"materials", Kind::Objects, false, &kMaterial},
                                    {"meshes", Kind::Objects, false, &kMesh},
                                    {"nodes", Kind::Objects, false, &kNode},
                                    {"samplers", Kind::Objects, false, &kSampler},
                                    {"scenes", Kind::Objects, false, &kScene},
                                    {"skins", Kind::Objects, false, &kSkin},
                                    {"textures", Kind::Objects, false, &kTexture}};

const char* kindName(Kind kind) {
  switch (kind) {
    case Kind::Index:
      return "an index (an integer >= 0)";
    case Kind::Count:
      return "an integer >= 0";
    case Kind::Number:
      return "a number";
    case Kind::Bool:
      return "true or false";
    case Kind::String:
      return "a string";
    case Kind::Strings:
      return "an array of strings";
    case Kind::Numbers:
      return "an array of numbers";
    case Kind::Indices:
      return "an array of indices";
    case Kind::Object:
      return "an object";
    case Kind::Objects:
      return "an array of objects";
    case Kind::IndexMap:
      return "an object of indices";
    case Kind::IndexMaps:
      return "an array of objects of indices";
  }
  return "";
}

// The value as the file has it, short: "\"float\"", "1e+300", "an object".
std::string described(const json& value) {
  if (value.is_object()) return "an object";
  if (value.is_array()) return "an array";
  std::string text = value.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return printable(text, false);
}

std::string child(const std::string& element, const std::string& name) {
  return element.empty() ? name : element + "." + name;
}

class ShapeChecker {
 public:
  explicit ShapeChecker(const std::string& path) : path_(path) {}

  void members(const json& object, const std::vector<Member>& members,
               const std::string& element) const {
    for (const Member& member : members) {
      const auto it = object.find(member.name);
      if (it == object.end()) {
        if (member.required) {
          fail(element.empty() ? std::string(member.name) + " is missing (required)"
                               : element + ": " + member.name + " is missing (required)");
        }
        continue;
      }
      value(*it, member, child(element, member.name));
    }
  }

 private:
  [[noreturn]] void fail(const std::string& message) const { throw Error(path_, message); }

  [[noreturn]] void wrong(const json& value, Kind kind, const std::string& element) const {
    fail(element + ": must be " + kindName(kind) + ", not " + described(value));
  }

  static bool isIndex(const json& value) {
    return value.is_number_unsigned() && value.get<std::uint64_t>() <= std::uint64_t(INT_MAX);
  }

  void each(const json& array, Kind kind, Kind item, const std::string& element,
            const std::vector<Member>* members = nullptr) const {
    if (!array.is_array()) wrong(array, kind, element);
    for (std::size_t i = 0; i < array.size(); ++i) {
      value(array[i], Member{"", item, false, members}, element + "[" + std::to_string(i) + "]");
    }
  }

  void value(const json& value, const Member& member, const std::string& element) const {
    switch (member.kind) {
      case Kind::Index:
        if (!isIndex(value)) wrong(value, member.kind, element);
        return;
      case Kind::Count:
        if (!value.is_number_unsigned()) wrong(value, member.kind, element);
        return;
      case Kind::Number:
        if (!value.is_number() || !std::isfinite(value.get<double>())) {
          wrong(value, member.kind, element);
        }
        return;
      case Kind::Bool:
        if (!value.is_boolean()) wrong(value, member.kind, element);
        return;
      case Kind::String:
        if (!value.is_string()) wrong(value, member.kind, element);
        return;
      case Kind::Strings:
        return each(value, member.kind, Kind::String, element);
      case Kind::Numbers:
        each(value, member.kind, Kind::Number, element);
        if (member.length != 0 && value.size() != member.length) {
          fail(element + ": must be " + std::to_string(member.length) + " numbers, not " +
               std::to_string(value.size()));
        }
        return;
      case Kind::Indices:
        return each(value, member.kind, Kind::Index, element);
      case Kind::IndexMaps:
        return each(value, member.kind, Kind::IndexMap, element);
      case Kind::Objects:
        return each(value, member.kind, Kind::Object, element, member.members);
      case Kind::Object:
        if (!value.is_object()) wrong(value, member.kind, element);
        if (member.members) members(value, *member.members, element);
        return;
      case Kind::IndexMap:
        if (!value.is_object()) wrong(value, member.kind, element);
        for (const auto& [name, index] : value.items()) {
          if (!isIndex(index)) wrong(index, Kind::Index, element + "." + printable(name, false));
        }
        return;
    }
  }

  const std::string& path_;
};

const json& elements(const json& document, const char* array) {
  static const json kNone = json::array();
  const auto it = document.find(array);
  return it == document.end() ? kNone : *it;
}

void checkRef(const json& index, const json& targets, const std::string& element, const char* field,
              const char* target, const std::string& path) {
  const std::size_t value = index.get<std::size_t>();
  if (value >= targets.size()) {
    throw Error(path, element + ": " +
                          outOfRange(field, static_cast<long long>(value), targets.size(), target));
  }
}

// A camera of each type has its own object (tinygltf names the wrong one when it is missing).
void checkCameraTypes(const json& document, const std::string& path) {
  const json& cameras = elements(document, "cameras");
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    const std::string element = elementName("cameras", i);
    const std::string type = cameras[i]["type"].get<std::string>();
    if (type != "perspective" && type != "orthographic") {
      throw Error(path, element + ".type: must be \"perspective\" or \"orthographic\", not " +
                            printable("\"" + type + "\"", false));
    }
    if (!cameras[i].contains(type)) {
      throw Error(path, element + ": " + type + " is missing (required by its type)");
    }
  }
}

// What tinygltf looks up while it parses, before the loader's own validation would: a
// primitive's indices accessor and its buffer view, an image's buffer view and its buffer.
void checkParseTimeReferences(const json& document, const std::string& path) {
  const json& accessors = elements(document, "accessors");
  const json& views = elements(document, "bufferViews");
  const json& buffers = elements(document, "buffers");
  const json& meshes = elements(document, "meshes");
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const json& primitives = meshes[m]["primitives"];
    for (std::size_t p = 0; p < primitives.size(); ++p) {
      const auto indices = primitives[p].find("indices");
      if (indices == primitives[p].end()) continue;
      const std::string element = primitiveName(int(m), int(p));
      checkRef(*indices, accessors, element, "indices accessor", "accessors", path);
      const json& accessor = accessors[indices->get<std::size_t>()];
      const std::string accessor_name = elementName("accessors", indices->get<std::size_t>());
      const auto view = accessor.find("bufferView");
      if (view == accessor.end()) {
        throw Error(path, element + ": indices " + accessor_name +
                              " has no bufferView (indices must be stored in a buffer)");
      }
      checkRef(*view, views, accessor_name, "bufferView", "bufferViews", path);
    }
  }
  const json& images = elements(document, "images");
  for (std::size_t i = 0; i < images.size(); ++i) {
    const auto view = images[i].find("bufferView");
    if (view == images[i].end()) continue;
    checkRef(*view, views, elementName("images", i), "bufferView", "bufferViews", path);
    const std::size_t v = view->get<std::size_t>();
    checkRef(views[v]["buffer"], buffers, elementName("bufferViews", v), "buffer", "buffers", path);
  }
}

}  // namespace

void checkDocumentShape(const json& document, const std::string& path) {
  ShapeChecker(path).members(document, kDocument, "");
  checkCameraTypes(document, path);
  checkParseTimeReferences(document, path);
}

}  // namespace phong::gltf
