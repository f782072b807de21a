# phong-make-assets: regenerates the committed default assets (scripts/make-assets.sh runs it).
# Not part of the default build: users get the generated files from assets/ and need not build it.
add_executable(phong-make-assets EXCLUDE_FROM_ALL
  make_assets.cpp
  asset_meshes.cpp
  asset_textures.cpp
  asset_gltf.cpp
  asset_scenes.cpp
  asset_json.cpp)
# Debian's libstb carries stb_image_write's implementation: no STB_IMAGE_WRITE_IMPLEMENTATION here.
target_link_libraries(phong-make-assets PRIVATE
  nlohmann_json::nlohmann_json glm::glm PkgConfig::STB phong_warnings)
