#include "asset_meshes.h"

#include <cmath>

#include <glm/gtc/constants.hpp>

namespace phong::make_assets {
namespace {

std::uint16_t index16(std::size_t i) { return static_cast<std::uint16_t>(i); }

// Two triangles over a quad given counter-clockwise as seen from its front.
void addQuad(MeshData& mesh, std::size_t a, std::size_t b, std::size_t c, std::size_t d) {
  mesh.indices.insert(mesh.indices.end(),
                      {index16(a), index16(b), index16(c), index16(a), index16(c), index16(d)});
}

}  // namespace

MeshData makeCube() {
  struct Face {
    glm::vec3 normal, right, up;  // right × up = normal keeps the winding counter-clockwise
  };
  const Face faces[6] = {
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},    // +Z front
      {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},   // +X right
      {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},  // −Z back
      {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},   // −X left
      {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},   // +Y top
      {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},   // −Y bottom
  };
  // Corners in (right, up) coordinates, counter-clockwise from bottom-left.
  const glm::vec2 corners[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  MeshData mesh;
  for (const Face& face : faces) {
    const std::size_t first = mesh.positions.size();
    for (const glm::vec2& c : corners) {
      mesh.positions.push_back(face.normal + c.x * face.right + c.y * face.up);
      mesh.normals.push_back(face.normal);
      // Image rows run downwards, so "up" on the face is v = 0.
      mesh.texcoords.push_back({0.5f * (c.x + 1.0f), 0.5f * (1.0f - c.y)});
    }
    addQuad(mesh, first, first + 1, first + 2, first + 3);
  }
  return mesh;
}

MeshData makeSphere(int segments, int rings) {
  MeshData mesh;
  const float pi = glm::pi<float>();
  // Rows of vertices from the north pole (v = 0) to the south pole (v = 1). The pole rows have one
  // vertex per segment, at the segment's middle U, so the texture does not twist into the pole;
  // the other rows have segments + 1 vertices because the seam needs both U = 0 and U = 1.
  auto rowStart = [&](int ring) -> std::size_t {
    if (ring == 0) return 0;
    return static_cast<std::size_t>(segments) + static_cast<std::size_t>(ring - 1) * (segments + 1);
  };
  for (int ring = 0; ring <= rings; ++ring) {
    const bool pole = ring == 0 || ring == rings;
    const float v = static_cast<float>(ring) / rings;
    const float polar = pi * v;  // from +Y
    const int count = pole ? segments : segments + 1;
    for (int seg = 0; seg < count; ++seg) {
      const float u = (pole ? seg + 0.5f : static_cast<float>(seg)) / segments;
      const float azimuth = 2.0f * pi * (u - 0.5f);  // 0 at +Z, growing towards +X
      glm::vec3 n(std::sin(polar) * std::sin(azimuth), std::cos(polar),
                  std::sin(polar) * std::cos(azimuth));
      if (pole) n = {0.0f, ring == 0 ? 1.0f : -1.0f, 0.0f};  // exact, not sin(π) ≈ 1e-8
      mesh.positions.push_back(n);
      mesh.normals.push_back(n);
      mesh.texcoords.push_back({u, v});
    }
  }
  for (int ring = 0; ring < rings; ++ring) {
    const std::size_t top = rowStart(ring), bottom = rowStart(ring + 1);
    for (int seg = 0; seg < segments; ++seg) {
      const std::size_t s = static_cast<std::size_t>(seg);
      if (ring == 0) {
        mesh.indices.insert(mesh.indices.end(),
                            {index16(top + s), index16(bottom + s), index16(bottom + s + 1)});
      } else if (ring == rings - 1) {
        mesh.indices.insert(mesh.indices.end(),
                            {index16(top + s), index16(bottom + s), index16(top + s + 1)});
      } else {
        // Seen from outside, U grows to the right and V downwards.
        addQuad(mesh, bottom + s, bottom + s + 1, top + s + 1, top + s);
      }
    }
  }
  return mesh;
}

MeshData makeFloor(float size, int cells, float repeats) {
  MeshData mesh;
  const int side = cells + 1;
  for (int row = 0; row < side; ++row) {
    for (int col = 0; col < side; ++col) {
      const float s = static_cast<float>(col) / cells, t = static_cast<float>(row) / cells;
      mesh.positions.push_back({(s - 0.5f) * size, 0.0f, (t - 0.5f) * size});
      mesh.normals.push_back({0.0f, 1.0f, 0.0f});
      mesh.texcoords.push_back({s * repeats, t * repeats});
    }
  }
  for (int row = 0; row < cells; ++row) {
    for (int col = 0; col < cells; ++col) {
      const std::size_t far = static_cast<std::size_t>(row) * side + col;  // smaller z
      const std::size_t near = far + side;
      // Seen from above with −Z up: near-left, near-right, far-right, far-left is
      // counter-clockwise.
      addQuad(mesh, near, near + 1, far + 1, far);
    }
  }
  return mesh;
}

}  // namespace phong::make_assets
