// loadGltf(): exact conversion of small hand-built models, one malformed variant per validation
// rule (each built from the valid quad with one field broken), and every shared sample model.
#include <stdlib.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include "assets/gltf_loader.h"
#include "assets/gltf_validate.h"
#include "assets/image.h"
#include "util/error.h"

namespace phong {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kU8 = 5121, kU16 = 5123, kU32 = 5125, kFloat = 5126;

class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "phong-gltf-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static const char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t n = std::uint32_t(bytes[i]) << 16 |
                            (i + 1 < bytes.size() ? std::uint32_t(bytes[i + 1]) << 8 : 0) |
                            (i + 2 < bytes.size() ? bytes[i + 2] : 0);
    out += kAlphabet[n >> 18 & 63];
    out += kAlphabet[n >> 12 & 63];
    out += i + 1 < bytes.size() ? kAlphabet[n >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[n & 63] : '=';
  }
  return out;
}

void writeBytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

// A glTF document and the bytes of its one buffer. The quad's fixed layout (accessors and
// bufferViews alike): 0 POSITION, 1 NORMAL, 2 TEXCOORD_0, 3 indices, then bufferView 4 the PNG.
struct Asset {
  json doc;
  std::vector<std::uint8_t> bin;
  std::vector<std::size_t> view_offsets;

  int addView(const void* data, std::size_t size) {
    while (bin.size() % 4 != 0) bin.push_back(0);
    view_offsets.push_back(bin.size());
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    bin.insert(bin.end(), bytes, bytes + size);
    doc["bufferViews"].push_back(
        {{"buffer", 0}, {"byteOffset", view_offsets.back()}, {"byteLength", size}});
    return int(view_offsets.size()) - 1;
  }
  int addAccessor(int view, int component, std::size_t count, const char* type,
                  bool normalized = false) {
    json accessor = {
        {"bufferView", view}, {"componentType", component}, {"count", count}, {"type", type}};
    if (normalized) accessor["normalized"] = true;
    doc["accessors"].push_back(accessor);
    return int(doc["accessors"].size()) - 1;
  }
  template <class T>
  void poke(int view, std::size_t byte, T value) {
    std::memcpy(&bin[view_offsets[view] + byte], &value, sizeof value);
  }
  json& primitive() { return doc["meshes"][0]["primitives"][0]; }
};

ImageRGBA8 checkerImage() {
  ImageRGBA8 image;
  image.width = image.height = 2;
  image.pixels = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
  return image;
}

const float kPositions[] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
const float kTexcoords[] = {0, 1, 1, 1, 1, 0, 0, 0};

Asset makeQuad(int index_type = kU16) {
  Asset a;
  a.doc = {{"asset", {{"version", "2.0"}}},
           {"scene", 0},
           {"scenes", {{{"nodes", {0}}}}},
           {"nodes", {{{"mesh", 0}}}},
           {"buffers", {json::object()}}};
  const float normals[] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  json attributes;
  attributes["POSITION"] = a.addAccessor(a.addView(kPositions, 48), kFloat, 4, "VEC3");
  attributes["NORMAL"] = a.addAccessor(a.addView(normals, 48), kFloat, 4, "VEC3");
  attributes["TEXCOORD_0"] = a.addAccessor(a.addView(kTexcoords, 32), kFloat, 4, "VEC2");
  const std::uint32_t indices[] = {0, 1, 2, 0, 2, 3};
  std::vector<std::uint8_t> packed;
  const int size = index_type == kU8 ? 1 : index_type == kU16 ? 2 : 4;
  for (std::uint32_t index : indices) {
    for (int b = 0; b < size; ++b) packed.push_back(std::uint8_t(index >> (8 * b)));
  }
  a.addAccessor(a.addView(packed.data(), packed.size()), index_type, 6, "SCALAR");
  const std::vector<std::uint8_t> png = encodePng(checkerImage());
  const int image_view = a.addView(png.data(), png.size());
  a.doc["meshes"] = {
      {{"primitives", {{{"attributes", attributes}, {"indices", 3}, {"material", 0}}}}}};
  a.doc["images"] = {{{"bufferView", image_view}, {"mimeType", "image/png"}}};
  a.doc["samplers"] = {
      {{"wrapS", 33071}, {"wrapT", 33648}, {"magFilter", 9728}, {"minFilter", 9984}}};
  a.doc["textures"] = {{{"source", 0}, {"sampler", 0}}};
  a.doc["materials"] = {
      {{"name", "checker"},
       {"pbrMetallicRoughness",
        {{"baseColorFactor", {0.5, 0.25, 1.0, 0.75}}, {"baseColorTexture", {{"index", 0}}}}},
       {"emissiveFactor", {0.125, 0.25, 0.5}},
       {"emissiveTexture", {{"index", 0}}}}};
  return a;
}

