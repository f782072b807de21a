// Procedural triangle meshes for the default models. Triangles wind counter-clockwise seen from
// outside (glTF's front face); texcoords follow glTF: (0, 0) is the top-left of the image.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace phong::make_assets {

struct MeshData {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> texcoords;
  std::vector<std::uint16_t> indices;  // every mesh here has fewer than 65536 vertices
};

// Edge 2, centred at the origin: 4 vertices per face, so each face has its own normal and the whole
// texture, upright when the face is seen from outside (top: far edge up; bottom: front edge up).
MeshData makeCube();

// Radius 1; `segments` around Y, `rings` from pole to pole. U runs west to east with the seam at
// −Z (the back), so a camera on +Z sees the middle of the texture.
MeshData makeSphere(int segments, int rings);

// A `size` × `size` square at y = 0 facing +Y, `cells` × `cells` quads, the texture repeated
// `repeats` times along each side; V grows towards +Z so the image reads upright from the front.
MeshData makeFloor(float size, int cells, float repeats);

}  // namespace phong::make_assets
