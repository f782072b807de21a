// The panel's "Pixel" section: every vector and factor of the equations at the picked point
// (viewer/pixel_inspector.h), in the order docs/inspector.md lists them, for the scene's lighting
// model; the report's values (d from the eye, N·L unclamped) in report-exact.
#pragma once

#include "scene/scene.h"
#include "viewer/pixel_inspector.h"
#include "viewer/viewer_state.h"

namespace phong {

// Draws the section inside the panel window; returns the light whose row the mouse is over
// (its index in scene.lights), or -1. Each light on is one row with its share of the sum; the
// selected light's (or the only one's) opens to every factor, so that the breakdown fits the
// panel on a projector; a click on another light's row selects it.
int drawPixelSection(const PixelInspection& inspection, ViewerState& state);

}  // namespace phong
