// Private to the glTF loader: how its messages name the parts of a file, so that every refusal
// reads "<element>: <what is wrong>" in the same words.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace phong::gltf {

// "accessors[3]"
std::string elementName(const char* array, std::size_t index);

// "meshes[2].primitives[0]"
std::string primitiveName(int mesh, int primitive);

// 'text' (in quotes unless told otherwise), shortened and without control characters: messages
// stay one line whatever the file holds.
std::string printable(std::string_view text, bool quoted = true);

}  // namespace phong::gltf
