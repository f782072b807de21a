// make_big_mesh OUT.gltf [TRIANGLES (default 1000000)] [--normals]: writes a torus of about
// TRIANGLES triangles as OUT.gltf beside OUT.bin, for the big-model benchmarks
// (bench/big_model_bench.sh). Positions and texcoords in one interleaved buffer view, u32
// indices: the layout of issue 14's 22 MB model. Without --normals the loader computes flat
// normals, as glTF requires (each triangle then gets its own three vertices); with it, smooth
// per-vertex normals are written too. Deterministic: the same bytes on every run.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace {

struct Options {
  std::string gltf_path;
  long triangles = 1000000;
  bool normals = false;
};

int usage(const char* program) {
  std::fprintf(stderr, "usage: %s OUT.gltf [TRIANGLES] [--normals]\n", program);
  return 2;
}

template <class T>
void put(std::vector<char>& out, const T& value) {
  const char* bytes = reinterpret_cast<const char*>(&value);
  out.insert(out.end(), bytes, bytes + sizeof value);
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--normals") {
      options.normals = true;
    } else if (options.gltf_path.empty()) {
      options.gltf_path = arg;
    } else {
      char* end = nullptr;
      options.triangles = std::strtol(arg.c_str(), &end, 10);
      if (*end != '\0' || options.triangles < 8) return usage(argv[0]);
    }
  }
  if (options.gltf_path.size() < 6 ||
      options.gltf_path.compare(options.gltf_path.size() - 5, 5, ".gltf") != 0) {
    return usage(argv[0]);
  }
  // A torus of u × v quads, two triangles each, u = 2v: the tube is as finely cut as the ring.
  const int v_cells = std::max(2, int(std::lround(std::sqrt(double(options.triangles) / 4.0))));
  const int u_cells = 2 * v_cells;
  const double major = 1.0, minor = 0.4, pi = 3.14159265358979323846;
  std::vector<char> vertices, indices;
  float lo[3] = {1e9f, 1e9f, 1e9f}, hi[3] = {-1e9f, -1e9f, -1e9f};
  for (int j = 0; j <= v_cells; ++j) {
    for (int i = 0; i <= u_cells; ++i) {
      const double u = 2.0 * pi * i / u_cells, v = 2.0 * pi * j / v_cells;
      const double ring = major + minor * std::cos(v);
      const float p[3] = {float(ring * std::cos(u)), float(minor * std::sin(v)),
                          float(-ring * std::sin(u))};
      for (int k = 0; k < 3; ++k) {
        put(vertices, p[k]);
        lo[k] = std::min(lo[k], p[k]);
        hi[k] = std::max(hi[k], p[k]);
      }
      if (options.normals) {
        put(vertices, float(std::cos(v) * std::cos(u)));
        put(vertices, float(std::sin(v)));
        put(vertices, float(-std::cos(v) * std::sin(u)));
      }
      put(vertices, float(4.0 * i / u_cells));  // the texture repeats 4 × 2 times
      put(vertices, float(2.0 * j / v_cells));
    }
  }
  const auto at = [&](int i, int j) { return std::uint32_t(j * (u_cells + 1) + i); };
  for (int j = 0; j < v_cells; ++j) {
    for (int i = 0; i < u_cells; ++i) {
      // Counter-clockwise seen from outside.
      for (std::uint32_t index :
           {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)}) {
        put(indices, index);
      }
    }
  }
  const long vertex_count = long(v_cells + 1) * (u_cells + 1);
  const long index_count = long(indices.size() / 4);
  const int stride = options.normals ? 32 : 20;
  std::string bin_path = options.gltf_path.substr(0, options.gltf_path.size() - 5) + ".bin";
  const std::string bin_name = bin_path.substr(bin_path.find_last_of('/') + 1);
  const std::string normal_accessor =
      options.normals ? ",\n    {\"bufferView\": 0, \"byteOffset\": 12, \"componentType\": 5126, "
                        "\"count\": " +
                            std::to_string(vertex_count) + ", \"type\": \"VEC3\"}"
                      : "";
  char json[4096];
  std::snprintf(
      json, sizeof json,
      "{\n  \"asset\": {\"version\": \"2.0\", \"generator\": \"phong-demo bench/make_big_mesh\"},\n"
      "  \"scene\": 0,\n  \"scenes\": [{\"nodes\": [0]}],\n"
      "  \"nodes\": [{\"mesh\": 0, \"name\": \"torus\"}],\n"
      "  \"meshes\": [{\"primitives\": [{\"attributes\": {\"POSITION\": 0, \"TEXCOORD_0\": 1%s},"
      " \"indices\": 2, \"material\": 0}]}],\n"
      "  \"materials\": [{\"pbrMetallicRoughness\": {\"baseColorFactor\": [0.9, 0.75, 0.5, 1]}}],\n"
      "  \"buffers\": [{\"uri\": \"%s\", \"byteLength\": %zu}],\n"
      "  \"bufferViews\": [{\"buffer\": 0, \"byteOffset\": 0, \"byteLength\": %zu, "
      "\"byteStride\": %d, \"target\": 34962},\n"
      "    {\"buffer\": 0, \"byteOffset\": %zu, \"byteLength\": %zu, \"target\": 34963}],\n"
      "  \"accessors\": [\n"
      "    {\"bufferView\": 0, \"byteOffset\": 0, \"componentType\": 5126, \"count\": %ld, "
      "\"type\": \"VEC3\", \"min\": [%.6g, %.6g, %.6g], \"max\": [%.6g, %.6g, %.6g]},\n"
      "    {\"bufferView\": 0, \"byteOffset\": %d, \"componentType\": 5126, \"count\": %ld, "
      "\"type\": \"VEC2\"},\n"
      "    {\"bufferView\": 1, \"byteOffset\": 0, \"componentType\": 5125, \"count\": %ld, "
      "\"type\": \"SCALAR\"}%s\n  ]\n}\n",
      options.normals ? ", \"NORMAL\": 3" : "", bin_name.c_str(), vertices.size() + indices.size(),
      vertices.size(), stride, vertices.size(), indices.size(), vertex_count, double(lo[0]),
      double(lo[1]), double(lo[2]), double(hi[0]), double(hi[1]), double(hi[2]),
      options.normals ? 24 : 12, vertex_count, index_count, normal_accessor.c_str());
  std::ofstream bin(bin_path, std::ios::binary), gltf(options.gltf_path, std::ios::binary);
  bin.write(vertices.data(), std::streamsize(vertices.size()));
  bin.write(indices.data(), std::streamsize(indices.size()));
  gltf << json;
  if (!bin.good() || !gltf.good()) {
    std::fprintf(stderr, "make_big_mesh: cannot write %s\n", options.gltf_path.c_str());
    return 1;
  }
  std::printf("%s: %ld triangles, %ld vertices, %zu bytes of buffer\n", options.gltf_path.c_str(),
              index_count / 3, vertex_count, vertices.size() + indices.size());
  return 0;
}