// Non-indexed geometry from `count` of kPositions' vertices (wrapping), no normals or image.
Asset makeBare(int count, int mode) {
  Asset a;
  a.doc = {
      {"asset", {{"version", "2.0"}}}, {"nodes", {{{"mesh", 0}}}}, {"buffers", {json::object()}}};
  std::vector<float> positions;
  for (int i = 0; i < count; ++i)
    positions.insert(positions.end(), &kPositions[3 * (i % 4)], &kPositions[3 * (i % 4) + 3]);
  a.addAccessor(a.addView(positions.data(), positions.size() * 4), kFloat, count, "VEC3");
  a.doc["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"mode", mode}}}}}};
  return a;
}

std::string writeGltf(const TempDir& dir, Asset asset, const std::string& name = "model.gltf") {
  json& buffer = asset.doc["buffers"][0];
  if (!buffer.contains("uri")) {
    buffer["uri"] = "data:application/octet-stream;base64," + base64(asset.bin);
    buffer["byteLength"] = asset.bin.size();
  }
  const std::string text = asset.doc.dump();
  const std::string path = dir.file(name);
  writeBytes(path, std::vector<std::uint8_t>(text.begin(), text.end()));
  return path;
}

void appendU32(std::vector<std::uint8_t>& out, std::uint32_t value) {
  for (int b = 0; b < 4; ++b) out.push_back(std::uint8_t(value >> (8 * b)));
}

// GLB: 12-byte header, JSON chunk (space-padded), BIN chunk (zero-padded). `bin_slack` lies in
// the BIN chunk's length field, to test what tinygltf 2.7 alone would read past the file.
std::vector<std::uint8_t> glbBytes(Asset asset, std::uint32_t version = 2, int bin_slack = 0) {
  asset.doc["buffers"][0]["byteLength"] = asset.bin.size();
  std::string text = asset.doc.dump();
  while (text.size() % 4 != 0) text += ' ';
  while (asset.bin.size() % 4 != 0) asset.bin.push_back(0);
  std::vector<std::uint8_t> out = {'g', 'l', 'T', 'F'};
  appendU32(out, version);
  appendU32(out, std::uint32_t(12 + 8 + text.size() + 8 + asset.bin.size()));
  appendU32(out, std::uint32_t(text.size()));
  appendU32(out, 0x4E4F534A);
  out.insert(out.end(), text.begin(), text.end());
  appendU32(out, std::uint32_t(asset.bin.size() + bin_slack));
  appendU32(out, 0x004E4942);
  out.insert(out.end(), asset.bin.begin(), asset.bin.end());
  return out;
}

// What the renderer relies on, whatever the file.
void expectWellFormed(const ModelData& model) {
  for (const PrimitiveData& primitive : model.primitives) {
    ASSERT_FALSE(primitive.indices.empty());
    EXPECT_EQ(primitive.indices.size() % 3, 0u);
    for (std::uint32_t index : primitive.indices) ASSERT_LT(index, primitive.vertices.size());
    for (const Vertex& v : primitive.vertices) {
      for (int c = 0; c < 3; ++c) ASSERT_TRUE(std::isfinite(v.position[c]));
      ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-4f);
      for (int c = 0; c < 2; ++c) ASSERT_TRUE(std::isfinite(v.texcoord[c]));
    }
    EXPECT_LT(primitive.material, int(model.materials.size()));
  }
  for (const TextureData& texture : model.textures) {
    EXPECT_EQ(texture.image.pixels.size(),
              std::size_t(texture.image.width) * texture.image.height * 4);
  }
  for (int c = 0; c < 3; ++c) {
    EXPECT_TRUE(std::isfinite(model.bounds.min[c]) && std::isfinite(model.bounds.max[c]));
    EXPECT_LE(model.bounds.min[c], model.bounds.max[c]);
  }
}

void expectVec(const glm::vec3& actual, const glm::vec3& expected) {
  EXPECT_NEAR(actual.x, expected.x, 1e-5f);
  EXPECT_NEAR(actual.y, expected.y, 1e-5f);
  EXPECT_NEAR(actual.z, expected.z, 1e-5f);
}

bool hasWarning(const ModelData& model, const std::string& fragment) {
  for (const std::string& warning : model.warnings) {
    if (warning.find(fragment) != std::string::npos) return true;
  }
  return false;
}

// --- valid models ---------------------------------------------------------------------------

TEST(GltfLoader, TexturedQuadIsExact) {
  TempDir dir;
  const ModelData model = loadGltf(writeGltf(dir, makeQuad()));
  expectWellFormed(model);
  ASSERT_EQ(model.primitives.size(), 1u);
  const PrimitiveData& quad = model.primitives[0];
  ASSERT_EQ(quad.vertices.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(quad.vertices[i].position, glm::make_vec3(&kPositions[3 * i]));
    EXPECT_EQ(quad.vertices[i].normal, glm::vec3(0, 0, 1));
    EXPECT_EQ(quad.vertices[i].texcoord, glm::make_vec2(&kTexcoords[2 * i]));
  }
  EXPECT_EQ(quad.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_TRUE(quad.has_texcoords);
  EXPECT_EQ(quad.material, 0);
  EXPECT_EQ(model.bounds.min, glm::vec3(0, 0, 0));
  EXPECT_EQ(model.bounds.max, glm::vec3(1, 1, 0));

  ASSERT_EQ(model.materials.size(), 1u);
  const MaterialData& material = model.materials[0];
  EXPECT_EQ(material.name, "checker");
  EXPECT_EQ(material.base_color_factor, glm::vec4(0.5f, 0.25f, 1.0f, 0.75f));
  EXPECT_EQ(material.emissive_factor, glm::vec3(0.125f, 0.25f, 0.5f));
  // Both slots name one glTF texture: one TextureData.
  EXPECT_EQ(material.base_color_texture, 0);
  EXPECT_EQ(material.emissive_texture, 0);
  ASSERT_EQ(model.textures.size(), 1u);
  const TextureData& texture = model.textures[0];
  EXPECT_EQ(texture.image.width, 2);
  EXPECT_EQ(texture.image.height, 2);
  EXPECT_EQ(texture.image.pixels, checkerImage().pixels);
  EXPECT_EQ(texture.sampler.wrap_s, 33071);
  EXPECT_EQ(texture.sampler.wrap_t, 33648);
  EXPECT_EQ(texture.sampler.mag_filter, 9728);
  EXPECT_EQ(texture.sampler.min_filter, 9984);
}

TEST(GltfLoader, IndexWidths) {
  for (int type : {kU8, kU16, kU32}) {
    TempDir dir;
    const ModelData model = loadGltf(writeGltf(dir, makeQuad(type)));
    ASSERT_EQ(model.primitives.size(), 1u) << type;
    EXPECT_EQ(model.primitives[0].indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3})) << type;
  }
}

