// What the viewer edits and shows, as plain data: the scene, which light is selected, which
// overlays are on. The input mapping and the panel change it; the frame loop draws it.
#pragma once

#include "scene/scene.h"

namespace phong {

struct ViewerState {
  Scene scene;
  Camera home_camera;      // the camera as opened: what "reset camera" goes back to
  int selected_light = 0;  // index into scene.lights; -1 when the scene has none
  bool show_panel = true;
  bool show_help = false;
  bool show_gizmos = true;
  bool unsaved_changes = false;
};

}  // namespace phong
