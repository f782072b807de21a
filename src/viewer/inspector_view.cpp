#include "viewer/inspector_view.h"

#include <imgui.h>

#include <algorithm>

#include "gl/read_pixels.h"
#include "util/error.h"
#include "viewer/scene_view.h"
#include "viewer/viewer_state.h"

namespace phong {

std::optional<std::string> InspectorView::pick(SceneView& view, const ViewerState& state,
                                               PixelSize size, int x, int y) {
  if (x < 0 || y < 0 || x >= size.width || y >= size.height) {
    return "pixel " + std::to_string(x) + " " + std::to_string(y) + " is outside the " +
           std::to_string(size.width) + "x" + std::to_string(size.height) +
           " 3-D view (the panel is right of it): nothing to inspect";
  }
  try {
    // In the split view, the side under the cursor is the scene probed.
    const bool right = state.split && float(x) >= state.split_divider * float(size.width);
    const Scene probed = right ? splitRightScene(state) : state.scene;
    view.useModelOf(probed);
    const std::optional<SurfaceSample> sample =
        view.renderer().probeSurface(probed, size.width, size.height, x, y);
    view.useModelOf(state.scene);
    if (!sample) {
      return "pixel " + std::to_string(x) + " " + std::to_string(y) +
             " shows the background: nothing to inspect";
    }
    picked_ = pickedPoint(*sample, probed.camera.view());
    right_side_ = right;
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

const Scene& InspectorView::shownScene(const ViewerState& state, Scene& right) const {
  if (!right_side_ || !state.split) return state.scene;
  right = splitRightScene(state);
  return right;
}

std::optional<std::string> InspectorView::update(const ViewerState& state, PixelSize size,
                                                 float arrow_length, int highlighted) {
  if (!picked_) return std::nullopt;
  Scene right;
  const Scene& shown = shownScene(state, right);  // the variant that was clicked
  inspection_ = inspectPoint(*picked_, shown, size.width, size.height);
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
      !state.split ||
      (!state.split_difference && inspection_.pixel &&
       (float(inspection_.pixel->x) >= state.split_divider * float(size.width)) == right_side_);
  if (inspection_.pixel && on_its_side) {
    const std::string map = state.map ? state.map->text : "";
    const bool same = read_back_ && read_back_->scene == shown && read_back_->map == map &&
                      read_back_->pixel == *inspection_.pixel && read_back_->width == size.width &&
                      read_back_->height == size.height;
    if (!same) {
      read_back_ = ReadBack{shown,
                            map,
                            *inspection_.pixel,
                            size.width,
                            size.height,
                            readPixel(inspection_.pixel->x, inspection_.pixel->y, size.height)};
    }
    inspection_.gpu_8bit = read_back_->rgb;
  }
  buildInspectorArrows(inspection_, shown, arrow_length, highlighted, arrow_lines_, arrow_labels_);
  if (!announce_ || !inspection_.pixel) return std::nullopt;
  announce_ = false;
  const auto text = [](const std::array<int, 3>& c) {
    return std::to_string(c[0]) + "," + std::to_string(c[1]) + "," + std::to_string(c[2]);
  };
  return "inspecting pixel " + std::to_string(inspection_.pixel->x) + " " +
         std::to_string(inspection_.pixel->y) + ": the equations give " +
         text(inspection_.reference_8bit) + ", the GPU drew " +
         (inspection_.gpu_8bit ? text(*inspection_.gpu_8bit) : std::string("(not read)"));
}

void InspectorView::drawLabels(const ViewerState& state, PixelSize framebuffer, PixelSize window,
                               PixelSize size) const {
  if (!picked_ || framebuffer.empty() || window.empty()) return;
  Scene right;
  const Scene& shown = shownScene(state, right);
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  // Framebuffer pixels → ImGui's window coordinates.
  const float sx = float(window.width) / float(framebuffer.width);
  const float sy = float(window.height) / float(framebuffer.height);
  if (inspection_.pixel) {
    const ImVec2 at(float(inspection_.pixel->x) * sx, float(inspection_.pixel->y) * sy);
    draw->AddCircle(at, 7.0f, IM_COL32(255, 255, 0, 255), 16, 2.0f);  // the marker
  }
  for (const ArrowLabel& label : arrow_labels_) {
    const std::optional<glm::ivec2> tip =
        projectToPixel(label.tip_world, shown.camera, size.width, size.height);
    if (!tip) continue;
    const ImU32 colour = IM_COL32(int(label.colour.r * 255), int(label.colour.g * 255),
                                  int(label.colour.b * 255), 255);
    const ImVec2 at(float(tip->x) * sx + 3.0f, float(tip->y) * sy - 8.0f);
    draw->AddText(ImVec2(at.x + 1, at.y + 1), IM_COL32(0, 0, 0, 255), label.text.c_str());
    draw->AddText(at, colour, label.text.c_str());
  }
}

}  // namespace phong