TEST(GltfLoader, PrimitivesSharingAnAccessorKeepOnlyTheirVertices) {
  TempDir dir;
  Asset asset = makeQuad();
  const std::uint16_t second[] = {0, 2, 3};
  json other = asset.primitive();
  other["indices"] = asset.addAccessor(asset.addView(second, sizeof second), kU16, 3, "SCALAR");
  asset.doc["accessors"][3]["count"] = 3;  // the first triangle only
  asset.doc["meshes"][0]["primitives"].push_back(other);
  const ModelData model = loadGltf(writeGltf(dir, asset));
  ASSERT_EQ(model.primitives.size(), 2u);
  EXPECT_EQ(model.primitives[0].vertices.size(), 3u);
  EXPECT_EQ(model.primitives[0].indices, (std::vector<std::uint32_t>{0, 1, 2}));
  const PrimitiveData& compacted = model.primitives[1];
  ASSERT_EQ(compacted.vertices.size(), 3u);
  EXPECT_EQ(compacted.indices, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(compacted.vertices[1].position, glm::vec3(1, 1, 0));
  EXPECT_EQ(compacted.vertices[2].texcoord, glm::vec2(0, 0));
}

TEST(GltfLoader, NodeTrsIsBakedWithInverseTransposeNormals) {
  TempDir dir;
  Asset asset = makeQuad();
  const float tilted[] = {1, 1, 0, 1, 1, 0, 1, 1, 0, 1, 1, 0};
  for (int i = 0; i < 12; ++i) asset.poke(1, 4 * i, tilted[i]);
  const double s = std::sqrt(0.5);  // 90 degrees about +z
  asset.doc["nodes"][0]["translation"] = {1, 2, 3};
  asset.doc["nodes"][0]["rotation"] = {0, 0, s, s};
  asset.doc["nodes"][0]["scale"] = {2, 1, 1};
  const ModelData model = loadGltf(writeGltf(dir, asset));
  expectWellFormed(model);
  const auto& v = model.primitives[0].vertices;
  // p' = T + R (S p); R maps x to y and y to -x.
  expectVec(v[1].position, {1, 4, 3});
  expectVec(v[2].position, {0, 4, 3});
  // n' ∝ R S⁻¹ n = R (0.5, 1, 0) = (-1, 0.5, 0).
  expectVec(v[0].normal, glm::normalize(glm::vec3(-1, 0.5f, 0)));
  expectVec(model.bounds.min, {0, 2, 3});
  expectVec(model.bounds.max, {1, 4, 3});
}

TEST(GltfLoader, HierarchyComposesMatrixUnderTrs) {
  TempDir dir;
  Asset asset = makeQuad();
  asset.doc["nodes"] = {
      {{"translation", {0, 0, 1}}, {"children", {1}}},
      {{"mesh", 0}, {"matrix", {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 5, 0, 0, 1}}}};
  const ModelData model = loadGltf(writeGltf(dir, asset));
  const auto& v = model.primitives[0].vertices;
  expectVec(v[0].position, {5, 0, 1});
  expectVec(v[2].position, {7, 2, 1});
  expectVec(v[2].normal, {0, 0, 1});
}

TEST(GltfLoader, MirroringTransformKeepsWindingCounterClockwise) {
  TempDir dir;
  Asset asset = makeQuad();
  asset.doc["nodes"][0]["scale"] = {-1, 1, 1};
  const ModelData model = loadGltf(writeGltf(dir, asset));
  EXPECT_EQ(model.primitives[0].indices, (std::vector<std::uint32_t>{0, 2, 1, 0, 3, 2}));
  expectVec(model.primitives[0].vertices[1].position, {-1, 0, 0});
}

TEST(GltfLoader, MissingNormalsGiveFlatFaces) {
  TempDir dir;
  Asset asset = makeQuad();
  asset.primitive()["attributes"].erase("NORMAL");
  asset.doc["nodes"][0]["rotation"] = {1, 0, 0, 0};  // 180 degrees about x: faces point -z
  const ModelData model = loadGltf(writeGltf(dir, asset));
  expectWellFormed(model);
  const PrimitiveData& quad = model.primitives[0];
  ASSERT_EQ(quad.vertices.size(), 6u);
  EXPECT_EQ(quad.indices, (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5}));
  const int corners[] = {0, 1, 2, 0, 2, 3};
  for (int i = 0; i < 6; ++i) {
    const float* p = &kPositions[3 * corners[i]];
    expectVec(quad.vertices[i].position, {p[0], -p[1], -p[2]});
    expectVec(quad.vertices[i].normal, {0, 0, -1});
    EXPECT_EQ(quad.vertices[i].texcoord, glm::make_vec2(&kTexcoords[2 * corners[i]]));
  }
}

TEST(GltfLoader, StripsAndFansBecomeExactTriangleLists) {
  TempDir dir;
  Asset strip = makeQuad();
  strip.primitive()["mode"] = 5;  // indices 0 1 2 0 2 3: four triangles
  ModelData model = loadGltf(writeGltf(dir, strip, "strip.gltf"));
  EXPECT_EQ(model.primitives[0].indices,
            (std::vector<std::uint32_t>{0, 1, 2, 1, 0, 2, 2, 0, 2, 0, 3, 2}));
  Asset fan = makeQuad();
  fan.primitive()["mode"] = 6;
  model = loadGltf(writeGltf(dir, fan, "fan.gltf"));
  EXPECT_EQ(model.primitives[0].indices,
            (std::vector<std::uint32_t>{1, 2, 0, 2, 0, 0, 0, 2, 0, 2, 3, 0}));
}

TEST(GltfLoader, NonIndexedTopologies) {
  const struct {
    int count, mode;
    std::size_t triangles;
  } cases[] = {{3, 4, 1}, {6, 4, 2}, {4, 5, 2}, {5, 5, 3}, {4, 6, 2}, {7, 6, 5}};
  for (const auto& c : cases) {
    TempDir dir;
    const ModelData model = loadGltf(writeGltf(dir, makeBare(c.count, c.mode)));
    expectWellFormed(model);
    ASSERT_EQ(model.primitives.size(), 1u);
    EXPECT_EQ(model.primitives[0].vertices.size(), 3 * c.triangles) << c.count << " " << c.mode;
    EXPECT_FALSE(model.primitives[0].has_texcoords);
    EXPECT_EQ(model.primitives[0].material, -1);
  }
}

TEST(GltfLoader, NonTrianglePrimitivesAreSkippedWithAWarning) {
  TempDir dir;
  Asset asset = makeQuad();
  json lines = asset.primitive();
  lines["mode"] = 1;
  asset.doc["meshes"][0]["primitives"].push_back(lines);
  const ModelData model = loadGltf(writeGltf(dir, asset));
  EXPECT_EQ(model.primitives.size(), 1u);
  EXPECT_TRUE(hasWarning(model, "meshes[0].primitives[1]: LINES skipped"));
}

