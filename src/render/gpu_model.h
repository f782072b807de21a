// A ModelData uploaded: one vertex array per primitive, one texture per glTF texture.
#pragma once

#include <memory>
#include <vector>

#include "gl/gl_objects.h"
#include "gl/static_buffer.h"
#include "gltf/model_data.h"

namespace phong {

struct GpuPrimitive {
  GlVertexArray vertex_array;
  StaticBuffer vertex_buffer;
  StaticBuffer index_buffer;  // none without indices, or with 0, 1, 2, ... (a flat model's)
  GLsizei index_count = 0;    // the vertices drawn, through indices or not
  bool indexed = true;  // false: drawn with glDrawArrays, the same triangles in the same order

  void draw() const;
  MaterialData material;
  GLuint color_texture = 0;     // a texture of GpuModel, or its white texture
  GLuint emissive_texture = 0;  // idem
};

class GpuModel {
 public:
  // `upload`: how the large buffers are filled (gl/static_buffer.h); nothing of `model` is
  // referenced afterwards.
  explicit GpuModel(const ModelData& model, BufferUpload upload = BufferUpload::Auto);
  // The same, sharing `model`: where the buffers are pinned, the driver reads the model's own
  // vectors, which this keeps alive, and nothing is copied.
  explicit GpuModel(std::shared_ptr<const ModelData> model,
                    BufferUpload upload = BufferUpload::Auto);
  const std::vector<GpuPrimitive>& primitives() const { return primitives_; }
  // Whether some primitive samples a texture of the file (not the white one) for K_d, for K_e.
  // Where none does, white · factor is the factor, exactly: a program may skip the sample.
  // Known at upload: the renderer asks for every draw (Renderer::variantFor).
  bool samplesColorTexture() const { return samples_color_texture_; }
  bool samplesEmissiveTexture() const { return samples_emissive_texture_; }
  // The bytes of vertices and indices the driver reads from pages of ours (0: all copied).
  std::size_t pinnedBytes() const;
  // Of those, the bytes read from the model's own vectors (the shared constructor).
  std::size_t sharedBytes() const;

 private:
  GpuModel(const ModelData& model, BufferUpload upload,
           const std::shared_ptr<const ModelData>& owner);

  GlTexture white_texture_;
  std::vector<GlTexture> textures_;
  std::vector<GpuPrimitive> primitives_;
  bool samples_color_texture_ = false, samples_emissive_texture_ = false;
};

}  // namespace phong
