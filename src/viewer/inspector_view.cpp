#include "viewer/inspector_view.h"

#include <imgui.h>

#include <algorithm>

#include "gl/read_pixels.h"
#include "util/error.h"
#include "viewer/scene_view.h"
#include "viewer/view_regions.h"
#include "viewer/viewer_state.h"

namespace phong {

std::optional<std::string> InspectorView::pick(SceneView& view, const ViewerState& state,
                                               PixelSize area, int x, int y) {
  const PixelSize size = frameSize(state, area);  // the 3-D view, left of a lesson's code
  if (x < 0 || y < 0 || x >= size.width || y >= size.height) {
    return "pixel " + std::to_string(x) + " " + std::to_string(y) + " is outside the " +
           std::to_string(size.width) + "x" + std::to_string(size.height) +
           " 3-D view (the panel is right of it): nothing to inspect";
  }
  try {
    // In the split view the side under the cursor is the scene probed, in a grid the tile.
    const std::vector<ViewRegion> regions = viewRegions(state, area);
    const int region = regionAt(regions, x, y);
    if (region < 0 || regions[std::size_t(region)].difference) {
      return "pixel " + std::to_string(x) + " " + std::to_string(y) +
             (region < 0 ? " is between the grid's tiles" : " is on the difference map") +
             ": nothing to inspect (Ctrl+click a variant)";
    }
    const ViewRegion& picked = regions[std::size_t(region)];
    const Scene& probed = picked.scene;
    view.useModelOf(probed);
    const std::optional<SurfaceSample> sample = view.renderer().probeSurface(
        probed, picked.frame.width, picked.frame.height, x - picked.frame.x, y - picked.frame.y);
    view.useModelOf(state.scene);
    if (!sample) {
      return "pixel " + std::to_string(x) + " " + std::to_string(y) +
             " shows the background: nothing to inspect";
    }
    picked_ = pickedPoint(*sample, probed.camera.view());
    region_ = region;
    region_label_ = picked.label;
    region_count_ = int(regions.size());
    ++picks_;
    announce_ = true;  // said with the GPU's pixel, after the next frame
    return std::nullopt;
  } catch (const Error& error) {
    return std::string("cannot inspect: ") + error.what();
  }
}

void InspectorView::clear() {
  picked_.reset();
  read_back_.reset();
}

std::optional<ViewRegion> InspectorView::shownRegion(const ViewerState& state,
                                                     PixelSize size) const {
  std::vector<ViewRegion> regions = viewRegions(state, size);
  // The view changed (another step, the grid or the split turned on or off): not the region
  // that was clicked.
  if (region_ < 0 || region_ >= int(regions.size()) || int(regions.size()) != region_count_ ||
      regions[std::size_t(region_)].label != region_label_ ||
      regions[std::size_t(region_)].difference) {
    return std::nullopt;
  }
  return std::move(regions[std::size_t(region_)]);
}

std::optional<std::string> InspectorView::update(const ViewerState& state, PixelSize size,
                                                 float arrow_length, int highlighted) {
  if (!picked_) return std::nullopt;
  const std::optional<ViewRegion> region = shownRegion(state, size);  // the variant clicked
  if (!region) {
    clear();
    return std::string("the view changed: the inspected tile or side is gone (Ctrl+click again)");
  }
  const Scene& shown = region->scene;
  const TileRect& frame = region->frame;
  inspection_ = inspectPoint(*picked_, shown, frame.width, frame.height);
  if (state.map) {
    // On a map the inspector explains the value shown, and the pixel is the map's colour.
    inspection_.map = *state.map;
    inspection_.map_value = mapValue(*state.map, inspection_.terms);
    inspection_.reference_8bit = eightBitColour(mapColour(*state.map, inspection_.terms));
  }
  // The GPU's pixel at the point, from the frame just drawn (before gizmos and panel): one
  // pixel, so the readback costs a sync and a few bytes. In the split view, read where the point
  // lies on the side it was picked on (the other side draws another scene there), not over the
  // difference image. A readback waits for the frame to finish, which on llvmpipe costs more
  // than the rest of the inspector together (bench/inspector_frames.sh): read again only when
  // what was drawn there may have changed.
  const bool on_its_side =
      !(state.split && state.split_difference) && inspection_.pixel &&
      region->shown.contains(frame.x + inspection_.pixel->x, frame.y + inspection_.pixel->y);
  if (inspection_.pixel && on_its_side) {
    const std::string map = state.map ? state.map->text : "";
    const glm::ivec2 at = glm::ivec2(frame.x, frame.y) + *inspection_.pixel;  // in the view
    const bool same = read_back_ && read_back_->scene == shown && read_back_->map == map &&
                      read_back_->pixel == at && read_back_->width == size.width &&
                      read_back_->height == size.height;
    if (!same) {
      read_back_ =
          ReadBack{shown, map, at, size.width, size.height, readPixel(at.x, at.y, size.height)};
    }
    inspection_.gpu_8bit = read_back_->rgb;
  }
  buildInspectorArrows(inspection_, shown, arrow_length, highlighted, arrow_lines_, arrow_labels_);
  if (!announce_ || !inspection_.pixel) return std::nullopt;
  announce_ = false;
  const auto text = [](const std::array<int, 3>& c) {
    return std::to_string(c[0]) + "," + std::to_string(c[1]) + "," + std::to_string(c[2]);
  };
  // Said in the view's pixels, where it was clicked; in a grid, with the tile's label.
  return "inspecting pixel " + std::to_string(frame.x + inspection_.pixel->x) + " " +
         std::to_string(frame.y + inspection_.pixel->y) +
         (gridShown(state) ? " (" + region->label + ")" : std::string()) + ": the equations give " +
         text(inspection_.reference_8bit) + ", the GPU drew " +
         (inspection_.gpu_8bit ? text(*inspection_.gpu_8bit) : std::string("(not read)"));
}

void InspectorView::drawLabels(const ViewerState& state, PixelSize framebuffer, PixelSize window,
                               PixelSize size) const {
  if (!picked_ || framebuffer.empty() || window.empty()) return;
  const std::optional<ViewRegion> region = shownRegion(state, size);
  if (!region) return;
  const Scene& shown = region->scene;
  const TileRect& frame = region->frame;
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  // Framebuffer pixels → ImGui's window coordinates.
  const float sx = float(window.width) / float(framebuffer.width);
  const float sy = float(window.height) / float(framebuffer.height);
  if (inspection_.pixel) {
    const ImVec2 at(float(frame.x + inspection_.pixel->x) * sx,
                    float(frame.y + inspection_.pixel->y) * sy);
    // The marker, sized with the UI: a ring round the point and four ticks reaching out past
    // the mouse pointer, so that the point shows beside the cursor, not under it; each drawn
    // dark under yellow, for any background.
    const float s = std::max(1.0f, state.ui_scale);
    const float ring = 8.0f * s, inner = 12.0f * s, outer = 26.0f * s, thick = 2.0f * s;
    for (const auto& [colour, width] : {std::pair{IM_COL32(0, 0, 0, 200), thick + 2.0f * s},
                                        std::pair{IM_COL32(255, 230, 0, 255), thick}}) {
      draw->AddCircle(at, ring, colour, 24, width);
      for (const ImVec2 d : {ImVec2(1, 0), ImVec2(-1, 0), ImVec2(0, 1), ImVec2(0, -1)}) {
        draw->AddLine(ImVec2(at.x + d.x * inner, at.y + d.y * inner),
                      ImVec2(at.x + d.x * outer, at.y + d.y * outer), colour, width);
      }
    }
  }
  for (const ArrowLabel& label : arrow_labels_) {
    const std::optional<glm::ivec2> tip =
        projectToPixel(label.tip_world, shown.camera, frame.width, frame.height);
    if (!tip) continue;
    const glm::ivec2 in_view = *tip + glm::ivec2(frame.x, frame.y);
    const ImU32 colour = IM_COL32(int(label.colour.r * 255), int(label.colour.g * 255),
                                  int(label.colour.b * 255), 255);
    const ImVec2 at(float(in_view.x) * sx + 3.0f, float(in_view.y) * sy - 8.0f);
    draw->AddText(ImVec2(at.x + 1, at.y + 1), IM_COL32(0, 0, 0, 255), label.text.c_str());
    draw->AddText(at, colour, label.text.c_str());
  }
}

}  // namespace phong
