#include "gltf/gltf_images.h"

#include <cstdint>
#include <map>
#include <tuple>
#include <utility>

#include <glm/gtc/type_ptr.hpp>

#include <stb_image.h>

#include "gltf/gltf_limits.h"
#include "gltf/gltf_prescan.h"
#include "image/image.h"
#include "util/error.h"

namespace phong::gltf {
namespace {

// The image's bytes inside its buffer: tinygltf 2.7 passes &buffer.data[byteOffset] unchecked.
std::pair<const std::uint8_t*, std::size_t> bufferViewBytes(const tinygltf::Model& model,
                                                            int view_index,
                                                            const std::string& element) {
  if (view_index < 0 || std::size_t(view_index) >= model.bufferViews.size()) {
    throw Error(element, "bufferView " + std::to_string(view_index) + " out of range");
  }
  const tinygltf::BufferView& view = model.bufferViews[view_index];
  if (view.buffer < 0 || std::size_t(view.buffer) >= model.buffers.size()) {
    throw Error(element, "buffer " + std::to_string(view.buffer) + " out of range");
  }
  const std::vector<unsigned char>& data = model.buffers[view.buffer].data;
  std::uint64_t end = 0;
  const bool fits = !__builtin_add_overflow(view.byteOffset, view.byteLength, &end);
  if (!fits || end > data.size()) {
    throw Error(element, "bufferView " + std::to_string(view_index) + " (range " +
                             std::to_string(view.byteOffset) + ".." +
                             (fits ? std::to_string(end) : "(beyond 2^64)") + ") exceeds buffer " +
                             std::to_string(view.buffer) + " (length " +
                             std::to_string(data.size()) + ")");
  }
  return {data.data() + view.byteOffset, view.byteLength};
}

// --- materials and textures ----------------------------------------------------------------------

using tinygltf::Model;

class MaterialConverter {
 public:
  MaterialConverter(Model& model, ModelData& out) : model_(model), out_(out) {}

  void run() {
    for (std::size_t i = 0; i < model_.materials.size(); ++i) {
      const tinygltf::Material& material = model_.materials[i];
      const std::string element = "materials[" + std::to_string(i) + "]";
      const auto& pbr = material.pbrMetallicRoughness;
      MaterialData data;
      data.name = material.name;
      data.base_color_factor = glm::vec4(glm::make_vec4(pbr.baseColorFactor.data()));
      data.base_color_texture = texture(pbr.baseColorTexture, element + ".baseColorTexture");
      data.emissive_factor = glm::vec3(glm::make_vec3(material.emissiveFactor.data()));
      data.emissive_texture = texture(material.emissiveTexture, element + ".emissiveTexture");
      data.double_sided = material.doubleSided;
      out_.materials.push_back(std::move(data));
    }
  }

 private:
  int texture(const tinygltf::TextureInfo& info, const std::string& element) {
    if (info.index == -1) return -1;
    if (info.texCoord != 0) {
      out_.warnings.push_back(element + ": texCoord " + std::to_string(info.texCoord) +
                              " is not supported (TEXCOORD_0 only); texture ignored");
      return -1;
    }
    const auto known = converted_.find(info.index);
    if (known != converted_.end()) return known->second;
    const tinygltf::Texture& texture = model_.textures[info.index];
    const std::string name = "textures[" + std::to_string(info.index) + "]";
    if (texture.source == -1) {
      out_.warnings.push_back(name + ": no source image this loader reads; texture ignored");
      return -1;
    }
    TextureData data;
    data.name = texture.name.empty() ? name : texture.name;
    tinygltf::Image& image = model_.images[texture.source];
    data.image.width = image.width;
    data.image.height = image.height;
    const auto owner = image_owner_.find(texture.source);
    if (owner == image_owner_.end()) {
      data.image.pixels = std::move(image.image);  // the model is discarded after conversion
      image_owner_[texture.source] = int(out_.textures.size());
    } else {
      data.image.pixels = out_.textures[owner->second].image.pixels;
    }
    if (texture.sampler != -1) {
      const tinygltf::Sampler& sampler = model_.samplers[texture.sampler];
      data.sampler.wrap_s = sampler.wrapS;
      data.sampler.wrap_t = sampler.wrapT;
      // Filters left undefined keep SamplerData's defaults (trilinear, linear).
      if (sampler.minFilter != -1) data.sampler.min_filter = sampler.minFilter;
      if (sampler.magFilter != -1) data.sampler.mag_filter = sampler.magFilter;
    }
    out_.textures.push_back(std::move(data));
    converted_[info.index] = int(out_.textures.size()) - 1;
    return converted_[info.index];
  }

  Model& model_;
  ModelData& out_;
  std::map<int, int> converted_;    // glTF texture → ModelData::textures
  std::map<int, int> image_owner_;  // glTF image → the ModelData texture its pixels moved to
};

}  // namespace

bool loadImage(tinygltf::Image* image, int image_index, std::string* err, std::string*, int, int,
               const unsigned char* bytes, int size, void* user_data) {
  LoadContext& context = *static_cast<LoadContext*>(user_data);
  const std::string element = "images[" + std::to_string(image_index) + "]";
  try {
    const std::uint8_t* data = bytes;
    std::size_t length = size > 0 ? std::size_t(size) : 0;
    if (image->bufferView >= 0) {
      std::tie(data, length) = bufferViewBytes(*context.model, image->bufferView, element);
    }
    // The pixel budgets (util/limits.h), judged from the header before anything is allocated:
    // a 1 MB PNG may declare 16384 × 16384. decodeImage() then checks the edges and the data.
    int width = 0, height = 0;
    if (data != nullptr && length > 0 && length <= std::size_t(INT32_MAX) &&
        imageSize(data, length, &width, &height) && width > 0 && height > 0) {
      const std::uint64_t pixels = std::uint64_t(width) * std::uint64_t(height);
      if (pixels > kMaxTexturePixels) {
        throw Error(element, "declares " + std::to_string(width) + "x" + std::to_string(height) +
                                 " pixels; a texture may have at most " +
                                 std::to_string(kMaxTexturePixels >> 20) +
                                 " Mpx (8192x8192, 256 MiB decoded)");
      }
      context.decoded_image_pixels += pixels;
      if (context.decoded_image_pixels > kMaxModelTexturePixels) {
        throw Error(element, "the model's textures exceed " +
                                 std::to_string(kMaxModelTexturePixels >> 20) +
                                 " Mpx together (1 GiB decoded)");
      }
    }
    ImageRGBA8 decoded = decodeImage(data, length, element);
    image->width = decoded.width;
    image->height = decoded.height;
    image->component = 4;
    image->bits = 8;
    image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    image->image = std::move(decoded.pixels);
    return true;
  } catch (const Error& e) {
    if (err) *err += std::string(e.what()) + "\n";
  } catch (const std::bad_alloc&) {
    if (err) *err += element + ": out of memory while decoding\n";
  }
  return false;
}

void convertMaterials(tinygltf::Model& model, ModelData& out) {
  MaterialConverter(model, out).run();
}

}  // namespace phong::gltf
