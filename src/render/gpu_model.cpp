#include "render/gpu_model.h"

#include <cstddef>

namespace phong {
namespace {

bool usesMipmaps(int min_filter) {
  return min_filter == GL_NEAREST_MIPMAP_NEAREST || min_filter == GL_LINEAR_MIPMAP_NEAREST ||
         min_filter == GL_NEAREST_MIPMAP_LINEAR || min_filter == GL_LINEAR_MIPMAP_LINEAR;
}

GlTexture uploadTexture(const ImageRGBA8& image, const SamplerData& sampler) {
  GlTexture texture(genTexture());
  glBindTexture(GL_TEXTURE_2D, texture.get());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // Rows go up top row first, so glTF's uv (0, 0) — the image's top-left — is GL's t = 0.
  const std::vector<ImageRGBA8> levels =
      usesMipmaps(sampler.min_filter) ? buildMipChain(image) : std::vector<ImageRGBA8>{image};
  for (std::size_t level = 0; level < levels.size(); ++level) {
    const ImageRGBA8& l = levels[level];
    glTexImage2D(GL_TEXTURE_2D, GLint(level), GL_RGBA8, l.width, l.height, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, l.pixels.data());
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, GLint(levels.size() - 1));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, sampler.wrap_s);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, sampler.wrap_t);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, sampler.min_filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, sampler.mag_filter);
  return texture;
}

GpuPrimitive uploadPrimitive(const PrimitiveData& primitive) {
  GpuPrimitive gpu;
  gpu.vertex_array = GlVertexArray(genVertexArray());
  gpu.vertex_buffer = GlBuffer(genBuffer());
  gpu.index_buffer = GlBuffer(genBuffer());
  gpu.index_count = GLsizei(primitive.indices.size());
  glBindVertexArray(gpu.vertex_array.get());
  glBindBuffer(GL_ARRAY_BUFFER, gpu.vertex_buffer.get());
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(primitive.vertices.size() * sizeof(Vertex)),
               primitive.vertices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.index_buffer.get());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               GLsizeiptr(primitive.indices.size() * sizeof(std::uint32_t)),
               primitive.indices.data(), GL_STATIC_DRAW);
  // Locations match shaders/phong.vert: 0 position, 1 normal, 2 texcoord.
  const auto attribute = [](GLuint location, GLint size, std::size_t offset) {
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(offset));
  };
  attribute(0, 3, offsetof(Vertex, position));
  attribute(1, 3, offsetof(Vertex, normal));
  attribute(2, 2, offsetof(Vertex, texcoord));
  glBindVertexArray(0);
  return gpu;
}

}  // namespace

GpuModel::GpuModel(const ModelData& model) {
  ImageRGBA8 white;
  white.width = white.height = 1;
  white.pixels = {255, 255, 255, 255};
  white_texture_ = uploadTexture(white, SamplerData{GL_REPEAT, GL_REPEAT, GL_NEAREST, GL_NEAREST});
  for (const TextureData& texture : model.textures) {
    textures_.push_back(uploadTexture(texture.image, texture.sampler));
  }
  const auto textureOrWhite = [this](int index, bool has_texcoords) {
    return index >= 0 && has_texcoords ? textures_[std::size_t(index)].get()
                                       : white_texture_.get();
  };
  for (const PrimitiveData& primitive : model.primitives) {
    GpuPrimitive gpu = uploadPrimitive(primitive);
    if (primitive.material >= 0) gpu.material = model.materials[std::size_t(primitive.material)];
    gpu.color_texture = textureOrWhite(gpu.material.base_color_texture, primitive.has_texcoords);
    gpu.emissive_texture = textureOrWhite(gpu.material.emissive_texture, primitive.has_texcoords);
    primitives_.push_back(std::move(gpu));
  }
}

}  // namespace phong
