// Everything tinygltf reads besides the JSON, and what becomes of the images:
// - the GLB container and the document's URIs, checked before tinygltf acts on them;
// - file-system callbacks that keep external buffers and images inside the model's folder;
// - the image loader, which checks the bytes tinygltf points it at before decoding them;
// - materials and their textures, converted once the model is valid.
#include <sys/stat.h>

#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <tuple>

#include <glm/gtc/type_ptr.hpp>

#include <stb_image.h>
#include <nlohmann/json.hpp>

#include "assets/gltf_validate.h"
#include "assets/image.h"
#include "util/error.h"

namespace phong::gltf {
namespace {

std::uint32_t readU32(const std::uint8_t* bytes) {  // GLB is little-endian
  return std::uint32_t(bytes[0]) | std::uint32_t(bytes[1]) << 8 | std::uint32_t(bytes[2]) << 16 |
         std::uint32_t(bytes[3]) << 24;
}

int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return 0;
}

// As tinygltf 2.7 decodes a URI before opening it (its dlib::urldecode, '+' included), so that the
// path judged here is the path it would open.
std::string urlDecode(std::string_view uri) {
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '+') {
      out += ' ';
    } else if (uri[i] == '%' && uri.size() > i + 2) {
      out += char(hexValue(uri[i + 1]) << 4 | hexValue(uri[i + 2]));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

bool hasScheme(std::string_view uri) {
  if (uri.empty() || !std::isalpha(static_cast<unsigned char>(uri[0]))) return false;
  for (char c : uri) {
    if (c == ':') return true;
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '+' && c != '-' && c != '.') {
      return false;
    }
  }
  return false;
}

// Why tinygltf must not open `uri`, or "" when it may.
std::string uriProblem(const std::string& uri) {
  if (tinygltf::IsDataURI(uri)) return "";
  // tinygltf takes any other data: URI for a file name.
  if (uri.rfind("data:", 0) == 0) return "is a data URI of a kind tinygltf does not decode";
  const std::string path = urlDecode(uri);
  if (path.empty()) return "";
  if (path[0] == '/') return "is an absolute path";
  if (hasScheme(path)) return "is not a relative file path";
  const std::filesystem::path normal = std::filesystem::path(path).lexically_normal();
  if (!normal.empty() && *normal.begin() == "..") return "leaves the model's folder";
  return "";
}

bool insideFolder(const std::string& file, const std::string& folder) {
  const std::filesystem::path relative =
      std::filesystem::path(file).lexically_normal().lexically_relative(folder);
  return !relative.empty() && relative != "." && *relative.begin() != "..";
}

void refuse(LoadContext& context, const std::string& file) {
  if (context.refused.empty()) {
    context.refused = "external file " + printable(file) + " lies outside the model's folder";
  }
}

bool fileExists(const std::string& file, void* user_data) {
  LoadContext& context = *static_cast<LoadContext*>(user_data);
  // tinygltf's second guess is the current directory ("./uri"); a model never resolves there.
  if (file.empty() || file[0] != '/') return false;
  if (!insideFolder(file, context.folder)) {
    refuse(context, file);
    return false;
  }
  struct stat info {};
  return ::stat(file.c_str(), &info) == 0 && S_ISREG(info.st_mode);
}

std::string expandFilePath(const std::string& path, void*) { return path; }

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& file,
                   void* user_data) {
  LoadContext& context = *static_cast<LoadContext*>(user_data);
  if (file.empty() || file[0] != '/' || !insideFolder(file, context.folder)) {
    refuse(context, file);
    if (err) *err += "outside the model's folder";
    return false;
  }
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) {
    if (err) *err += "cannot open";
    return false;
  }
  const std::streamoff size = in.tellg();
  if (size < 0 || std::uint64_t(size) > kMaxFileBytes) {
    if (err) *err += "larger than " + std::to_string(kMaxFileBytes) + " bytes";
    return false;
  }
  out->resize(std::size_t(size));
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(out->data()), size)) {
    if (err) *err += "read error";
    return false;
  }
  return true;
}

bool writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&,
                    void*) {
  if (err) *err += "the loader never writes";
  return false;
}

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

