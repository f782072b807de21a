// What the viewer draws over the 3-D view for a lecture: a lesson step's title, caption and
// "step 3 / 15" along the bottom, and the split view's divider and side labels. ImGui, in the
// frame's one ImGui pass.
#pragma once

#include "viewer/imgui_layer.h"
#include "viewer/viewer_state.h"

namespace phong {

// `view_width`: the 3-D view's width in window pixels (the part the panel does not cover).
void drawLessonCaption(const ViewerState& state, const LectureFonts& fonts, float view_width);
void drawSplitOverlay(const ViewerState& state, const LectureFonts& fonts);

}  // namespace phong
