// loadGltf(): the file is read, checked where tinygltf would act on it unchecked, parsed,
// validated as a whole, and only then converted: accessors read (gltf_accessors), nodes walked and
// their transforms baked (gltf_scene_walk), materials and textures converted (gltf_images).
#include "gltf/gltf_loader.h"

#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <new>
#include <utility>
#include <vector>

#include <tiny_gltf.h>

#include "gltf/gltf_accessors.h"
#include "gltf/gltf_element_names.h"
#include "gltf/gltf_images.h"
#include "gltf/gltf_lights.h"
#include "gltf/gltf_limits.h"
#include "gltf/gltf_not_drawn.h"
#include "gltf/gltf_prescan.h"
#include "gltf/gltf_scene_walk.h"
#include "gltf/gltf_validate.h"
#include "util/error.h"
#include "util/files.h"

namespace phong {
namespace {

using tinygltf::Model;

std::vector<std::uint8_t> readModelFile(const std::string& path) {
  return readFileBytes(path, gltf::kMaxFileBytes, "glTF files");
}

// tinygltf returns its errors and warnings as one text; ours are one line each.
std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(begin, end - begin);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) out.push_back(std::move(line));
    begin = end + 1;
  }
  return out;
}

Model parse(const std::string& path, std::vector<std::string>& warnings) {
  const std::vector<std::uint8_t> file = readModelFile(path);
  const bool binary = file.size() >= 4 && std::memcmp(file.data(), "glTF", 4) == 0;
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".glb" && !binary) throw Error(path, "not a binary glTF (no 'glTF' magic)");
  gltf::GlbLayout glb;
  if (binary) glb = gltf::checkGlbContainer(file, path);
  const auto* text = reinterpret_cast<const char*>(file.data());
  gltf::checkDocument(binary ? std::string_view(text + glb.json_offset, glb.json_size)
                             : std::string_view(text, file.size()),
                      path);

  Model model;
  gltf::LoadContext context;
  context.folder = std::filesystem::absolute(path).parent_path().lexically_normal().string();
  context.model = &model;
  tinygltf::TinyGLTF parser;
  parser.SetFsCallbacks(gltf::confinedFileSystem(context));
  parser.SetImageLoader(&gltf::loadImage, &context);
  std::string err, warn;
  bool parsed = false;
  try {
    parsed = binary ? parser.LoadBinaryFromMemory(&model, &err, &warn, file.data(),
                                                  unsigned(glb.glb_size), context.folder)
                    : parser.LoadASCIIFromString(&model, &err, &warn, text, unsigned(file.size()),
                                                 context.folder);
  } catch (const std::bad_alloc&) {
    throw;                             // loadGltf() names it
  } catch (const std::exception& e) {  // e.g. std::out_of_range on an empty image data URI
    throw Error(path, std::string("tinygltf failed: ") + e.what());
  }
  if (!context.refused.empty()) throw Error(path, context.refused);
  const std::vector<std::string> errors = lines(err);
  if (!parsed) throw Error(path, errors.empty() ? "tinygltf could not parse the file" : errors[0]);
  for (const std::string& line : lines(warn)) warnings.push_back("tinygltf: " + line);
  for (const std::string& line : errors) warnings.push_back("tinygltf: " + line);
  return model;
}

ModelData load(const std::string& path) {
  ModelData out;
  Model model = parse(path, out.warnings);
  gltf::validateModel(model, path);
  for (const std::string& extension : model.extensionsUsed) {
    if (extension == "KHR_lights_punctual") continue;  // read: gltf_lights.h
    out.warnings.push_back("extension " + extension + " is ignored");
  }
  gltf::sayWhatIsNotDrawn(model, out.warnings);
  gltf::readLightsAndCameras(model, path, out);

  const std::vector<glm::dmat4> world = gltf::worldMatrices(model);
  std::map<int, std::optional<glm::dmat4>> skins;
  gltf::AttributeCache attributes(model, path);
  std::map<std::pair<int, int>, gltf::MeshPrimitive> cache;
  bool have_bounds = false;
  for (int index : gltf::drawOrder(model)) {
    const tinygltf::Node& node = model.nodes[index];
    if (node.mesh == -1) continue;
    glm::dmat4 placement = world[index];
    if (node.skin != -1) {
      auto skin = skins.find(node.skin);
      if (skin == skins.end()) {
        skin = skins
                   .emplace(node.skin,
                            gltf::skinPlacement(model, node.skin, world, path, out.warnings))
                   .first;
      }
      if (skin->second) placement = *skin->second;  // else: where its node stands
    }
    const auto& primitives = model.meshes[node.mesh].primitives;
    for (int p = 0; p < int(primitives.size()); ++p) {
      const auto key = std::make_pair(node.mesh, p);
      auto cached = cache.find(key);
      if (cached == cache.end()) {
        cached = cache
                     .emplace(key, gltf::readPrimitive(model, node.mesh, p, attributes, path,
                                                       out.warnings))
                     .first;
      }
      if (!cached->second.drawn) continue;
      gltf::BakedPrimitive baked =
          gltf::bake(cached->second, placement, gltf::primitiveName(node.mesh, p), path);
      if (!baked.primitive.vertices.empty()) {
        out.bounds.min =
            have_bounds ? glm::min(out.bounds.min, baked.bounds.min) : baked.bounds.min;
        out.bounds.max =
            have_bounds ? glm::max(out.bounds.max, baked.bounds.max) : baked.bounds.max;
        have_bounds = true;
      }
      out.primitives.push_back(std::move(baked.primitive));
    }
  }
  if (out.primitives.empty()) throw Error(path, "no triangle primitives in the drawn scene");

  gltf::convertMaterials(model, out);
  return out;
}

}  // namespace

ModelData loadGltf(const std::string& path) {
  // The budgets bound what a model may cost, not what the machine has left.
  try {
    return load(path);
  } catch (const std::bad_alloc&) {
    throw Error(path, "out of memory while loading");
  }
}

}  // namespace phong
