// phong-make-assets OUTPUT_ASSETS_DIR: writes the project's default models, textures and scenes.
// Everything is procedural (the project ships no third-party data) and deterministic: the same
// bytes on every run, so regenerating the committed assets/ leaves git with nothing to commit.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "asset_gltf.h"
#include "asset_meshes.h"
#include "asset_scenes.h"
#include "asset_textures.h"

namespace fs = std::filesystem;
using namespace phong::make_assets;

namespace {

void generate(const fs::path& assets_dir) {
  const fs::path models = assets_dir / "models";
  const fs::path scenes = assets_dir / "scenes";
  fs::create_directories(models);
  fs::create_directories(scenes);

  writeModel(models, {"cube", makeCube(), makeCubeColorTexture(), makeCubeEmissiveTexture()});
  // 64 × 32 keeps the silhouette round at 800 × 600 and the vertex count within u16 indices.
  writeModel(models, {"sphere", makeSphere(64, 32), makeSphereColorTexture(), {}});
  // Gouraud's sphere (the models lesson): 16 × 8, coarse enough that the sum at its vertices
  // breaks the highlight up into the triangles' shapes, with the same texture.
  writeModel(models, {"sphere_coarse", makeSphere(16, 8), makeSphereColorTexture(), {}});
  // 20 × 20 units in 0.5-unit quads, so even per-vertex lighting would follow the falloff; one
  // texture repeat covers 4 units, a tile 1 unit.
  writeModel(models, {"floor", makeFloor(20.0f, 40, 5.0f), makeFloorColorTexture(), {}});

  writeFile(scenes / "default.json", defaultSceneJson());
  writeFile(scenes / "report.json", reportSceneJson());
  writeFile(scenes / "report_coarse.json", reportSceneJson("../models/sphere_coarse.gltf"));
  writeFile(scenes / "floor.json", floorSceneJson());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::fprintf(stderr,
                 "usage: %s OUTPUT_ASSETS_DIR\n"
                 "Writes models/{cube,sphere,sphere_coarse,floor}.gltf (+ .bin, PNG textures)\n"
                 "and scenes/{default,report,report_coarse,floor}.json under OUTPUT_ASSETS_DIR.\n",
                 argc > 0 ? argv[0] : "phong-make-assets");
    return argc == 2 ? 0 : 2;
  }
  try {
    generate(argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "phong-make-assets: %s\n", e.what());
    return 1;
  }
  return 0;
}
