// loadGltf() on valid models built in code (support/gltf_builders.h), converted exactly: index
// widths, node transforms and winding, flat normals, strips and fans, samplers, sparse accessors,
// scene selection, external files, GLB.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include "gltf/gltf_loader.h"
#include "image/image.h"
#include "support/gltf_builders.h"

namespace phong::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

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
  EXPECT_TRUE(quad.indices.empty());  // three by three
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

// Nothing of a file is left out without a word: each element the Phong model does not draw is
// said once, by its path in the file (issue 38).
TEST(GltfLoader, WhatIsNotDrawnIsSaidOnceNamingItsElement) {
  TempDir dir;
  Asset asset = makeQuad();
  asset.primitive()["attributes"]["COLOR_0"] = 1;     // the normals' VEC3s, as colours
  asset.primitive()["attributes"]["TEXCOORD_1"] = 2;  // the uvs again
  json& material = asset.doc["materials"][0];
  material["pbrMetallicRoughness"]["metallicRoughnessTexture"] = {{"index", 0}};
  material["normalTexture"] = {{"index", 0}};
  material["occlusionTexture"] = {{"index", 0}};
  material["pbrMetallicRoughness"]["baseColorTexture"]["extensions"] = {
      {"KHR_texture_transform", {{"scale", {2, 2}}}}};
  const ModelData model = loadGltf(writeGltf(dir, asset));
  const auto count = [&](const std::string& part) {
    return std::count_if(model.warnings.begin(), model.warnings.end(),
                         [&](const std::string& w) { return w.find(part) != std::string::npos; });
  };
  EXPECT_EQ(count("meshes[0].primitives[0].attributes.COLOR_0: vertex colours are not drawn"), 1);
  EXPECT_EQ(count("meshes[0].primitives[0].attributes.TEXCOORD_1: not drawn"), 1);
  EXPECT_EQ(count("materials[0].pbrMetallicRoughness.metallicRoughnessTexture: not drawn"), 1);
  EXPECT_EQ(count("materials[0].normalTexture: not drawn"), 1);
  EXPECT_EQ(count("materials[0].occlusionTexture: not drawn"), 1);
  EXPECT_EQ(count("materials[0].pbrMetallicRoughness.baseColorTexture.extensions."
                  "KHR_texture_transform: not in extensionsUsed"),
            1);
  // Declared, the extension is said once as the file's, not per texture.
  asset.doc["extensionsUsed"] = {"KHR_texture_transform"};
  const ModelData declared = loadGltf(writeGltf(dir, asset));
  EXPECT_TRUE(hasWarning(declared, "extension KHR_texture_transform is ignored"));
  EXPECT_FALSE(hasWarning(declared, "not in extensionsUsed"));
}

// A skin whose joint matrix is absurd (tinygltf's regression/unassigned-skeleton.gltf: a garbage
// inverseBindMatrices[0]) is said with its element and value, and the mesh is drawn where its
// node stands, not refused for a size the garbage gave it.
// A mesh on a node that no scene holds is not drawn, and said; so is a scene not drawn.
TEST(GltfLoader, AMeshInNoSceneAndASceneNotDrawnAreSaid) {
  TempDir dir;
  Asset asset = makeQuad();
  asset.doc["nodes"].push_back({{"mesh", 0}, {"translation", {5, 0, 0}}});
  asset.doc["nodes"].push_back({{"mesh", 0}, {"translation", {0, 5, 0}}});
  asset.doc["scenes"].push_back({{"nodes", {2}}});
  const ModelData model = loadGltf(writeGltf(dir, asset));
  EXPECT_EQ(model.primitives.size(), 1u);
  EXPECT_TRUE(hasWarning(model, "nodes[1]: its mesh 0 is not drawn (the node is in no scene)"));
  EXPECT_TRUE(hasWarning(model,
                         "scenes[1]: not drawn (one scene is drawn: scenes[0], the "
                         "file's \"scene\")"));
  EXPECT_FALSE(hasWarning(model, "nodes[2]"));  // in scenes[1], said with it
}

TEST(GltfLoader, AnAbsurdSkinIsLeftOutAndSaid) {
  TempDir dir;
  Asset asset = makeQuad();
  float matrix[16] = {1e18f, 0, 0, 0, 0, 1e18f, 0, 0, 0, 0, 1e18f, 0, 0, 0, 0, 1};
  const int view = asset.addView(matrix, sizeof matrix);
  const int accessor = asset.addAccessor(view, kFloat, 1, "MAT4");
  asset.doc["nodes"].push_back({{"translation", {0, 0, 0}}});
  asset.doc["skins"] = {{{"joints", {1}}, {"inverseBindMatrices", accessor}}};
  asset.doc["nodes"][0]["skin"] = 0;
  asset.doc["scenes"][0]["nodes"] = {0, 1};
  const ModelData model = loadGltf(writeGltf(dir, asset));
  EXPECT_TRUE(hasWarning(model,
                         "skins[0].inverseBindMatrices[0]: joint 0's matrix has a value "
                         "of 1e+18: the skin is left out"));
  EXPECT_EQ(model.bounds.min, glm::vec3(0, 0, 0));  // the quad where its node stands
  EXPECT_EQ(model.bounds.max, glm::vec3(1, 1, 0));
  EXPECT_FALSE(hasWarning(model, "drawn rigidly with joint 0"));
}

}  // namespace
}  // namespace phong::test
