// The scene files shipped in assets/scenes/, as text in the scene-file schema (src/scene/).
#pragma once

#include <string>

namespace phong::make_assets {

std::string defaultSceneJson();  // the textured cube under one light of each type
// The report's lights, exactly (docs: "The report's scene"), on the sphere or another mesh.
std::string reportSceneJson(const std::string& mesh = "../models/sphere.gltf");
std::string floorSceneJson();  // attenuation falloff and a spot cone on the floor

}  // namespace phong::make_assets
