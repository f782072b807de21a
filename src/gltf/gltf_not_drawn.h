// What a glTF file holds that the Phong model does not draw, said once per element: a vertex
// colour, a second UV set, a metallic-roughness, normal or occlusion texture, a texture
// transform the file does not declare. Nothing of a file is left out without a word.
#pragma once

#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace phong::gltf {

// One warning per element that is not drawn as written, naming it
// ("meshes[0].primitives[0].attributes.COLOR_0: vertex colours are not drawn ...").
void sayWhatIsNotDrawn(const tinygltf::Model& model, std::vector<std::string>& warnings);

}  // namespace phong::gltf
