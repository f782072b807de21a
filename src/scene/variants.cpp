#include "scene/variants.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <glm/gtc/constants.hpp>

#include "scene/scene_overrides.h"
#include "util/error.h"
#include "util/text.h"

namespace phong {
namespace {

std::string trimmed(const std::string& text) {
  const std::size_t first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  const std::size_t last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

}  // namespace

SceneVariant parseVariantArgument(const std::string& text) {
  if (!validUtf8(text)) throw Error("--variant", printable(text) + ": not valid UTF-8");
  SceneVariant variant;
  const std::size_t colon = text.find(':');
  variant.label = trimmed(text.substr(0, colon));
  if (variant.label.empty()) {
    throw Error("--variant",
                "must be LABEL or LABEL: PATH=VALUE; PATH=VALUE, not " + printable(text));
  }
  if (colon == std::string::npos) return variant;
  const std::string changes = text.substr(colon + 1);
  std::size_t start = 0;
  while (start <= changes.size()) {
    const std::size_t end = std::min(changes.find(';', start), changes.size());
    const std::string one = trimmed(changes.substr(start, end - start));
    if (!one.empty()) {
      try {
        variant.sets.push_back(splitSetArgument(one));
      } catch (const Error& error) {
        throw Error("--variant", printable(variant.label) + ": " + error.message());
      }
    }
    start = end + 1;
  }
  return variant;
}

std::array<int, 2> parseDifferenceArgument(const std::string& text) {
  const std::size_t comma = text.find(',');
  std::array<int, 2> out{};
  bool ok = comma != std::string::npos;
  for (int i = 0; ok && i < 2; ++i) {
    const std::string part = trimmed(i == 0 ? text.substr(0, comma) : text.substr(comma + 1));
    ok = !part.empty() && part.size() <= 2 &&
         std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (ok) out[std::size_t(i)] = std::stoi(part) - 1;
  }
  if (!ok) {
    throw Error("--difference",
                "must be two variant numbers A,B (1-based, as the tiles are numbered), not " +
                    printable(text));
  }
  return out;
}

void checkVariantGrid(const VariantGrid& grid, const std::string& where) {
  const int count = int(grid.variants.size());
  if (count < kMinVariants || count > kMaxVariants) {
    throw Error(where, "a grid shows " + std::to_string(kMinVariants) + " to " +
                           std::to_string(kMaxVariants) + " variants, not " +
                           std::to_string(count));
  }
  std::set<std::string> labels;
  for (const SceneVariant& variant : grid.variants) {
    if (variant.label.empty()) throw Error(where, "a variant's label is empty");
    if (variant.label.size() > kMaxVariantLabelBytes ||
        variant.label.find('\n') != std::string::npos) {
      throw Error(where, "label " + printable(variant.label) + ": one line of at most " +
                             std::to_string(kMaxVariantLabelBytes) + " bytes");
    }
    if (!labels.insert(variant.label).second) {
      throw Error(where, "two variants are labelled " + printable(variant.label) +
                             ": each tile needs its own label");
    }
  }
  if (grid.difference) {
    const auto [a, b] = *grid.difference;
    for (int index : {a, b}) {
      if (index < 0 || index >= count) {
        throw Error(where, "difference: variant " + std::to_string(index + 1) +
                               " does not exist (there are " + std::to_string(count) + ")");
      }
    }
    if (a == b) throw Error(where, "difference: a variant against itself is all zero");
  }
}

Scene variantScene(const Scene& base, const SceneVariant& variant, const std::string& file) {
  Scene scene = base;
  SceneOverrides overrides;
  overrides.sets = variant.sets;
  try {
    applySceneOverrides(scene, overrides, file, "its set");
  } catch (const Error& error) {
    throw Error(file, "variant " + printable(variant.label) + ": " + error.message());
  }
  return scene;
}

Scene tileScene(const Scene& scene, int tile_width, int tile_height) {
  Scene out = scene;
  out.render.width = tile_width;
  out.render.height = tile_height;
  const float aspect = float(tile_width) / float(tile_height);
  if (aspect < 1.0f) {
    // tan(fov'/2) = tan(fov/2) / aspect: the tile's width spans the angle its height did.
    const float half = glm::radians(scene.camera.fov_y_deg) * 0.5f;
    out.camera.fov_y_deg =
        std::min(glm::degrees(2.0f * std::atan(std::tan(half) / aspect)), 150.0f);
  }
  return out;
}

}  // namespace phong
