#include "gltf/gltf_prescan.h"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "gltf/gltf_document_shape.h"
#include "gltf/gltf_element_names.h"
#include "gltf/gltf_limits.h"
#include "util/error.h"
#include "util/files.h"

namespace phong::gltf {
namespace {

// --- the document, before tinygltf parses it -----------------------------------------------------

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

// --- the file-system callbacks, while tinygltf parses --------------------------------------------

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
  // Anything at the path "exists": readWholeFile then says what it is (a folder, a FIFO, a
  // symlink loop) instead of tinygltf's "File not found".
  struct stat info = {};
  return ::lstat(file.c_str(), &info) == 0;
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
  const std::string name = printable(
      std::filesystem::path(file).lexically_normal().lexically_relative(context.folder).string(),
      false);
  try {
    // The folder rule holds for where the path leads, not only for how it is written: a
    // symbolic link inside the folder may point anywhere.
    std::error_code ec;
    const std::filesystem::path real = std::filesystem::canonical(file, ec);
    const std::filesystem::path folder = std::filesystem::canonical(context.folder, ec);
    if (!real.empty() && !folder.empty() && !insideFolder(real.string(), folder.string())) {
      throw Error("", "external file '" + name + "' leads outside the model's folder (to " +
                          printable(real.string()) + ")");
    }
    *out = readFileBytes(file, kMaxFileBytes, "glTF buffers and images");
  } catch (const Error& error) {
    if (context.refused.empty()) {
      context.refused = error.file().empty() ? error.message() : name + ": " + error.message();
    }
    if (err) *err += context.refused;
    return false;
  }
  return true;
}

bool writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&,
                    void*) {
  if (err) *err += "the loader never writes";
  return false;
}

// tinygltf 2.8 and later ask an external file's size before reading it. The size of anything
// but a regular file is given as 0: readWholeFile then refuses it by what it is, and enforces
// the size limit for regular files, so the two callbacks never disagree.
[[maybe_unused]] bool fileSize(std::size_t* size, std::string* err, const std::string& file,
                               void* user_data) {
  LoadContext& context = *static_cast<LoadContext*>(user_data);
  if (file.empty() || file[0] != '/' || !insideFolder(file, context.folder)) {
    refuse(context, file);
    if (err) *err += "outside the model's folder";
    return false;
  }
  struct stat info = {};
  *size = ::stat(file.c_str(), &info) == 0 && S_ISREG(info.st_mode) ? std::size_t(info.st_size) : 0;
  return true;
}

// FsCallbacks::GetFileSizeInBytes exists from tinygltf 2.8 (Debian 13 has 2.9.5), not in 2.7
// (Debian 12): the one place the two versions differ, told apart by the member itself.
template <typename Callbacks>
auto setFileSizeCallback(Callbacks& callbacks, int)
    -> decltype(callbacks.GetFileSizeInBytes = &fileSize, void()) {
  callbacks.GetFileSizeInBytes = &fileSize;
}
template <typename Callbacks>
void setFileSizeCallback(Callbacks&, long) {}

// --- what tinygltf 2.9 (Debian 13) checks itself, in words of its own: said first, in ours ----

// A non-negative integer member of `object`, or -1 where there is none.
std::int64_t indexMember(const nlohmann::json& object, const char* key) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_number_integer()) return -1;
  return it->get<std::int64_t>();
}

// A node's KHR_lights_punctual must name a light (tinygltf 2.9 refuses it as "Node has
// extension KHR_lights_punctual, but does not reference a light source.").
void checkLightNodes(const nlohmann::json& document, const std::string& path) {
  const auto nodes = document.find("nodes");
  if (nodes == document.end() || !nodes->is_array()) return;
  for (std::size_t i = 0; i < nodes->size(); ++i) {
    const nlohmann::json& node = (*nodes)[i];
    if (!node.is_object()) continue;
    const auto extensions = node.find("extensions");
    if (extensions == node.end() || !extensions->is_object()) continue;
    const auto light = extensions->find("KHR_lights_punctual");
    if (light != extensions->end() && light->is_object() && !light->contains("light")) {
      throw Error(path, "nodes[" + std::to_string(i) +
                            "].extensions.KHR_lights_punctual: needs a light index");
    }
  }
}

