// Small glTF models built in code for the loader's tests: a textured quad whose every field is
// known, variants broken one field at a time, and the files they are written to (.gltf with the
// buffer as a data URI, or .glb), plus the checks every loaded model must pass.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "gltf/model_data.h"
#include "image/image.h"

namespace phong::test {

// glTF componentType values.
constexpr int kU8 = 5121, kU16 = 5123, kU32 = 5125, kFloat = 5126;

// A fresh directory under the system's temporary folder, removed with everything in it.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

void writeBytes(const std::string& path, const std::vector<std::uint8_t>& bytes);

// A glTF document and the bytes of its one buffer. The quad's fixed layout (accessors and
// bufferViews alike): 0 POSITION, 1 NORMAL, 2 TEXCOORD_0, 3 indices, then bufferView 4 the PNG.
struct Asset {
  nlohmann::json doc;
  std::vector<std::uint8_t> bin;
  std::vector<std::size_t> view_offsets;

  // Appends `size` bytes to the buffer (4-byte aligned) and a bufferView over them.
  int addView(const void* data, std::size_t size);
  int addAccessor(int view, int component, std::size_t count, const char* type,
                  bool normalized = false);
  // Overwrites the buffer at `byte` within bufferView `view`.
  template <class T>
  void poke(int view, std::size_t byte, T value) {
    std::memcpy(&bin[view_offsets[view] + byte], &value, sizeof value);
  }
  nlohmann::json& primitive() { return doc["meshes"][0]["primitives"][0]; }
  // A placeholder for `json`, spliced verbatim into the file in its place: for documents nested
  // deeper than nlohmann's recursive copy and dump can take as a json value.
  std::string rawJson(std::string json);

  std::vector<std::string> raw;  // what rawJson() placeholders stand for
};

// `depth` empty arrays nested in one another, as JSON text.
std::string nestedArrays(std::size_t depth);

// The quad's 2×2 base-colour and emissive image: red, green / blue, white.
ImageRGBA8 checkerImage();

// The quad's corners in the z = 0 plane, counter-clockwise from the origin, and their uvs.
inline constexpr float kPositions[] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
inline constexpr float kTexcoords[] = {0, 1, 1, 1, 1, 0, 0, 0};

// Two triangles with normals, uvs, `index_type` indices, and material 0 using the checker image
// as base colour and emissive texture through sampler 0.
Asset makeQuad(int index_type = kU16);

// Non-indexed geometry from `count` of kPositions' vertices (wrapping), no normals or image.
Asset makeBare(int count, int mode);

// Writes `asset` as a .gltf in `dir`, its buffer as a data URI unless it names one; the path.
std::string writeGltf(const TempDir& dir, Asset asset, const std::string& name = "model.gltf");

// GLB: 12-byte header, JSON chunk (space-padded), BIN chunk (zero-padded). `bin_slack` lies in
// the BIN chunk's length field, to test what tinygltf 2.7 alone would read past the file.
std::vector<std::uint8_t> glbBytes(Asset asset, std::uint32_t version = 2, int bin_slack = 0);

// What the renderer relies on, whatever the file.
void expectWellFormed(const ModelData& model);

void expectVec(const glm::vec3& actual, const glm::vec3& expected);

bool hasWarning(const ModelData& model, const std::string& fragment);

}  // namespace phong::test
