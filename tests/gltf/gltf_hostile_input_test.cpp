// loadGltf() under hostile input: every number and member of the quad edited in turn, the
// file-system callbacks that keep tinygltf inside the model's folder, and small files that would
// cost far more than their size (deep nesting, huge accessors without data, many instances).
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gltf/gltf_loader.h"
#include "gltf/gltf_prescan.h"
#include "support/gltf_builders.h"
#include "util/error.h"

namespace phong::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

long peakResidentKiB() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;  // KiB on Linux
}

// The quad's accessor `quad_accessor` (0..2: POSITION, NORMAL, TEXCOORD_0) stretched to `count`
// elements: no bufferView, so zeros, but for the quad's four values patched in by its sparse part.
int addStretchedCopy(Asset& a, int quad_accessor, std::size_t count) {
  const std::uint8_t targets[] = {0, 1, 2, 3};
  json accessor = a.doc["accessors"][quad_accessor];
  accessor.erase("bufferView");
  accessor["count"] = count;
  accessor["sparse"] = {
      {"count", 4},
      {"indices", {{"bufferView", a.addView(targets, 4)}, {"componentType", kU8}}},
      {"values", {{"bufferView", quad_accessor}}}};
  a.doc["accessors"].push_back(accessor);
  return int(a.doc["accessors"].size()) - 1;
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

// The nesting limit counts the document itself as level 1; 64 levels load, as .gltf and .glb
// (65 are refused: GltfMalformed.IsRefusedWithElementAndFile/JsonNestedOneLevelTooDeep).
TEST(GltfLoader, JsonNestedToTheLimitLoads) {
  TempDir dir;
  Asset asset = makeQuad();
  asset.doc["nodes"][0]["extras"] = asset.rawJson(nestedArrays(61));  // 3 + 61 levels
  const std::string glb = dir.file("model.glb");
  writeBytes(glb, glbBytes(asset));
  for (const std::string& path : {writeGltf(dir, asset), glb}) {
    SCOPED_TRACE(path);
    expectWellFormed(loadGltf(path));
  }
}

// A few hundred bytes of accessors without a bufferView, each claiming 50 M vertices while the
// indices use 4: refused from their counts before anything is read (4 of them took 4 s and
// 2.4 GB, 40 ended in std::bad_alloc).
TEST(GltfLoader, HugeUnusedAccessorsAreRefusedBeforeReading) {
  TempDir dir;
  for (const int accessors : {4, 40}) {
    SCOPED_TRACE(std::to_string(accessors) + " accessors");
    Asset asset = makeQuad();
    for (int k = 0; k < accessors; ++k) {
      asset.doc["accessors"].push_back(
          {{"componentType", kFloat}, {"count", 50000000}, {"type", "VEC3"}});
      asset.doc["meshes"][0]["primitives"][k] = {{"attributes", {{"POSITION", 4 + k}}},
                                                 {"indices", 3}};
    }
    const std::string path = writeGltf(dir, asset);
    const long peak_before = peakResidentKiB();
    const auto start = std::chrono::steady_clock::now();
    try {
      loadGltf(path);
      ADD_FAILURE() << path << " loaded";
    } catch (const Error& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_NE(e.message().find("the accessors the scene reads decode to"), std::string::npos)
          << e.what();
    }
    EXPECT_LT(secondsSince(start), 5.0);
    EXPECT_LT(peakResidentKiB() - peak_before, 256 << 10) << "KiB more at the peak";
  }
}

// The read budget counts an accessor once however many primitives share it: 40 primitives on one
// accessor of 3 M vertices (36 MB) load; on 40 such accessors (1.4 GB) they are refused.
TEST(GltfLoader, SharedAccessorsAreBudgetedOnce) {
  TempDir dir;
  for (const bool shared : {true, false}) {
    SCOPED_TRACE(shared ? "shared" : "distinct");
    Asset asset = makeQuad();
    const int position = addStretchedCopy(asset, 0, 3000000);
    for (int k = 0; k < 40; ++k) {
      asset.doc["meshes"][0]["primitives"][k] = {
          {"attributes", {{"POSITION", shared ? position : addStretchedCopy(asset, 0, 3000000)}}},
          {"indices", 3}};
    }
    const std::string path = writeGltf(dir, asset);
    if (!shared) {
      try {
        loadGltf(path);
        ADD_FAILURE() << path << " loaded";
      } catch (const Error& e) {
        EXPECT_NE(e.message().find("decode to 1374 MiB, more than the limit"), std::string::npos)
            << e.what();
      }
      continue;
    }
    const ModelData model = loadGltf(path);
    expectWellFormed(model);
    ASSERT_EQ(model.primitives.size(), 40u);
    for (const PrimitiveData& primitive : model.primitives) {
      EXPECT_EQ(primitive.vertices.size(), 6u);  // flat: two triangles of their own
    }
    expectVec(model.bounds.min, glm::vec3(0, 0, 0));
    expectVec(model.bounds.max, glm::vec3(1, 1, 0));
  }
}

// Many nodes instance one mesh whose accessors are far larger than the 4 vertices it uses: those
// are found once per primitive, not once per node (with 2000 nodes on 3 M vertices that took 8 s).
TEST(GltfLoader, ManyInstancesOfAMeshOnLargeAccessorsLoadQuickly) {
  TempDir dir;
  constexpr std::size_t kVertices = 3000000;
  constexpr int kInstances = 2000;
  Asset asset = makeQuad();
  json& attributes = asset.primitive()["attributes"];
  attributes["POSITION"] = addStretchedCopy(asset, 0, kVertices);
  attributes["NORMAL"] = addStretchedCopy(asset, 1, kVertices);
  attributes["TEXCOORD_0"] = addStretchedCopy(asset, 2, kVertices);
  asset.doc["nodes"] = json::array();
  asset.doc["scenes"][0]["nodes"] = json::array();
  for (int i = 0; i < kInstances; ++i) {
    asset.doc["nodes"].push_back({{"mesh", 0}, {"translation", {2 * i, 0, 0}}});
    asset.doc["scenes"][0]["nodes"].push_back(i);
  }
  const std::string path = writeGltf(dir, asset);
  const auto start = std::chrono::steady_clock::now();
  const ModelData model = loadGltf(path);
  EXPECT_LT(secondsSince(start), 5.0);
  expectWellFormed(model);
  ASSERT_EQ(model.primitives.size(), std::size_t(kInstances));
  for (int i = 0; i < kInstances; ++i) {
    SCOPED_TRACE("instance " + std::to_string(i));
    const PrimitiveData& primitive = model.primitives[i];
    ASSERT_EQ(primitive.vertices.size(), 4u);
    EXPECT_EQ(primitive.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
    for (int v = 0; v < 4; ++v) {
      expectVec(primitive.vertices[v].position,
                glm::vec3(kPositions[3 * v] + 2 * i, kPositions[3 * v + 1], 0));
      expectVec(primitive.vertices[v].normal, glm::vec3(0, 0, 1));
      EXPECT_EQ(primitive.vertices[v].texcoord,
                glm::vec2(kTexcoords[2 * v], kTexcoords[2 * v + 1]));
    }
  }
}

// What the process currently maps, in bytes.
std::uint64_t addressSpaceBytes() {
  std::ifstream statm("/proc/self/statm");
  std::uint64_t pages = 0;
  statm >> pages;
  return pages * std::uint64_t(::sysconf(_SC_PAGESIZE));
}

// gcc says __SANITIZE_ADDRESS__, clang __has_feature(address_sanitizer).
#if defined(__SANITIZE_ADDRESS__)
#define PHONG_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PHONG_UNDER_ASAN 1
#endif
#endif
#ifndef PHONG_UNDER_ASAN
#define PHONG_UNDER_ASAN 0
#endif

// Within the budgets a model may still need more memory than is left: that is an error naming
// the file like any other (it was "std::bad_alloc" alone). 600 MB against 256 MB to spare.
TEST(GltfLoaderDeathTest, OutOfMemoryIsAnErrorNamingTheFile) {
#if PHONG_UNDER_ASAN
  GTEST_SKIP() << "AddressSanitizer's shadow memory does not fit under RLIMIT_AS";
#endif
  TempDir dir;
  Asset asset = makeQuad();
  asset.primitive()["attributes"] = {{"POSITION", addStretchedCopy(asset, 0, 50000000)}};
  const std::string path = writeGltf(dir, asset);
  EXPECT_EXIT(
      {
        rlimit limit{};
        ::getrlimit(RLIMIT_AS, &limit);
        limit.rlim_cur =
            std::min<rlim_t>(addressSpaceBytes() + (rlim_t(256) << 20), limit.rlim_max);
        if (::setrlimit(RLIMIT_AS, &limit) != 0) std::_Exit(3);
        try {
          loadGltf(path);
        } catch (const Error& e) {
          std::fprintf(stderr, "%s\n", e.what());
          std::_Exit(e.file() == path && e.message() == "out of memory while loading" ? 0 : 1);
        } catch (...) {
          std::_Exit(4);
        }
        std::_Exit(2);
      },
      ::testing::ExitedWithCode(0), "out of memory while loading");
}

}  // namespace
}  // namespace phong::test