// An image's bufferView lies within its buffer's declared byteLength (tinygltf 2.9 refuses it
// as "image[0] bufferView \"4\" indexed out of bounds of its buffer.").
void checkImageViews(const nlohmann::json& document, const std::string& path) {
  const auto images = document.find("images");
  const auto views = document.find("bufferViews");
  const auto buffers = document.find("buffers");
  if (images == document.end() || !images->is_array() || views == document.end() ||
      !views->is_array() || buffers == document.end() || !buffers->is_array()) {
    return;
  }
  for (std::size_t i = 0; i < images->size(); ++i) {
    if (!(*images)[i].is_object()) continue;
    const std::int64_t view_index = indexMember((*images)[i], "bufferView");
    if (view_index < 0 || std::size_t(view_index) >= views->size()) continue;
    const nlohmann::json& view = (*views)[std::size_t(view_index)];
    if (!view.is_object()) continue;
    const std::int64_t buffer = indexMember(view, "buffer");
    if (buffer < 0 || std::size_t(buffer) >= buffers->size()) continue;
    const nlohmann::json& buffer_element = (*buffers)[std::size_t(buffer)];
    if (!buffer_element.is_object()) continue;
    // An external buffer that is not there is the error to give; the loader gives it.
    const auto uri = buffer_element.find("uri");
    if (uri != buffer_element.end() && uri->is_string() &&
        !tinygltf::IsDataURI(uri->get<std::string>())) {
      std::error_code ec;
      const std::filesystem::path file =
          std::filesystem::path(path).parent_path() / urlDecode(uri->get<std::string>());
      if (!std::filesystem::exists(file, ec)) continue;
    }
    const std::int64_t length = indexMember(buffer_element, "byteLength");
    const std::int64_t offset = std::max<std::int64_t>(indexMember(view, "byteOffset"), 0);
    const std::int64_t size = indexMember(view, "byteLength");
    if (length < 0 || size < 0) continue;
    if (offset > length || size > length - offset) {
      throw Error(path, "images[" + std::to_string(i) + "]: bufferView " +
                            std::to_string(view_index) + " (range " + std::to_string(offset) +
                            ".." + std::to_string(std::uint64_t(offset) + std::uint64_t(size)) +
                            ") exceeds buffer " + std::to_string(buffer) + " (length " +
                            std::to_string(length) + ")");
    }
  }
}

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
  // nlohmann parses iteratively; the depth of each container is known as it opens (0 for the
  // top-level one), so a deep document is refused before it is built.
  const nlohmann::json::parser_callback_t limit_depth =
      [&](int depth, nlohmann::json::parse_event_t event, nlohmann::json&) {
        if ((event == nlohmann::json::parse_event_t::object_start ||
             event == nlohmann::json::parse_event_t::array_start) &&
            depth >= kMaxJsonDepth) {
          throw Error(path, "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
        }
        return true;
      };
  try {
    document = nlohmann::json::parse(json.begin(), json.end(), limit_depth);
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
  checkDocumentShape(document, path);
  // tinygltf reads an absent range and "range": 0 alike (0); glTF says a range, when given,
  // is > 0, and a light that reaches nowhere is a mistake to name, not a light to draw.
  const auto extensions = document.find("extensions");
  if (extensions != document.end() && extensions->is_object()) {
    const auto punctual = extensions->find("KHR_lights_punctual");
    if (punctual != extensions->end() && punctual->is_object()) {
      const auto lights = punctual->find("lights");
      if (lights != punctual->end() && lights->is_array()) {
        for (std::size_t i = 0; i < lights->size(); ++i) {
          const nlohmann::json& light = (*lights)[i];
          if (!light.is_object()) continue;
          const auto range = light.find("range");
          if (range != light.end() && range->is_number() && !(range->get<double>() > 0)) {
            throw Error(path, "KHR_lights_punctual.lights[" + std::to_string(i) +
                                  "].range: must be > 0 when given, not " + range->dump());
          }
        }
      }
    }
  }
  checkLightNodes(document, path);
  checkImageViews(document, path);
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
  tinygltf::FsCallbacks callbacks{};
  callbacks.FileExists = &fileExists;
  callbacks.ExpandFilePath = &expandFilePath;
  callbacks.ReadWholeFile = &readWholeFile;
  callbacks.WriteWholeFile = &writeWholeFile;
  setFileSizeCallback(callbacks, 0);
  callbacks.user_data = &context;
  return callbacks;
}

}  // namespace phong::gltf
