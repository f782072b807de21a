// Private to the glTF loader: reading what validateModel() accepted. Accessors become plain
// numbers (sparse parts applied, normalised integers mapped), and each triangle primitive becomes
// a triangle list in mesh space.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace phong::gltf {

// The accessor's values, one per component, checked to be finite.
std::vector<float> readFloats(const tinygltf::Model& model, int index, const std::string& path);

using Floats = std::shared_ptr<const std::vector<float>>;

// Primitives often share one large vertex accessor: it is read once.
class AttributeCache {
 public:
  AttributeCache(const tinygltf::Model& model, const std::string& path)
      : model_(model), path_(path) {}

  Floats get(int accessor);  // null for -1

 private:
  const tinygltf::Model& model_;
  const std::string& path_;
  std::map<int, Floats> values_;
};

// One glTF primitive, read, triangulated and compacted once however many nodes instance it; mesh
// space. Its accessors may be shared with other primitives and far larger than what it uses.
struct MeshPrimitive {
  bool drawn = false;
  Floats positions;                      // xyz per accessor vertex
  Floats normals;                        // xyz per accessor vertex, or null
  Floats texcoords;                      // uv per accessor vertex, or null
  std::vector<std::uint32_t> vertices;   // the accessor vertices the triangles use, ascending
  std::vector<std::uint32_t> triangles;  // indices into `vertices`
  int material = -1;
};

// Reads meshes[mesh].primitives[index]. A primitive that is not drawn (points, lines, or no
// complete triangle) comes back with drawn = false and a warning saying why.
MeshPrimitive readPrimitive(const tinygltf::Model& model, int mesh, int index,
                            AttributeCache& attributes, const std::string& path,
                            std::vector<std::string>& warnings);

}  // namespace phong::gltf
