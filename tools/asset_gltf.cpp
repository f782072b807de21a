#include "asset_gltf.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <vector>

#include <stb_image_write.h>

#include "asset_json.h"

namespace phong::make_assets {
namespace {

// glTF's numbers for what the accessors and samplers hold (they are GL's enums).
constexpr int kFloat = 5126;
constexpr int kUnsignedShort = 5123;
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;
constexpr int kTriangles = 4;
constexpr int kLinear = 9729;
constexpr int kLinearMipmapLinear = 9987;
constexpr int kRepeat = 10497;

// glTF buffers are little-endian whatever the host is.
class ByteWriter {
 public:
  void u16(std::uint16_t v) {
    bytes_.push_back(static_cast<std::uint8_t>(v & 0xff));
    bytes_.push_back(static_cast<std::uint8_t>(v >> 8));
  }
  void u32(std::uint32_t v) {
    for (int shift = 0; shift < 32; shift += 8)
      bytes_.push_back(static_cast<std::uint8_t>(v >> shift));
  }
  void f32(float f) {
    std::uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    u32(bits);
  }
  // bufferView offsets stay multiples of 4, the largest component size used here.
  void align4() {
    while (bytes_.size() % 4 != 0) bytes_.push_back(0);
  }
  std::size_t size() const { return bytes_.size(); }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
};

Json floatArray(const float* values, int count) {
  Json array = Json::array();
  for (int i = 0; i < count; ++i) array.push_back(values[i]);
  return array;
}

}  // namespace

void writeFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

void writePng(const std::filesystem::path& path, const Rgba8Image& image) {
  if (!stbi_write_png(path.string().c_str(), image.width, image.height, 4, image.pixels.data(),
                      image.width * 4))
    throw std::runtime_error("cannot write " + path.string());
}

void writeModel(const std::filesystem::path& models_dir, const ModelSpec& spec) {
  const MeshData& mesh = spec.mesh;
  const std::size_t vertex_count = mesh.positions.size();
  if (mesh.normals.size() != vertex_count || mesh.texcoords.size() != vertex_count ||
      vertex_count > std::numeric_limits<std::uint16_t>::max())
    throw std::logic_error(spec.name + ": inconsistent mesh data");

  Json buffer_views = Json::array();
  Json accessors = Json::array();
  ByteWriter bin;
  // One tightly packed bufferView per attribute: the simplest layout every loader reads.
  auto addView = [&](std::size_t offset, int target) {
    buffer_views.push_back({{"buffer", 0},
                            {"byteOffset", offset},
                            {"byteLength", bin.size() - offset},
                            {"target", target}});
    bin.align4();
    return buffer_views.size() - 1;
  };

  glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
  std::size_t offset = bin.size();
  for (const glm::vec3& p : mesh.positions) {
    for (int i = 0; i < 3; ++i) bin.f32(p[i]);
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  accessors.push_back({{"bufferView", addView(offset, kArrayBuffer)},
                       {"componentType", kFloat},
                       {"count", vertex_count},
                       {"type", "VEC3"},
                       {"min", floatArray(&lo.x, 3)},  // required for POSITION by the spec
                       {"max", floatArray(&hi.x, 3)}});

  offset = bin.size();
  for (const glm::vec3& n : mesh.normals)
    for (int i = 0; i < 3; ++i) bin.f32(n[i]);
  accessors.push_back({{"bufferView", addView(offset, kArrayBuffer)},
                       {"componentType", kFloat},
                       {"count", vertex_count},
                       {"type", "VEC3"}});

  offset = bin.size();
  for (const glm::vec2& t : mesh.texcoords)
    for (int i = 0; i < 2; ++i) bin.f32(t[i]);
  accessors.push_back({{"bufferView", addView(offset, kArrayBuffer)},
                       {"componentType", kFloat},
                       {"count", vertex_count},
                       {"type", "VEC2"}});

  offset = bin.size();
  for (std::uint16_t index : mesh.indices) bin.u16(index);
  accessors.push_back({{"bufferView", addView(offset, kElementArrayBuffer)},
                       {"componentType", kUnsignedShort},
                       {"count", mesh.indices.size()},
                       {"type", "SCALAR"}});

  const std::string bin_name = spec.name + ".bin";
  const std::string color_name = spec.name + "_color.png";
  const std::string emissive_name = spec.name + "_emissive.png";
  const bool has_emissive = !spec.emissive.pixels.empty();

  Json images = Json::array({{{"name", spec.name + "_color"}, {"uri", color_name}}});
  Json textures = Json::array({{{"sampler", 0}, {"source", 0}}});
  // Metallic 0, roughness 1: a PBR viewer then shows the albedo as a Phong renderer does.
  Json material = {{"name", spec.name},
                   {"pbrMetallicRoughness",
                    {{"baseColorFactor", {1, 1, 1, 1}},
                     {"baseColorTexture", {{"index", 0}}},
                     {"metallicFactor", 0},
                     {"roughnessFactor", 1}}}};
  if (has_emissive) {
    images.push_back({{"name", spec.name + "_emissive"}, {"uri", emissive_name}});
    textures.push_back({{"sampler", 0}, {"source", 1}});
    material["emissiveTexture"] = {{"index", 1}};
    material["emissiveFactor"] = {1, 1, 1};
  }

  const Json gltf = {
      {"asset", {{"version", "2.0"}, {"generator", "phong-make-assets"}}},
      {"scene", 0},
      {"scenes", {{{"name", spec.name}, {"nodes", {0}}}}},
      {"nodes", {{{"name", spec.name}, {"mesh", 0}}}},
      {"meshes",
       {{{"name", spec.name},
         {"primitives",
          {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}}},
            {"indices", 3},
            {"material", 0},
            {"mode", kTriangles}}}}}}},
      {"materials", {material}},
      {"textures", textures},
      {"images", images},
      {"samplers",
       {{{"magFilter", kLinear},
         {"minFilter", kLinearMipmapLinear},
         {"wrapS", kRepeat},
         {"wrapT", kRepeat}}}},
      {"buffers", {{{"uri", bin_name}, {"byteLength", bin.size()}}}},
      {"bufferViews", buffer_views},
      {"accessors", accessors},
  };

  const std::vector<std::uint8_t>& bytes = bin.bytes();
  writeFile(models_dir / bin_name, std::string(bytes.begin(), bytes.end()));
  writeFile(models_dir / (spec.name + ".gltf"), formatJson(gltf));
  writePng(models_dir / color_name, spec.base_color);
  if (has_emissive) writePng(models_dir / emissive_name, spec.emissive);
}

}  // namespace phong::make_assets
