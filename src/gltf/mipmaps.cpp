#include "gltf/model_data.h"

namespace phong {

bool usesMipmaps(int min_filter) {
  // GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR,
  // GL_LINEAR_MIPMAP_LINEAR: the glTF sampler enums are GL's.
  return min_filter >= 0x2700 && min_filter <= 0x2703;
}

void prepareMipmaps(ModelData& model) {
  for (TextureData& texture : model.textures) {
    if (!usesMipmaps(texture.sampler.min_filter) || !texture.mip_levels.empty()) continue;
    texture.mip_levels = buildMipLevels(texture.image);
  }
}

}  // namespace phong