TEST(GltfLoader, SamplerDefaultsAndTexCoordSets) {
  TempDir dir;
  Asset asset = makeQuad();
  asset.doc["textures"][0].erase("sampler");
  asset.doc["textures"].push_back({{"source", 0}, {"sampler", 0}});
  asset.doc["samplers"][0].erase("minFilter");
  asset.doc["samplers"][0].erase("magFilter");
  asset.doc["materials"][0]["emissiveTexture"] = {{"index", 1}, {"texCoord", 1}};
  ModelData model = loadGltf(writeGltf(dir, asset));
  ASSERT_EQ(model.textures.size(), 1u);
  EXPECT_EQ(model.textures[0].sampler.wrap_s, 10497);
  EXPECT_EQ(model.textures[0].sampler.wrap_t, 10497);
  EXPECT_EQ(model.textures[0].sampler.min_filter, 9987);
  EXPECT_EQ(model.textures[0].sampler.mag_filter, 9729);
  EXPECT_EQ(model.materials[0].emissive_texture, -1);
  EXPECT_TRUE(hasWarning(model, "materials[0].emissiveTexture: texCoord 1 is not supported"));

  asset.doc["materials"][0]["emissiveTexture"] = {{"index", 1}};
  model = loadGltf(writeGltf(dir, asset));
  ASSERT_EQ(model.textures.size(), 2u);
  EXPECT_EQ(model.materials[0].emissive_texture, 1);
  EXPECT_EQ(model.textures[1].sampler.wrap_s, 33071);
  EXPECT_EQ(model.textures[1].sampler.min_filter, 9987);  // undefined in sampler 0 now
  EXPECT_EQ(model.textures[1].image.pixels, checkerImage().pixels);
}

TEST(GltfLoader, NormalizedIntegerTexcoords) {
  for (int type : {kU8, kU16}) {
    TempDir dir;
    Asset asset = makeQuad();
    const float max = type == kU8 ? 255 : 65535;
    std::vector<std::uint8_t> packed;
    for (float t : kTexcoords) {
      const auto value = std::uint32_t(t * max);
      for (int b = 0; b < (type == kU8 ? 1 : 2); ++b)
        packed.push_back(std::uint8_t(value >> 8 * b));
    }
    asset.primitive()["attributes"]["TEXCOORD_0"] =
        asset.addAccessor(asset.addView(packed.data(), packed.size()), type, 4, "VEC2", true);
    const ModelData model = loadGltf(writeGltf(dir, asset));
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(model.primitives[0].vertices[i].texcoord, glm::make_vec2(&kTexcoords[2 * i]));
    }
  }
}

TEST(GltfLoader, SparseAccessorsPatchTheirBase) {
  TempDir dir;
  Asset asset = makeQuad();
  const std::uint16_t targets[] = {1, 3};
  const float values[] = {2, 0, 0, 0, 3, 0};
  const int index_view = asset.addView(targets, sizeof targets);
  const int value_view = asset.addView(values, sizeof values);
  asset.doc["accessors"][0]["sparse"] = {
      {"count", 2},
      {"indices", {{"bufferView", index_view}, {"componentType", kU16}}},
      {"values", {{"bufferView", value_view}}}};
  ModelData model = loadGltf(writeGltf(dir, asset));
  expectVec(model.primitives[0].vertices[0].position, {0, 0, 0});
  expectVec(model.primitives[0].vertices[1].position, {2, 0, 0});
  expectVec(model.primitives[0].vertices[3].position, {0, 3, 0});
  // Without a bufferView the base is all zeros.
  asset.doc["accessors"][0].erase("bufferView");
  model = loadGltf(writeGltf(dir, asset));
  expectVec(model.primitives[0].vertices[1].position, {2, 0, 0});
  expectVec(model.primitives[0].vertices[2].position, {0, 0, 0});
}

TEST(GltfLoader, SceneSelection) {
  TempDir dir;
  Asset asset = makeQuad();
  asset.doc["nodes"] = {{{"mesh", 0}}, {{"mesh", 0}, {"translation", {10, 0, 0}}}};
  asset.doc["scenes"] = {{{"nodes", {0}}}, {{"nodes", {1}}}};
  asset.doc["scene"] = 1;
  ModelData model = loadGltf(writeGltf(dir, asset));
  ASSERT_EQ(model.primitives.size(), 1u);
  EXPECT_EQ(model.bounds.min.x, 10.0f);
  asset.doc.erase("scene");  // scene 0
  model = loadGltf(writeGltf(dir, asset));
  EXPECT_EQ(model.bounds.max.x, 1.0f);
  asset.doc.erase("scenes");  // every root node
  model = loadGltf(writeGltf(dir, asset));
  EXPECT_EQ(model.primitives.size(), 2u);
  EXPECT_EQ(model.bounds.max.x, 11.0f);
}

TEST(GltfLoader, ExternalFilesInsideTheFolder) {
  TempDir dir;
  Asset asset = makeQuad();
  fs::create_directories(dir.file("sub dir"));
  writeBytes(dir.file("sub dir/quad.bin"), asset.bin);
  writeBytes(dir.file("checker.png"), encodePng(checkerImage()));
  asset.doc["buffers"][0] = {{"uri", "sub%20dir/./quad.bin"}, {"byteLength", asset.bin.size()}};
  asset.doc["images"][0] = {{"uri", "sub dir/../checker.png"}};
  const ModelData model = loadGltf(writeGltf(dir, asset));
  EXPECT_EQ(model.primitives[0].vertices.size(), 4u);
  EXPECT_EQ(model.textures.at(0).image.pixels, checkerImage().pixels);
}

