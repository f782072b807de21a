// loadGltf() under hostile input: every number and member of the quad edited in turn, and the
// file-system callbacks that keep tinygltf inside the model's folder.
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "assets/gltf_loader.h"
#include "assets/gltf_prescan.h"
#include "support/gltf_builders.h"
#include "util/error.h"

namespace phong::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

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

}  // namespace
}  // namespace phong::test
