// Writes a MeshData as a glTF 2.0 model: NAME.gltf beside NAME.bin (external buffer) and its PNGs.
#pragma once

#include <filesystem>
#include <string>

#include "asset_meshes.h"
#include "asset_textures.h"

namespace phong::make_assets {

struct ModelSpec {
  std::string name;  // file stem and glTF name: "cube" → cube.gltf, cube.bin
  MeshData mesh;
  Rgba8Image base_color;  // written as NAME_color.png
  Rgba8Image emissive;    // written as NAME_emissive.png unless empty
};

// Throws std::runtime_error naming the file that could not be written.
void writeModel(const std::filesystem::path& models_dir, const ModelSpec& spec);

void writePng(const std::filesystem::path& path, const Rgba8Image& image);

// Writes `text` byte for byte (no newline translation), so the output is the same everywhere.
void writeFile(const std::filesystem::path& path, const std::string& text);

}  // namespace phong::make_assets
