// CPU-side meshes and materials, as the glTF loader returns them and the renderer uploads them.
// Plain data: no GL, no tinygltf.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "image/image.h"

namespace phong {

struct Vertex {
  glm::vec3 position{0.0f};  // model space, node transforms already applied
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
  glm::vec2 texcoord{0.0f};
};

// The glTF sampler enums are GL's own numbers; keeping them as plain ints keeps GL out of here.
struct SamplerData {
  int wrap_s = 10497;     // GL_REPEAT
  int wrap_t = 10497;     // GL_REPEAT
  int min_filter = 9987;  // GL_LINEAR_MIPMAP_LINEAR
  int mag_filter = 9729;  // GL_LINEAR
};

struct TextureData {
  ImageRGBA8 image;
  SamplerData sampler;
  std::string name;  // for messages
  // Levels 1..n below `image`, when the sampler minifies through mipmaps: filled by
  // prepareMipmaps() (CPU work a loading thread can do while the GL context is being made).
  std::vector<ImageRGBA8> mip_levels;
};

struct MaterialData {
  glm::vec4 base_color_factor{1.0f};  // multiplies the base-colour texture: Kd
  int base_color_texture = -1;        // index into ModelData::textures, -1 none
  glm::vec3 emissive_factor{0.0f};    // multiplies the emissive texture: Ke
  int emissive_texture = -1;
  // glTF: single-sided faces are culled from behind; double-sided ones are lit from behind with
  // the normal turned towards the viewer.
  bool double_sided = false;
  std::string name;
};

struct PrimitiveData {
  std::vector<Vertex> vertices;
  // Triangle list; every value < vertices.size(). Empty: the vertices taken three by three, each
  // triangle its own (a model without normals, shaded flat), as glTF's primitive without indices.
  std::vector<std::uint32_t> indices;
  int material = -1;          // index into ModelData::materials, -1 = glTF default
  bool has_texcoords = true;  // false: textures are not sampled (factor alone)
};

struct Bounds {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
  glm::vec3 center() const { return 0.5f * (min + max); }
  float radius() const { return 0.5f * glm::length(max - min); }
};

// A KHR_lights_punctual light as the file gives it, placed by its node: physical units, world
// space. load/model_lights.h maps it to the demo's Phong parameters.
struct ModelLight {
  enum class Type { Point, Spot, Directional };
  Type type = Type::Point;
  std::string name;     // the light's name, else its node's; "" when neither has one
  int light_index = 0;  // in the file's KHR_lights_punctual.lights
  int node_index = 0;   // the node that places it
  glm::vec3 color{1.0f};
  float intensity = 1.0f;                           // candela (point, spot) or lux (directional)
  float range = 0.0f;                               // 0: infinite
  float inner_cone = 0.0f, outer_cone = 0.785398f;  // radians, spot only
  glm::vec3 position{0.0f};                         // the node's world translation
  glm::vec3 direction{0.0f, 0.0f, -1.0f};           // the node's −Z in world space, unit
};

// A glTF camera placed by its node (world space).
struct ModelCamera {
  std::string name;
  int camera_index = 0;
  bool perspective = true;
  float yfov = 0.8f;             // radians
  float znear = 0.1f, zfar = 0;  // zfar 0: infinite
  glm::vec3 position{0.0f};
  glm::vec3 forward{0.0f, 0.0f, -1.0f};  // the node's −Z, unit
  glm::vec3 up{0.0f, 1.0f, 0.0f};        // the node's +Y, unit
};

struct ModelData {
  std::vector<ModelLight> lights;    // KHR_lights_punctual on the drawn scene's nodes
  std::vector<ModelCamera> cameras;  // the cameras on the drawn scene's nodes, in node order
  std::vector<PrimitiveData> primitives;
  std::vector<MaterialData> materials;
  std::vector<TextureData> textures;
  Bounds bounds;                      // over all vertex positions
  std::vector<std::string> warnings;  // e.g. skipped non-triangle primitives
};

// True for the GL min filters that read mipmaps (GL_*_MIPMAP_*).
bool usesMipmaps(int min_filter);

// Builds TextureData::mip_levels for every texture that needs them and has none yet.
void prepareMipmaps(ModelData& model);

}  // namespace phong
