// Edits the viewer makes to a scene, as pure functions: moving and aiming lights, stepping the
// attenuation, cut-off and exponent, adding and removing lights. Each keeps the scene valid
// (validateScene passes after it), by clamping to the ranges of scene/parameter_ranges.h.
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "scene/parameter_ranges.h"
#include "scene/scene.h"
#include "viewer/viewer_state.h"

namespace phong {

// The limits the viewer clamps to are the table's edit_min / edit_max (scene/parameter_ranges.h).

// Turns `direction` by `angle_deg` towards `toward` (a unit world axis), stopping on it rather
// than overshooting. Keeps the length. Pointing straight away from `toward`, it turns about any
// perpendicular axis, so every press moves it.
glm::vec3 tiltToward(const glm::vec3& direction, const glm::vec3& toward, float angle_deg);

// Clamps every field the viewer can edit into its valid range (colours to [0, 1], c0 > 0,
// cut-off to (0, 90], coordinates to +-1e6, a zero direction back to -Z, a camera
// validateScene refuses back to `fallback`'s position, target and up).
void keepValid(Scene& scene, const Camera& fallback_camera);

// Selected light, or nullptr when there is none.
Light* selectedLight(ViewerState& state);
const Light* selectedLight(const ViewerState& state);
void clampSelection(ViewerState& state);

// Adds a light of `type` (refused when the scene has kMaxLightsPerType of that type already)
// placed where it shows on the mesh; selects it. Returns false when refused.
bool addLight(ViewerState& state, LightType type);
// Selects the first light that is on and in view (a directional light's arrow always is), else
// the first that is on, else light 0: what a scene or a lesson step opens with.
void selectLightInView(ViewerState& state, float aspect);
void removeSelectedLight(ViewerState& state);

// Changes the type of light `index`, keeping its other fields; refused (false) when that type is
// full.
bool setLightType(ViewerState& state, int index, LightType type);

// Where a saved scene should point for its mesh: the model's path relative to the folder of the
// saved file when both are on one tree, else the absolute path.
std::string meshPathForSavedScene(const std::string& mesh_path, const std::string& save_path);

}  // namespace phong