TEST(GltfLoader, BinaryGlbMatchesGltf) {
  TempDir dir;
  const std::string glb = dir.file("model.glb");
  writeBytes(glb, glbBytes(makeQuad()));
  const ModelData binary = loadGltf(glb);
  const ModelData text = loadGltf(writeGltf(dir, makeQuad()));
  ASSERT_EQ(binary.primitives.size(), 1u);
  EXPECT_EQ(binary.primitives[0].indices, text.primitives[0].indices);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(binary.primitives[0].vertices[i].position, text.primitives[0].vertices[i].position);
  }
  EXPECT_EQ(binary.textures.at(0).image.pixels, checkerImage().pixels);
  // The magic decides, whatever the extension says.
  const std::string renamed = dir.file("actually-binary.gltf");
  fs::copy_file(glb, renamed);
  EXPECT_EQ(loadGltf(renamed).primitives.size(), 1u);
}

// --- malformed models: each case breaks one thing in the valid quad -----------------------------

struct BadCase {
  const char* name;
  std::function<void(Asset&)> mutate;
  std::string fragment;
};

const std::uint64_t kHuge = std::numeric_limits<std::uint64_t>::max() - 3;

const BadCase kBadCases[] = {
    {"AccessorPastView", [](Asset& a) { a.doc["accessors"][0]["count"] = 5; },
     "accessors[0]: range 0..60 exceeds bufferView 0 (length 48)"},
    {"AccessorOffsetOverflow", [](Asset& a) { a.doc["accessors"][0]["byteOffset"] = kHuge; },
     "accessors[0]: range 18446744073709551612..(beyond 2^64) exceeds bufferView 0"},
    {"AccessorCountAbsurd",
     [](Asset& a) {
       a.doc["accessors"][0].erase("bufferView");
       a.doc["accessors"][0]["count"] = 60000000;
     },
     "accessors[0]: count 60000000 exceeds the limit of 50000000"},
    {"AccessorViewOutOfRange", [](Asset& a) { a.doc["accessors"][1]["bufferView"] = 9; },
     "accessors[1]: bufferView 9 out of range (5 bufferViews)"},
    {"AccessorStrideTooSmall", [](Asset& a) { a.doc["bufferViews"][0]["byteStride"] = 8; },
     "accessors[0]: byteStride 8 of bufferView 0 does not fit elements of 12 bytes"},
    {"ViewStrideNotMultipleOf4", [](Asset& a) { a.doc["bufferViews"][0]["byteStride"] = 14; },
     "byteStride"},
    {"ViewStrideTooLarge", [](Asset& a) { a.doc["bufferViews"][0]["byteStride"] = 256; },
     "byteStride"},
    {"ViewPastBuffer", [](Asset& a) { a.doc["bufferViews"][1]["byteLength"] = 100000; },
     "bufferViews[1]: range 48..100048 exceeds buffer 0"},
    {"ViewOffsetOverflow", [](Asset& a) { a.doc["bufferViews"][1]["byteOffset"] = kHuge; },
     "bufferViews[1]: range 18446744073709551612..(beyond 2^64) exceeds buffer 0"},
    {"ViewBufferOutOfRange", [](Asset& a) { a.doc["bufferViews"][1]["buffer"] = 3; },
     "bufferViews[1]: buffer 3 out of range (1 buffers)"},
    {"PositionAccessorOutOfRange", [](Asset& a) { a.primitive()["attributes"]["POSITION"] = 42; },
     "meshes[0].primitives[0]: POSITION accessor 42 out of range (4 accessors)"},
    {"IndicesAccessorNegative", [](Asset& a) { a.primitive()["indices"] = -5; },
     "meshes[0].primitives[0]: indices accessor -5 out of range"},
    {"IndicesAccessorOutOfRange", [](Asset& a) { a.primitive()["indices"] = 42; },
     "indices accessor out of bounds"},  // tinygltf's own words
    {"MaterialOutOfRange", [](Asset& a) { a.primitive()["material"] = 3; },
     "meshes[0].primitives[0]: material 3 out of range (1 materials)"},
    {"NodeMeshOutOfRange", [](Asset& a) { a.doc["nodes"][0]["mesh"] = 5; },
     "nodes[0]: mesh 5 out of range (1 meshes)"},
    {"NodeChildOutOfRange", [](Asset& a) { a.doc["nodes"][0]["children"] = {7}; },
     "nodes[0]: child 7 out of range (1 nodes)"},
    {"TextureIndexOutOfRange",
     [](Asset& a) {
       a.doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"] = 4;
     },
     "materials[0]: baseColorTexture index 4 out of range (1 textures)"},
    {"ImageOutOfRange", [](Asset& a) { a.doc["textures"][0]["source"] = 2; },
     "textures[0]: source 2 out of range (1 images)"},
    {"SamplerOutOfRange", [](Asset& a) { a.doc["textures"][0]["sampler"] = 2; },
     "textures[0]: sampler 2 out of range (1 samplers)"},
    {"SamplerEnumInvalid", [](Asset& a) { a.doc["samplers"][0]["wrapS"] = 1234; },
     "samplers[0]: invalid wrapS 1234"},
    {"SceneOutOfRange", [](Asset& a) { a.doc["scene"] = 3; }, "scene 3 out of range (1 scenes)"},
    {"SceneNodeOutOfRange", [](Asset& a) { a.doc["scenes"][0]["nodes"] = {4}; },
     "scenes[0]: node 4 out of range (1 nodes)"},
    {"SceneNodeNotARoot",
     [](Asset& a) {
       a.doc["nodes"] = {{{"mesh", 0}, {"children", {1}}}, {{"mesh", 0}}};
       a.doc["scenes"][0]["nodes"] = {0, 1};
     },
     "scenes[0]: node 1 is not a root (child of node 0)"},
    {"ImageViewOutOfRange", [](Asset& a) { a.doc["images"][0]["bufferView"] = 9; },
     "bufferView"},  // tinygltf's own words
    {"ImageViewPastBuffer", [](Asset& a) { a.doc["bufferViews"][4]["byteOffset"] = 1u << 20; },
     "images[0]: bufferView 4 (range 1048576.."},
    {"ImageNotAnImage", [](Asset& a) { a.doc["images"][0]["bufferView"] = 0; },
     "images[0]: not a readable image"},
    {"ImageTooLarge",
     [](Asset& a) {
       // IHDR width, big-endian, at byte 16 of the PNG (stb skips the CRC): 20000 px.
       a.poke<std::uint32_t>(4, 16, 0x204E0000u);
     },
     "images[0]: image size 20000x2 is outside 1..16384"},
    {"ImageFileMissing",
     [](Asset& a) {
       a.doc["images"][0] = {{"uri", "missing.png"}};
     },
     "images[0]: no image data (uri 'missing.png' not found)"},
    {"BufferFileMissing",
     [](Asset& a) {
       a.doc["buffers"][0] = {{"uri", "missing.bin"}, {"byteLength", 4}};
     },
     "missing.bin"},
    {"PositionWrongType", [](Asset& a) { a.doc["accessors"][0]["type"] = "VEC2"; },
     "meshes[0].primitives[0]: POSITION accessor 0 is VEC2 of float, expected VEC3 of float"},
    {"PositionWrongComponent", [](Asset& a) { a.doc["accessors"][0]["componentType"] = kU16; },
     "POSITION accessor 0 is VEC3 of unsigned short, expected VEC3 of float"},
    {"NormalNormalizedShort",
     [](Asset& a) {
       a.doc["accessors"][1]["componentType"] = 5122;
       a.doc["accessors"][1]["normalized"] = true;
     },
     "NORMAL accessor 1 is VEC3 of normalized short, expected VEC3 of float"},
    {"TexcoordIntegerNotNormalized",
     [](Asset& a) { a.doc["accessors"][2]["componentType"] = kU16; },
     "TEXCOORD_0 accessor 2 is VEC2 of unsigned short, expected VEC2 of float or normalized"},
    {"IndicesSigned", [](Asset& a) { a.doc["accessors"][3]["componentType"] = 5122; },
     "indices accessor 3 is SCALAR of short, expected SCALAR of unsigned byte, short or int"},
    {"IndicesNormalized", [](Asset& a) { a.doc["accessors"][3]["normalized"] = true; },
     "indices accessor 3 is SCALAR of normalized unsigned short"},
    {"IndicesVector",
     [](Asset& a) {
       a.doc["accessors"][3]["type"] = "VEC2";
       a.doc["accessors"][3]["count"] = 3;
     },
     "indices accessor 3 is VEC2"},
    {"NormalizedFloat", [](Asset& a) { a.doc["accessors"][0]["normalized"] = true; },
     "accessors[0]: normalized float is not allowed"},
    {"AttributeCountsDiffer", [](Asset& a) { a.doc["accessors"][1]["count"] = 3; },
     "meshes[0].primitives[0]: NORMAL count 3 differs from POSITION count 4"},
    {"IndexValueOutOfRange", [](Asset& a) { a.poke<std::uint16_t>(3, 10, 9); },
     "meshes[0].primitives[0]: index 9 (at 5) is out of range (4 vertices)"},
    {"TrianglesNotMultipleOf3", [](Asset& a) { a.doc["accessors"][3]["count"] = 5; },
     "meshes[0].primitives[0]: TRIANGLES with 5 vertices, not a multiple of 3"},
    {"InvalidMode", [](Asset& a) { a.primitive()["mode"] = 9; },
     "meshes[0].primitives[0]: invalid mode 9"},
    {"NoPosition", [](Asset& a) { a.primitive()["attributes"].erase("POSITION"); },
     "meshes[0].primitives[0]: has no POSITION attribute"},
    {"OnlyPoints", [](Asset& a) { a.primitive()["mode"] = 0; }, "no triangle primitives"},
    {"NodeCycle",
     [](Asset& a) {
       a.doc["nodes"] = {{{"mesh", 0}, {"children", {1}}}, {{"children", {0}}}};
     },
     "is part of a cycle in the node hierarchy"},
    {"NodeOwnChild", [](Asset& a) { a.doc["nodes"][0]["children"] = {0}; },
     "nodes[0]: is its own child"},
    {"NodeTwoParents",
     [](Asset& a) {
       a.doc["nodes"] = {{{"children", {2}}}, {{"children", {2}}}, {{"mesh", 0}}};
       a.doc["scenes"][0]["nodes"] = {0, 1};
     },
     "nodes[2]: has two parents (nodes 0 and 1)"},
    {"NodeMatrixShort", [](Asset& a) { a.doc["nodes"][0]["matrix"] = std::vector<int>(15, 1); },
     "nodes[0]: matrix has 15 numbers, expected 16"},
    {"NodeTransformOverflows",
     [](Asset& a) {
       a.doc["nodes"][0]["scale"] = {1e300, 1, 1};
     },
     "meshes[0].primitives[0]: node transform makes positions non-finite"},
    {"PositionNaN", [](Asset& a) { a.poke(0, 16, std::nanf("")); },
     "accessors[0]: value 4 is not finite"},
    {"PositionInfinite", [](Asset& a) { a.poke(0, 44, HUGE_VALF); },
     "accessors[0]: value 11 is not finite"},
    {"TooManyVerticesInstanced",
     [](Asset& a) {
       a.doc["accessors"][0].erase("bufferView");
       a.doc["accessors"][0]["count"] = 30000000;
       a.primitive() = {{"attributes", {{"POSITION", 0}}}};
       a.doc["nodes"] = {{{"mesh", 0}}, {{"mesh", 0}}};
       a.doc["scenes"][0]["nodes"] = {0, 1};
     },
     "the scene needs more than 50000000 vertices"},
    {"SparseIndexOutOfRange",
     [](Asset& a) {
       const std::uint8_t target = 9;
       const float value[] = {1, 1, 1};
       a.doc["accessors"][0]["sparse"] = {
           {"count", 1},
           {"indices", {{"bufferView", a.addView(&target, 1)}, {"componentType", kU8}}},
           {"values", {{"bufferView", a.addView(value, 12)}}}};
     },
     "accessors[0].sparse: index 9 (at 0) is out of range or not increasing"},
    {"SparseValuesPastView",
     [](Asset& a) {
       const std::uint8_t targets[] = {0, 1};
       const float value[] = {1, 1, 1};
       a.doc["accessors"][0]["sparse"] = {
           {"count", 2},
           {"indices", {{"bufferView", a.addView(targets, 2)}, {"componentType", kU8}}},
           {"values", {{"bufferView", a.addView(value, 12)}}}};
     },
     "accessors[0].sparse.values: range 0..24 exceeds bufferView 6 (length 12)"},
    {"SkinJointOutOfRange",
     [](Asset& a) {
       a.doc["skins"] = {{{"joints", {5}}}};
     },
     "skins[0]: joint 5 out of range (1 nodes)"},
    {"SkinInverseBindMatricesNotMat4",
     [](Asset& a) {
       a.doc["skins"] = {{{"joints", {0}}, {"inverseBindMatrices", 0}}};
     },
     "skins[0]: inverseBindMatrices accessor 0 is VEC3 of float, expected MAT4 of float"},
    {"RequiresDraco",
     [](Asset& a) { a.doc["extensionsRequired"] = {"KHR_draco_mesh_compression"}; },
     "requires unsupported extension KHR_draco_mesh_compression"},
    {"RequiresBasisu", [](Asset& a) { a.doc["extensionsRequired"] = {"KHR_texture_basisu"}; },
     "requires unsupported extension KHR_texture_basisu"},
    {"RequiresMeshopt", [](Asset& a) { a.doc["extensionsRequired"] = {"EXT_meshopt_compression"}; },
     "requires unsupported extension EXT_meshopt_compression"},
    {"BufferUriParent",
     [](Asset& a) {
       a.doc["buffers"].push_back({{"uri", "../secret.bin"}, {"byteLength", 4}});
     },
     "buffers[1]: uri '../secret.bin' leaves the model's folder"},
    {"BufferUriPercentEncodedParent",
     [](Asset& a) {
       a.doc["buffers"].push_back({{"uri", "sub/%2E%2E/%2e%2e/x.bin"}, {"byteLength", 4}});
     },
     "buffers[1]: uri 'sub/%2E%2E/%2e%2e/x.bin' leaves the model's folder"},
    {"ImageUriAbsolute",
     [](Asset& a) {
       a.doc["images"][0] = {{"uri", "/etc/passwd"}};
     },
     "images[0]: uri '/etc/passwd' is an absolute path"},
    {"ImageUriScheme",
     [](Asset& a) {
       a.doc["images"][0] = {{"uri", "file:///etc/passwd"}};
     },
     "images[0]: uri 'file:///etc/passwd' is not a relative file path"},
    {"DataUriUnknownKind",
     [](Asset& a) {
       a.doc["images"][0] = {{"uri", "data:/../../../etc/passwd"}};
     },
     "images[0]: uri 'data:/../../../etc/passwd' is a data URI of a kind tinygltf does not decode"},
    {"ImageDataUriEmpty",
     [](Asset& a) {
       a.doc["images"][0] = {{"uri", "data:image/png;base64,"}};
     },
     "Failed to decode 'uri' for image[0]"},  // tinygltf's own words
    {"VersionOne", [](Asset& a) { a.doc["asset"]["version"] = "1.0"; },
     "glTF version '1.0' is not supported (2.x only)"},
    {"TinygltfParseError", [](Asset& a) { a.doc["accessors"][0].erase("componentType"); },
     "componentType"},
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class GltfMalformed : public ::testing::TestWithParam<BadCase> {};

TEST_P(GltfMalformed, IsRefusedWithElementAndFile) {
  TempDir dir;
  Asset asset = makeQuad();
  GetParam().mutate(asset);
  for (const bool binary : {false, true}) {
    std::string path;
    if (binary) {
      if (!asset.doc["buffers"][0].value("uri", "").empty()) continue;  // external buffer cases
      path = dir.file("model.glb");
      writeBytes(path, glbBytes(asset));
    } else {
      path = writeGltf(dir, asset);
    }
    try {
      loadGltf(path);
      ADD_FAILURE() << path << " loaded";
    } catch (const Error& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_NE(e.message().find(GetParam().fragment), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, GltfMalformed, ::testing::ValuesIn(kBadCases),
                         [](const auto& info) { return std::string(info.param.name); });

void expectRefused(const std::string& path, const std::string& fragment) {
  try {
    loadGltf(path);
    ADD_FAILURE() << path << " loaded";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(e.message().find(fragment), std::string::npos) << e.what();
  }
}

TEST(GltfLoader, MalformedFiles) {
  TempDir dir;
  const struct {
    const char* name;
    std::vector<std::uint8_t> bytes;
    const char* fragment;
  } cases[] = {
      {"empty.gltf", {}, "not valid JSON"},
      {"syntax.gltf", {'{', '"', 'a', '"', ':'}, "not valid JSON (parse error"},
      {"array.gltf", {'[', ']'}, "not a glTF document"},
      {"text.glb", {'{', '}'}, "not a binary glTF (no 'glTF' magic)"},
      {"short.glb", {'g', 'l', 'T', 'F', 2, 0, 0, 0}, "GLB: shorter than a header"},
      {"version1.glb", glbBytes(makeQuad(), 1), "GLB: version 1, expected 2"},
      // tinygltf 2.7 alone would copy 8 bytes from past the end of the file here.
      {"overrun.glb", glbBytes(makeQuad(), 2, 8), "GLB: BIN chunk of"},
  };
  for (const auto& c : cases) {
    writeBytes(dir.file(c.name), c.bytes);
    expectRefused(dir.file(c.name), c.fragment);
  }
  expectRefused(dir.file("absent.gltf"), "cannot open");
}

// Every number of the quad replaced by a hostile value, and every member removed, one at a time:
// the loader either produces well-formed data or throws phong::Error, never anything else.
TEST(GltfLoader, HostileEditsNeverCrash) {
  TempDir dir;
  const Asset base = makeQuad();
  std::vector<json::json_pointer> numbers, members;
  const std::function<void(const json&, const json::json_pointer&)> collect =
      [&](const json& node, const json::json_pointer& at) {
        if (node.is_number()) numbers.push_back(at);
        if (node.is_object()) {
          for (const auto& [key, value] : node.items()) {
            members.push_back(at / key);
            collect(value, at / key);
          }
        }
        if (node.is_array()) {
          for (std::size_t i = 0; i < node.size(); ++i) collect(node[i], at / i);
        }
      };
  collect(base.doc, json::json_pointer());
  const json hostile[] = {
      -1,    -2,    0,          1,           3,
      255,   65536, 2147483647, 4294967295u, std::numeric_limits<std::uint64_t>::max(),
      1e300, -0.5,  "x"};
  int refused = 0;
  const auto attempt = [&](const Asset& asset, const std::string& edit) {
    SCOPED_TRACE(edit);
    try {
      expectWellFormed(loadGltf(writeGltf(dir, asset)));
    } catch (const Error& e) {
      ++refused;
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  };
  for (const json::json_pointer& pointer : numbers) {
    for (const json& value : hostile) {
      Asset asset = base;
      asset.doc[pointer] = value;
      attempt(asset, pointer.to_string() + " = " + value.dump());
    }
  }
  for (const json::json_pointer& pointer : members) {
    Asset asset = base;
    asset.doc[pointer.parent_pointer()].erase(pointer.back());
    attempt(asset, "without " + pointer.to_string());
  }
  EXPECT_GT(refused, 0);
}

// The file-system callbacks stand behind the URI checks: should a path get past those, tinygltf
// still cannot open it.
TEST(GltfLoader, FileSystemCallbacksStayInTheFolder) {
  TempDir dir;
  writeBytes(dir.file("inside.bin"), {1, 2, 3});
  gltf::LoadContext context;
  context.folder = dir.file("");
  context.folder.pop_back();  // no trailing slash, as loadGltf makes it
  const tinygltf::FsCallbacks fs = gltf::confinedFileSystem(context);
  std::vector<unsigned char> bytes;
  std::string err;
  EXPECT_TRUE(fs.FileExists(dir.file("inside.bin"), fs.user_data));
  EXPECT_TRUE(fs.ReadWholeFile(&bytes, &err, dir.file("inside.bin"), fs.user_data));
  EXPECT_EQ(bytes, (std::vector<unsigned char>{1, 2, 3}));
  EXPECT_FALSE(fs.FileExists("./inside.bin", fs.user_data));  // tinygltf's current-directory try
  EXPECT_TRUE(context.refused.empty());
  EXPECT_FALSE(fs.FileExists(dir.file("sub/../../inside.bin"), fs.user_data));
  EXPECT_NE(context.refused.find("lies outside the model's folder"), std::string::npos);
  context.refused.clear();
  EXPECT_FALSE(fs.ReadWholeFile(&bytes, &err, "/etc/hostname", fs.user_data));
  EXPECT_NE(context.refused.find("'/etc/hostname' lies outside"), std::string::npos);
  EXPECT_FALSE(fs.WriteWholeFile(&err, dir.file("new.bin"), bytes, fs.user_data));
  EXPECT_FALSE(fs::exists(dir.file("new.bin")));
}

// --- the shared sample models ---------------------------------------------------------------

TEST(GltfLoader, SharedSamples) {
  const fs::path folder = fs::path(PHONG_SHARED_DIR) / "gltf-samples";
  if (!fs::is_directory(folder)) GTEST_SKIP() << folder << " is absent";
  // The README's list of unsupported features: a sample may be refused for these only.
  const char* const kUnsupported[] = {"requires unsupported extension"};
  int loaded = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string extension = entry.path().extension().string();
    if (extension != ".gltf" && extension != ".glb") continue;
    SCOPED_TRACE(entry.path().string());
    try {
      const ModelData model = loadGltf(entry.path().string());
      ASSERT_FALSE(model.primitives.empty());
      expectWellFormed(model);
      ++loaded;
    } catch (const Error& e) {
      bool documented = false;
      for (const char* fragment : kUnsupported)
        documented |= e.message().find(fragment) != std::string::npos;
      EXPECT_TRUE(documented) << e.what();
    }
  }
  EXPECT_GT(loaded, 0);
}

TEST(GltfLoader, SharedSampleSpecifics) {
  const fs::path folder = fs::path(PHONG_SHARED_DIR) / "gltf-samples";
  if (!fs::is_directory(folder)) GTEST_SKIP() << folder << " is absent";
  const auto load = [&](const char* name) { return loadGltf((folder / name).string()); };

  const ModelData modes = load("MeshPrimitiveModes.gltf");
  EXPECT_EQ(modes.primitives.size(), 3u);
  for (const char* mode : {"POINTS", "LINES", "LINE_LOOP", "LINE_STRIP"}) {
    EXPECT_TRUE(hasWarning(modes, std::string(mode) + " skipped")) << mode;
  }
  const ModelData scenes = load("MultipleScenes.gltf");  // "scene": 1, the square
  ASSERT_EQ(scenes.primitives.size(), 1u);
  EXPECT_EQ(scenes.primitives[0].indices.size(), 6u);
  const ModelData sparse = load("SimpleSparseAccessor.gltf");
  // The base grid lies in y = 0..1; the sparse values move vertices 8, 10, 12 up to y = 2, 3, 4.
  EXPECT_FLOAT_EQ(sparse.bounds.max.y, 4.0f);
  EXPECT_TRUE(hasWarning(load("AnimatedTriangle.gltf"), "animations are ignored"));
  EXPECT_TRUE(hasWarning(load("SimpleSkin.gltf"), "skins are ignored"));
  // Its joints, not its node, place a skinned mesh: RiggedSimple's cylinder stands along +y.
  const ModelData rigged = load("RiggedSimple.gltf");
  EXPECT_NEAR(rigged.bounds.max.y, 4.575f, 1e-3f);
  EXPECT_NEAR(rigged.bounds.max.z, 1.0f, 1e-3f);
  EXPECT_TRUE(hasWarning(load("SimpleMorph.gltf"), "morph targets are ignored"));
  const ModelData textured = load("BoxTextured.gltf");
  ASSERT_EQ(textured.textures.size(), 1u);
  EXPECT_EQ(textured.textures[0].sampler.min_filter, 9986);
  EXPECT_EQ(textured.materials.at(0).base_color_texture, 0);
}

}  // namespace
}  // namespace phong
