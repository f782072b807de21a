// Small multiples: 2 to 4 variants of one scene side by side in one frame, each a full view of the
// same framing and labelled, with optionally the difference map of two of them in a tile of its
// own. A variant is the scene with changes (the paths of --set: `lights[1].position=[0,0,-12]`,
// `lighting_model=report-exact`). Lesson steps (`"variants"`), `render --variant` and
// `view --variant` share this description; text/grid_view.h composes the tiles, and the viewer
// draws them where image/grid_layout.h's gridTiles() puts them.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scene/scene.h"

namespace phong {

constexpr int kMinVariants = 2;
constexpr int kMaxVariants = 4;
constexpr std::size_t kMaxVariantLabelBytes = 40;

struct SceneVariant {
  std::string label;                                      // one line, what the tile shows
  std::vector<std::pair<std::string, std::string>> sets;  // (PATH, VALUE as JSON), in order
};

inline bool operator==(const SceneVariant& a, const SceneVariant& b) {
  return a.label == b.label && a.sets == b.sets;
}
inline bool operator!=(const SceneVariant& a, const SceneVariant& b) { return !(a == b); }

struct VariantGrid {
  std::vector<SceneVariant> variants;            // kMinVariants .. kMaxVariants
  std::optional<std::array<int, 2>> difference;  // 0-based: |a − b| in a tile after the variants
  bool empty() const { return variants.empty(); }
  int tileCount() const { return int(variants.size()) + (difference ? 1 : 0); }
};

// "LABEL: PATH=VALUE; PATH=VALUE" (or "LABEL" alone: the scene as it is), as `--variant` takes it.
// Throws phong::Error("--variant", ...) naming what is wrong.
SceneVariant parseVariantArgument(const std::string& text);
// "A,B" (1-based, as the tiles are numbered on screen) → {A − 1, B − 1}; throws
// phong::Error("--difference", ...).
std::array<int, 2> parseDifferenceArgument(const std::string& text);

// Throws phong::Error(where, ...) when the grid has too few or too many variants, a label is
// empty, too long or not one line, two labels are the same, or the difference names a variant
// that is not there or one variant twice. `where` is the option or the lesson field.
void checkVariantGrid(const VariantGrid& grid, const std::string& where);

// The scene of one variant: `base` with the variant's changes, read again by the scene file's
// parser. Throws phong::Error(file, "variant \"LABEL\": ...") on a path or value it refuses.
Scene variantScene(const Scene& base, const SceneVariant& variant, const std::string& file);

// `scene` as one tile draws it: the tile's size, and where the tile is narrower than it is
// tall, a wider vertical field of view so that the tile shows horizontally what the scene shows
// vertically: every variant a full view of the same framing.
Scene tileScene(const Scene& scene, int tile_width, int tile_height);

}  // namespace phong
