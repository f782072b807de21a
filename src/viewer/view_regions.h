// Where the 3-D view shows which scene: the whole view one scene; the split view two, each drawn
// at the view's size and cut at the divider; a grid of variants (scene/variants.h) one per tile,
// each a whole frame of its tile, and the grid's difference tile. The scene view draws by these,
// the inspector picks and reads back by them, the overlay labels them and F12 composes them:
// one account of the layout.
#pragma once

#include <string>
#include <vector>

#include "image/grid_layout.h"
#include "platform/glfw_window.h"
#include "scene/scene.h"

namespace phong {

struct ViewerState;

struct ViewRegion {
  Scene scene;     // what is drawn (for the difference tile: the first of its two variants)
  TileRect frame;  // where the scene's frame lies, in view pixels from the top-left
  TileRect shown;  // the part of it that shows (a split side is cut at the divider)
  std::string label;
  bool difference = false;          // the grid's difference tile: an image, not a scene drawn
  int difference_of[2] = {-1, -1};  // its two variants' regions
};

// The grid of variants is on screen (a step's own, or the command line's, and not turned off).
bool gridShown(const ViewerState& state);
// A lesson step's code is beside the view (its "code", and not turned off with N).
bool codeShown(const ViewerState& state);

// In a lesson, the rows at the bottom of the view its caption stands over (text/burned_text.h's
// captionBandHeight, as a captioned slide leaves them); 0 otherwise. A grid lies above them.
int captionBand(const ViewerState& state, PixelSize size);

// The regions of the view, in order: one; left then right; or the grid's tiles.
std::vector<ViewRegion> viewRegions(const ViewerState& state, PixelSize size);

// The region holding view pixel (x, y), or -1.
int regionAt(const std::vector<ViewRegion>& regions, int x, int y);

}  // namespace phong
