// Private to the glTF loader: the document's shape checked against glTF 2.0's schema before
// tinygltf parses it. tinygltf 2.7 refuses a missing required member in words of its own
// ("'componentType' property is missing in Accessor.", no index), and reads an optional member of
// the wrong type as absent, without a word ("bufferView": "0" becomes no buffer view: zeros).
// Here each is refused naming its element: "accessors[0].componentType: is missing (required)".
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace phong::gltf {

// Every member the loader reads, of every top-level array's elements, has glTF's type; every
// required member is there; the references tinygltf resolves while it parses (a primitive's
// indices, an image's buffer view) exist. Throws phong::Error naming `path` and the element.
void checkDocumentShape(const nlohmann::json& document, const std::string& path);

}  // namespace phong::gltf
