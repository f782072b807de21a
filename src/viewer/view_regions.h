// Where the 3-D view shows which scene: the view is the slide (slide/slide.h) that the state
// describes at the view's size: one scene; the split view's two, each drawn at the view's size
// and cut at the divider; a grid of variants, one per tile, and the grid's difference tile,
// above the caption's band. The scene view draws by its tiles, the inspector picks and reads
// back by them, the overlay labels them and F12 composes the slide: one account of the layout,
// the slide's.
#pragma once

#include <optional>
#include <vector>

#include "platform/glfw_window.h"
#include "shading/false_colour.h"
#include "slide/slide.h"

namespace phong {

struct ViewerState;

using ViewRegion = SlideTile;

// The grid of variants is on screen (a step's own, or the command line's, and not turned off).
bool gridShown(const ViewerState& state);
// A lesson step's code is beside the view (its "code", and not turned off with N).
bool codeShown(const ViewerState& state);

// The slide the window shows in `area` (the window left of the docked panel): the state's scene,
// its split or grid, and in a lesson the step's title, caption and code, the code in a column at
// the right as `render --code` lays it out. The 3-D view is the slide's frame:
// slide.scene.render's size, from the top left.
Slide viewSlide(const ViewerState& state, PixelSize area);
// The 3-D view's size in `area`: the slide's frame, left of a step's code and above its
// caption's band (the view's top-left corner is the area's).
PixelSize frameSize(const ViewerState& state, PixelSize area);

// What the slide's legend says: the false-colour map shown, or the split's difference (Shift+B)
// and its largest channel difference; none otherwise.
std::optional<MapLegend> viewLegend(const ViewerState& state, int difference_largest);

// The regions of the view, in order: one; left then right; or the grid's tiles.
std::vector<ViewRegion> viewRegions(const ViewerState& state, PixelSize area);

// The region holding view pixel (x, y), or -1.
int regionAt(const std::vector<ViewRegion>& regions, int x, int y);

}  // namespace phong
