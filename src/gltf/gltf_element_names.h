// Private to the glTF loader: how its messages name the parts of a file, so that every refusal
// reads "<element>: <what is wrong>" in the same words.
#pragma once

#include "util/text.h"

#include <cstddef>
#include <string>
#include <string_view>

namespace phong::gltf {

// "accessors[3]"
std::string elementName(const char* array, std::size_t index);

// "meshes[2].primitives[0]"
std::string primitiveName(int mesh, int primitive);

// "buffer 3 out of range (1 buffers)": a reference to an element the file does not have.
std::string outOfRange(const std::string& field, long long value, std::size_t count,
                       const char* target);

// Text from the file, made safe for a one-line message (util/text.h).
using phong::printable;

}  // namespace phong::gltf
