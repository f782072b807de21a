// Private to the glTF loader: where the validated node hierarchy puts each mesh. Transforms are
// composed in double precision and baked into the vertices, so the renderer sees one model space.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <tiny_gltf.h>
#include <glm/glm.hpp>

#include "gltf/gltf_accessors.h"
#include "gltf/model_data.h"

namespace phong::gltf {

// Every node's transform composed with its ancestors', indexed like model.nodes.
std::vector<glm::dmat4> worldMatrices(const tinygltf::Model& model);

// The drawn nodes depth-first in file order, so that primitives come out in a stable order.
std::vector<int> drawOrder(const tinygltf::Model& model);

// A skinned mesh ignores its node's transform (glTF 2.0 §3.7.3.3): its joints place it. In the
// bind pose every joint matrix (joint world × inverse bind) is the same rigid transform, and that
// is what this returns; a rest pose other than the bind pose would need real skinning. Nothing
// when the skin cannot place anything: a joint matrix not finite, or of an absurd scale (over
// 1e6, or a determinant under 1e-12 or over 1e12): said, naming the element and the value, and
// the mesh is then drawn where its node stands. Says once, in `warnings`, what became of the skin.
std::optional<glm::dmat4> skinPlacement(const tinygltf::Model& model, int index,
                                        const std::vector<glm::dmat4>& world,
                                        const std::string& path,
                                        std::vector<std::string>& warnings);

// A primitive baked, and the bounds of its positions.
struct BakedPrimitive {
  PrimitiveData primitive;
  Bounds bounds;
};

// `local` placed by `world`: positions transformed, normals by the inverse transpose, winding kept
// counter-clockwise. Throws phong::Error naming `name` when a position becomes non-finite.
BakedPrimitive bake(const MeshPrimitive& local, const glm::dmat4& world, const std::string& name,
                    const std::string& path);

}  // namespace phong::gltf
