// What the viewer edits and shows, as plain data: the scene, which light is selected, which
// overlays are on, and, for a lesson, its steps and which one is shown. The input mapping and the
// panel change it; the frame loop draws it.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scene/lesson.h"
#include "scene/scene.h"
#include "scene/variants.h"
#include "shading/false_colour.h"
#include "slide/lesson_slides.h"
#include "viewer/scene_history.h"

namespace phong {

// A lesson opened in the viewer: its steps as written (docs/lessons.md).
struct ViewerLesson {
  Lesson lesson;
  std::vector<Slide> slides;
};

struct ViewerState {
  Scene scene;
  Camera home_camera;      // the camera as opened: what "reset camera" goes back to
  int selected_light = 0;  // index into scene.lights; -1 when the scene has none
  bool show_panel = true;
  // F11: the window fills the screen; Shift+F11 (view --present): that, with the panel hidden,
  // and back to the panel as it was before (panel_before_presenting).
  bool full_screen = false, presenting = false, panel_before_presenting = true;
  bool show_help = false;
  bool show_gizmos = true;
  bool unsaved_changes = false;
  // The scene as its file holds it (opened, saved, or the lesson's step as written): undoing
  // back to it leaves nothing unsaved.
  Scene saved_scene;

  std::shared_ptr<const ViewerLesson> lesson;  // null: a scene or model, not a lesson
  int step = 0;                                // the lesson's step shown, 0-based

  // The split view: `scene` left of the divider; right of it the same scene in the other
  // lighting model, or the step's comparison (split_scene) when it compares two steps.
  bool split = false;
  float split_divider = 0.5f;     // where the right side starts, as a fraction of the width
  bool split_difference = false;  // Shift+B: |left − right| as a heat map instead of the halves

  // Small multiples (scene/variants.h): the step's variants, or `view --variant`'s; shown as a
  // grid while show_grid (Shift+G turns it off and on again).
  VariantGrid grid;
  bool show_grid = false;
  // A lesson step's code (its "code") beside the frame, above the caption; N hides it and shows
  // it again.
  bool show_code = true;
  VariantGrid command_line_grid;  // --variant: the grid of every scene or step without its own
  // The variants' scenes for the scene as it is, made again when it changed.
  mutable struct {
    Scene base;
    std::vector<SceneVariant> variants;
    std::vector<Scene> scenes;
  } variant_cache;

  // A false-colour map shown instead of the shaded frame (F cycles them; the panel's Maps).
  std::optional<MapSpec> map;

  SceneHistory history;      // Ctrl+Z / Ctrl+Y
  bool quit_asked = false;   // Esc with unsaved changes: a second Esc quits without saving
  float ui_scale = 1.0f;     // the panel's size (--ui-scale, Ctrl + / Ctrl -)
  bool show_open = false;    // Ctrl+O: the list of files to open
  std::string open_request;  // a file to open (the list, or one dropped on the window)
};

// The scene shown is now what its file holds (just opened, saved or stepped to): nothing unsaved.
void markSaved(ViewerState& state);
// After an undo or redo: unsaved only where the scene differs from the file's.
void recheckUnsaved(ViewerState& state);

// The maps F steps through for the selected light, in order: N·L, f_att, s (a spot only), R·V,
// the light's contribution, the diffuse and specular terms, the normals.
std::vector<MapSpec> viewerMaps(const ViewerState& state);
// The next map after the one shown (or the first), none after the last. Returns the status line.
std::string cycleMap(ViewerState& state);

// Reads a lesson and every step's scene (each mesh loaded once, into `models`): what the viewer
// opens, and Ctrl+R reads again. Throws phong::Error naming the file and the field.
std::shared_ptr<const ViewerLesson> loadViewerLesson(const std::string& path,
                                                     const LoadOptions& options,
                                                     std::map<std::string, ModelData>& models);

// The scene drawn right of the divider: the step's other step, else `scene` in the other model:
// on the phong rung the other code (corrected | report-exact), on another rung the phong rung.
Scene splitRightScene(const ViewerState& state);
// The labels of the two sides: "corrected" / "report-exact", "blinn-phong" / "phong", or
// "step 3" / "step 4: <title>".
std::string splitLeftLabel(const ViewerState& state);
std::string splitRightLabel(const ViewerState& state);

// The grid's variants of the scene as it is now (cached; a variant whose changes no longer fit
// the edited scene shows the scene as it is).
const std::vector<Scene>& variantScenesOf(const ViewerState& state);

// Shows step `step` of the lesson as written (edits made during the step before are dropped) and
// turns the split view on when the step has a comparison. Returns the status line.
std::string goToStep(ViewerState& state, int step);

}  // namespace phong
