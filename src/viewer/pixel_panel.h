// The panel's "Pixel" section: every vector and factor of the equations at the picked point
// (viewer/pixel_inspector.h), in the order docs/inspector.md lists them, for the scene's lighting
// model; the report's values (d from the eye, N·L unclamped) in report-exact.
#pragma once

#include "scene/scene.h"
#include "viewer/pixel_inspector.h"

namespace phong {

// Draws the section inside the panel window; returns the light whose row the mouse is over
// (its index in scene.lights), or -1.
int drawPixelSection(const PixelInspection& inspection, const Scene& scene);

}  // namespace phong
