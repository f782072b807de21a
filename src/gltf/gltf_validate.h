// Private to the glTF loader: the checks made once tinygltf has parsed. tinygltf 2.7 checks
// neither accessor bounds, index ranges nor image buffer views, so nothing it produces is used
// before validateModel() has accepted it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace phong::gltf {

// Throws phong::Error(path, "<element>: <what is wrong>") on the first problem found.
void validateModel(const tinygltf::Model& model, const std::string& path);

// The nodes loadGltf draws: the default scene's, else scene 0's, else every root node.
std::vector<int> drawnRoots(const tinygltf::Model& model);

// Bytes one element of the accessor occupies, with the column padding of small matrices.
std::uint64_t elementSize(const tinygltf::Accessor& accessor);

// The data-dependent checks, made when the converter has read an accessor.
void checkFinite(const std::vector<float>& values, int accessor, const std::string& path);
void checkIndexValues(const std::vector<std::uint32_t>& indices, std::size_t vertex_count,
                      const std::string& primitive, const std::string& path);

}  // namespace phong::gltf
