#include "render/gpu_model.h"

#include <cstddef>

namespace phong {
namespace {

void uploadLevel(GLint level, const ImageRGBA8& image) {
  // Rows go up top row first, so glTF's uv (0, 0) — the image's top-left — is GL's t = 0.
  glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA8, image.width, image.height, 0, GL_RGBA,
               GL_UNSIGNED_BYTE, image.pixels.data());
}

// Mipmaps come from the CPU (TextureData::mip_levels, or built here): glGenerateMipmap on
// llvmpipe JIT-compiles a blit shader, which costs more than the rest of a headless render.
GlTexture uploadTexture(const TextureData& data) {
  const SamplerData& sampler = data.sampler;
  GlTexture texture(genTexture());
  glBindTexture(GL_TEXTURE_2D, texture.get());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  uploadLevel(0, data.image);
  GLint max_level = 0;
  if (usesMipmaps(sampler.min_filter)) {
    const std::vector<ImageRGBA8> built =
        data.mip_levels.empty() ? buildMipLevels(data.image) : std::vector<ImageRGBA8>{};
    for (const ImageRGBA8& level : data.mip_levels.empty() ? built : data.mip_levels) {
      uploadLevel(++max_level, level);
    }
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, max_level);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, sampler.wrap_s);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, sampler.wrap_t);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, sampler.min_filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, sampler.mag_filter);
  return texture;
}

bool sequential(const std::vector<std::uint32_t>& indices) {
  for (std::size_t i = 0; i < indices.size(); ++i) {
    if (indices[i] != i) return false;
  }
  return true;
}

// `owner`, when not null, keeps `primitive` alive: its vectors may serve as the buffers' stores.
GpuPrimitive uploadPrimitive(const PrimitiveData& primitive, BufferUpload upload,
                             const std::shared_ptr<const ModelData>& owner) {
  GpuPrimitive gpu;
  gpu.vertex_array = GlVertexArray(genVertexArray());
  // No indices, or 0, 1, 2, ... (each triangle its own vertices): no index buffer to fetch
  // through. On llvmpipe a million such triangles draw 12 % faster with glDrawArrays.
  const bool three_by_three = primitive.indices.empty();
  gpu.index_count =
      GLsizei(three_by_three ? primitive.vertices.size() / 3 * 3 : primitive.indices.size());
  gpu.indexed = !three_by_three && (!sequential(primitive.indices) ||
                                    primitive.indices.size() > primitive.vertices.size());
  glBindVertexArray(gpu.vertex_array.get());
  gpu.vertex_buffer = StaticBuffer(GL_ARRAY_BUFFER, primitive.vertices.data(),
                                   primitive.vertices.size() * sizeof(Vertex), upload, owner);
  if (gpu.indexed) {
    gpu.index_buffer =
        StaticBuffer(GL_ELEMENT_ARRAY_BUFFER, primitive.indices.data(),
                     primitive.indices.size() * sizeof(std::uint32_t), upload, owner);
  }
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

void GpuPrimitive::draw() const {
  glBindVertexArray(vertex_array.get());
  if (indexed) {
    glDrawElements(GL_TRIANGLES, index_count, GL_UNSIGNED_INT, nullptr);
  } else {
    glDrawArrays(GL_TRIANGLES, 0, index_count);
  }
}

GpuModel::GpuModel(const ModelData& model, BufferUpload upload)
    : GpuModel(model, upload, nullptr) {}

GpuModel::GpuModel(std::shared_ptr<const ModelData> model, BufferUpload upload)
    : GpuModel(*model, upload, model) {}

GpuModel::GpuModel(const ModelData& model, BufferUpload upload,
                   const std::shared_ptr<const ModelData>& owner) {
  ImageRGBA8 white;
  white.width = white.height = 1;
  white.pixels = {255, 255, 255, 255};
  TextureData white_texture;
  white_texture.image = white;
  white_texture.sampler = SamplerData{GL_REPEAT, GL_REPEAT, GL_NEAREST, GL_NEAREST};
  white_texture_ = uploadTexture(white_texture);
  for (const TextureData& texture : model.textures) textures_.push_back(uploadTexture(texture));
  const auto textureOrWhite = [this](int index, bool has_texcoords) {
    return index >= 0 && has_texcoords ? textures_[std::size_t(index)].get() : white_texture_.get();
  };
  for (const PrimitiveData& primitive : model.primitives) {
    GpuPrimitive gpu = uploadPrimitive(primitive, upload, owner);
    if (primitive.material >= 0) gpu.material = model.materials[std::size_t(primitive.material)];
    gpu.color_texture = textureOrWhite(gpu.material.base_color_texture, primitive.has_texcoords);
    gpu.emissive_texture = textureOrWhite(gpu.material.emissive_texture, primitive.has_texcoords);
    samples_color_texture_ = samples_color_texture_ || gpu.color_texture != white_texture_.get();
    samples_emissive_texture_ =
        samples_emissive_texture_ || gpu.emissive_texture != white_texture_.get();
    primitives_.push_back(std::move(gpu));
  }
}

std::size_t GpuModel::pinnedBytes() const {
  std::size_t bytes = 0;
  for (const GpuPrimitive& primitive : primitives_) {
    bytes += primitive.vertex_buffer.pinnedBytes() + primitive.index_buffer.pinnedBytes();
  }
  return bytes;
}

std::size_t GpuModel::sharedBytes() const {
  std::size_t bytes = 0;
  for (const GpuPrimitive& primitive : primitives_) {
    for (const StaticBuffer* buffer : {&primitive.vertex_buffer, &primitive.index_buffer}) {
      if (buffer->sharesStore()) bytes += buffer->pinnedBytes();
    }
  }
  return bytes;
}

}  // namespace phong