GlbLayout checkGlbContainer(const std::vector<std::uint8_t>& file, const std::string& path) {
  const auto fail = [&](const std::string& message) { throw Error(path, "GLB: " + message); };
  if (file.size() < 20) fail("shorter than a header and one chunk header (20 bytes)");
  if (std::memcmp(file.data(), "glTF", 4) != 0) fail("no 'glTF' magic");
  const std::uint32_t version = readU32(&file[4]);
  if (version != 2) fail("version " + std::to_string(version) + ", expected 2");
  const std::uint64_t length = readU32(&file[8]);
  if (length > file.size() || length < 20) {
    fail("header length " + std::to_string(length) + " does not fit the file size " +
         std::to_string(file.size()));
  }
  const std::uint64_t json_size = readU32(&file[12]);
  if (readU32(&file[16]) != 0x4E4F534A) fail("the first chunk is not JSON");
  const std::uint64_t json_end = 20 + json_size;
  if (json_size == 0 || json_end > length) {
    fail("JSON chunk of " + std::to_string(json_size) + " bytes does not fit length " +
         std::to_string(length));
  }
  if (json_end < length) {
    if (length - json_end < 8) fail("truncated chunk header after the JSON chunk");
    const std::uint64_t bin_size = readU32(&file[json_end]);
    if (json_end + 8 + bin_size > length) {
      fail("BIN chunk of " + std::to_string(bin_size) + " bytes runs past length " +
           std::to_string(length));
    }
  }
  return GlbLayout{20, std::size_t(json_size), std::size_t(length)};
}

void checkDocument(std::string_view json, const std::string& path) {
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(json.begin(), json.end());
  } catch (const nlohmann::json::exception& e) {
    std::string what = e.what();  // "[json.exception.parse_error.101] parse error at ..."
    const std::size_t bracket = what.find("] ");
    if (bracket != std::string::npos) what.erase(0, bracket + 2);
    throw Error(path, "not valid JSON (" + what + ")");
  }
  if (!document.is_object()) throw Error(path, "not a glTF document (no top-level JSON object)");
  const auto asset = document.find("asset");
  if (asset != document.end() && asset->is_object()) {
    const auto version = asset->find("version");
    if (version != asset->end() && version->is_string()) {
      const std::string text = version->get<std::string>();
      if (text.rfind("2.", 0) != 0) {
        throw Error(path, "glTF version " + printable(text) + " is not supported (2.x only)");
      }
    }
  }
  // No extension is implemented, so every required one is unsupported.
  const auto required = document.find("extensionsRequired");
  if (required != document.end() && required->is_array()) {
    for (const nlohmann::json& name : *required) {
      if (name.is_string()) {
        throw Error(path,
                    "requires unsupported extension " + printable(name.get<std::string>(), false));
      }
    }
  }
  for (const char* array : {"buffers", "images"}) {
    const auto elements = document.find(array);
    if (elements == document.end() || !elements->is_array()) continue;
    for (std::size_t i = 0; i < elements->size(); ++i) {
      const nlohmann::json& element = (*elements)[i];
      if (!element.is_object()) continue;
      const auto uri = element.find("uri");
      if (uri == element.end() || !uri->is_string()) continue;
      const std::string problem = uriProblem(uri->get<std::string>());
      if (!problem.empty()) {
        throw Error(path, std::string(array) + "[" + std::to_string(i) + "]: uri " +
                              printable(uri->get<std::string>()) + " " + problem);
      }
    }
  }
}

tinygltf::FsCallbacks confinedFileSystem(LoadContext& context) {
  return tinygltf::FsCallbacks{&fileExists, &expandFilePath, &readWholeFile, &writeWholeFile,
                               &context};
}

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
    // decodeImage() judges each image alone; the sum over the model is judged here, from the
    // header, before anything is allocated.
    int width = 0, height = 0, channels = 0;
    if (data != nullptr && length > 0 && length <= std::size_t(INT32_MAX) &&
        stbi_info_from_memory(data, int(length), &width, &height, &channels) && width > 0 &&
        height > 0 && width <= kMaxImageEdge && height <= kMaxImageEdge) {
      context.decoded_image_bytes += std::uint64_t(width) * std::uint64_t(height) * 4;
      if (context.decoded_image_bytes > kMaxDecodedImageBytes) {
        throw Error(element, "images of the model exceed " +
                                 std::to_string(kMaxDecodedImageBytes >> 20) + " MiB decoded");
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
