// The viewer's inspector view (docs/inspector.md): the surface point picked with Ctrl + click,
// its breakdown each frame (viewer/pixel_inspector.h, the CPU reference), the GPU's pixel there
// read back through gl/read_pixels only when what was drawn there may have changed, the arrows
// at the point and their labels. It reports what it has to say as text; the app shows it.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "platform/glfw_window.h"
#include "scene/scene.h"
#include "viewer/pixel_inspector.h"
#include "viewer/view_regions.h"

namespace phong {

class SceneView;
struct ViewerState;

class InspectorView {
 public:
  // Probes the frame at pixel (x, y) of the 3-D view (top-left origin; in the split view, the
  // side under it, in a grid the tile) and keeps the surface point there. A message when there is
  // nothing to inspect or the probe fails; the pick itself is said after the next frame (update()).
  std::optional<std::string> pick(SceneView& view, const ViewerState& state, PixelSize size, int x,
                                  int y);
  void clear();
  bool active() const { return picked_.has_value(); }

  // The breakdown for the scene as it is, after the frame is drawn (the GPU's pixel read from
  // it); `arrow_length` sizes the arrows, `highlighted` is the panel's hovered light (-1 none).
  // Returns the pick's announcement once, after the frame that follows it.
  std::optional<std::string> update(const ViewerState& state, PixelSize size, float arrow_length,
                                    int highlighted);
  // The marker and the arrows' labels, over the frame (ImGui's foreground list).
  void drawLabels(const ViewerState& state, PixelSize framebuffer, PixelSize window,
                  PixelSize size) const;
  // The same scene drawn by another program: the GPU's pixel is read again.
  void forgetReadBack() { read_back_.reset(); }

  const PixelInspection* inspection() const { return picked_ ? &inspection_ : nullptr; }
  const std::vector<GizmoVertex>* arrows() const { return picked_ ? &arrow_lines_ : nullptr; }
  // The region of `regions` the point was picked on, or nullptr when none is inspected.
  long picks() const { return picks_; }
  const ViewRegion* activeRegion(const std::vector<ViewRegion>& regions) const {
    return picked_ && region_ >= 0 && region_ < int(regions.size()) ? &regions[std::size_t(region_)]
                                                                    : nullptr;
  }

 private:
  // The region the point was picked on, as the view is now: the split's side or the grid's tile
  // clicked explains its own scene. nullopt when the layout no longer has it.
  std::optional<ViewRegion> shownRegion(const ViewerState& state, PixelSize size) const;

  std::optional<PickedPoint> picked_;
  int region_ = 0;  // the region of viewRegions() picked on
  // What that region was: a layout where it is another (another step's grid, the split turned
  // on) ends the inspection rather than explain what was not clicked.
  std::string region_label_;
  int region_count_ = 0;
  long picks_ = 0;  // successful picks so far (the panel scrolls to each new one)
  PixelInspection inspection_;
  std::vector<GizmoVertex> arrow_lines_;
  std::vector<ArrowLabel> arrow_labels_;
  bool announce_ = false;
  // The GPU's pixel at the inspected point, and what it was read back from.
  struct ReadBack {
    Scene scene;
    std::string map;  // the map shown, "" none
    glm::ivec2 pixel{0};
    int width = 0, height = 0;
    std::array<int, 3> rgb{};
  };
  std::optional<ReadBack> read_back_;
};

}  // namespace phong
