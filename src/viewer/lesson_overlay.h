// What the viewer draws over the slide in its free space, in the frame's one ImGui pass: the HUD
// with the panel hidden, the arrows to lights outside the view, a shader's error banner and the
// question before quitting. The slide itself (labels, caption, code) is the slide's chrome
// (slide_chrome.h), as `render` composes it.
#pragma once

#include <string>

#include "viewer/imgui_layer.h"
#include "viewer/viewer_state.h"

namespace phong {

// With the panel hidden: a small line at the top right naming the selected light, the model
// and, in a lesson, the step.
// Over a grid or a split it stands at the bottom right, above the caption (`caption_height`
// high): the tiles' and sides' labels and the difference tile's scale are along their tops.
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
