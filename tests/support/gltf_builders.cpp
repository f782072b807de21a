#include "gltf_builders.h"

#include <stdlib.h>

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <utility>

#include <gtest/gtest.h>

namespace phong::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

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

void appendU32(std::vector<std::uint8_t>& out, std::uint32_t value) {
  for (int b = 0; b < 4; ++b) out.push_back(std::uint8_t(value >> (8 * b)));
}

std::string rawPlaceholder(std::size_t index) { return "@raw-json-" + std::to_string(index) + "@"; }

// The document as written: dumped, with rawJson() placeholders replaced by what they stand for.
std::string documentText(const Asset& asset) {
  std::string text = asset.doc.dump();
  for (std::size_t i = 0; i < asset.raw.size(); ++i) {
    const std::string placeholder = json(rawPlaceholder(i)).dump();
    const std::size_t at = text.find(placeholder);
    if (at == std::string::npos) throw std::logic_error("rawJson placeholder not in the document");
    text.replace(at, placeholder.size(), asset.raw[i]);
  }
  return text;
}

}  // namespace

std::string Asset::rawJson(std::string json) {
  raw.push_back(std::move(json));
  return rawPlaceholder(raw.size() - 1);
}

std::string nestedArrays(std::size_t depth) {
  return std::string(depth, '[') + std::string(depth, ']');
}

TempDir::TempDir() {
  std::string pattern = (fs::temp_directory_path() / "phong-gltf-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

void writeBytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

int Asset::addView(const void* data, std::size_t size) {
  while (bin.size() % 4 != 0) bin.push_back(0);
  view_offsets.push_back(bin.size());
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  bin.insert(bin.end(), bytes, bytes + size);
  doc["bufferViews"].push_back(
      {{"buffer", 0}, {"byteOffset", view_offsets.back()}, {"byteLength", size}});
  return int(view_offsets.size()) - 1;
}

int Asset::addAccessor(int view, int component, std::size_t count, const char* type,
                       bool normalized) {
  json accessor = {
      {"bufferView", view}, {"componentType", component}, {"count", count}, {"type", type}};
  if (normalized) accessor["normalized"] = true;
  doc["accessors"].push_back(accessor);
  return int(doc["accessors"].size()) - 1;
}

ImageRGBA8 checkerImage() {
  ImageRGBA8 image;
  image.width = image.height = 2;
  image.pixels = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
  return image;
}

Asset makeQuad(int index_type) {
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

std::string writeGltf(const TempDir& dir, Asset asset, const std::string& name) {
  json& buffer = asset.doc["buffers"][0];
  if (!buffer.contains("uri")) {
    buffer["uri"] = "data:application/octet-stream;base64," + base64(asset.bin);
    buffer["byteLength"] = asset.bin.size();
  }
  const std::string text = documentText(asset);
  const std::string path = dir.file(name);
  writeBytes(path, std::vector<std::uint8_t>(text.begin(), text.end()));
  return path;
}

std::vector<std::uint8_t> glbBytes(Asset asset, std::uint32_t version, int bin_slack) {
  asset.doc["buffers"][0]["byteLength"] = asset.bin.size();
  std::string text = documentText(asset);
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

void expectWellFormed(const ModelData& model) {
  for (const PrimitiveData& primitive : model.primitives) {
    // No indices: the vertices three by three (a flat-shaded model's).
    ASSERT_FALSE(primitive.indices.empty() && primitive.vertices.empty());
    const std::size_t corners =
        primitive.indices.empty() ? primitive.vertices.size() : primitive.indices.size();
    EXPECT_EQ(corners % 3, 0u);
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

}  // namespace phong::test
