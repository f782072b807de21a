// What the viewer draws over the 3-D view for a lecture: a lesson step's title, caption and
// "step 3 / 15" along the bottom, and the split view's divider and side labels. ImGui, in the
// frame's one ImGui pass.
#pragma once

#include <vector>

#include "viewer/view_regions.h"

#include <string>

#include "viewer/imgui_layer.h"
#include "viewer/viewer_state.h"

namespace phong {

// `view_width`: the 3-D view's width in window pixels (the part the panel does not cover).
// Returns the caption's height in window pixels (0 outside a lesson).
float drawLessonCaption(const ViewerState& state, const LectureFonts& fonts, float view_width);
// A lesson step's code (scene/code_excerpt.h) in the column `column_width` wide right of the
// 3-D view (viewer_app's viewSize leaves it), the view's caption beside it: each excerpt under
// its title, with line numbers, the lines the step is about on an amber band and wrapped, the
// others cut at the edge. PHONG_VIEWER_LAYOUT_LOG=1 says where it lies ("layout: the code of
// step N ...").
void drawLessonCode(const ViewerState& state, float view_width, float column_width,
                    float caption_height);
void drawSplitOverlay(const ViewerState& state, const LectureFonts& fonts, float view_width);
// The grid's labels, each in its tile's top-left corner, and the difference tile's scale, 0 to
// `difference_largest`/255. `regions` in framebuffer pixels, `to_window` their scale to the
// window's.
// With a map shown, each tile carries the map's legend under its label, as F12's grid does.
void drawGridOverlay(const std::vector<ViewRegion>& regions, const LectureFonts& fonts,
                     float to_window, int difference_largest, const MapSpec* map);
// With the panel hidden: a small line at the top right naming the selected light, the model
// and, in a lesson, the step.
// Over a grid it stands at the bottom right, above the caption (`caption_height` high): the
// tiles' labels and the difference tile's scale are along their tops.
void drawHud(const ViewerState& state, const LectureFonts& fonts, float view_width,
             float caption_height);
// An arrow at the 3-D view's edge for each light outside it, in its colour, with its number (the
// selected one larger), pointing the way to it.
void drawOffscreenLights(const ViewerState& state, float view_width, float view_height);
// A shader that does not build: its log (file:line and message) as a red banner across the top
// of the 3-D view, until a reload builds; the picture under it is the last good program's.
// Esc over unsaved changes: the question, across the middle of the 3-D view, where the user looks
// when the window does not close (the panel's status line may be hidden).
void drawQuitQuestion(const ViewerState& state, const LectureFonts& fonts, float view_width,
                      float view_height);
void drawShaderBanner(const std::string& log, const LectureFonts& fonts, float view_width);

}  // namespace phong
