// The viewer's events: the split's divider dragged, Ctrl + click, keys through the key table
// (key_bindings.h) into commands, the mouse's camera, dropped files; and the effects commands
// ask of the app (save, screenshots, reloads, quit).
#include <algorithm>
#include <cmath>
#include <variant>

#include "viewer/imgui_layer.h"
#include "viewer/viewer_app.h"

namespace phong {

bool ViewerApp::dragDivider(const InputEvent& event) {
  if (!state_.split) return false;
  const float width = view_window_width_;
  if (const auto* button = std::get_if<MouseButtonEvent>(&event)) {
    if (button->button != MouseButton::Left) return false;
    if (!button->pressed) {
      const bool was = dragging_divider_;
      dragging_divider_ = false;
      return was;
    }
    // A press within 8 px of the divider takes it; elsewhere the camera turns as usual.
    dragging_divider_ = std::abs(cursor_x_ - double(state_.split_divider * width)) <= 8.0;
    return dragging_divider_;
  }
  if (const auto* cursor = std::get_if<CursorEvent>(&event)) {
    if (!dragging_divider_ || width <= 0.0f) return false;
    state_.split_divider = std::clamp(float(cursor->x) / width, 0.05f, 0.95f);
    return true;
  }
  return false;
}

void ViewerApp::processEvents() {
  window_.takeEvents(events_);
  const bool ui_keys = imgui_->wantsKeyboard();
  const bool ui_mouse = imgui_->wantsMouse();
  const float window_height = float(window_.windowSize().height);
  for (const InputEvent& event : events_) {
    if (const auto* cursor = std::get_if<CursorEvent>(&event)) {
      cursor_x_ = cursor->x;
      cursor_y_ = cursor->y;
    }
    if (!ui_mouse && dragDivider(event)) continue;
    if (const auto* button = std::get_if<MouseButtonEvent>(&event);
        button != nullptr && !ui_mouse && button->pressed && button->button == MouseButton::Left &&
        (button->mods & kModCtrl) != 0) {
      pickUnderCursor();  // Ctrl + click inspects; it does not start an orbit
      continue;
    }
    if (const auto* key = std::get_if<KeyEvent>(&event)) {
      if (ui_keys) continue;  // typing into a panel field
      const bool asked = state_.quit_asked;
      const CommandResult result = handleKey(*key, state_);
      if (!result.message.empty()) panel_info_.status = result.message;
      // Asking before quitting is said where the user looks when the window does not close.
      if (state_.quit_asked && !asked) report(result.message);
      perform(result.effect);
    } else if (const auto* button = std::get_if<MouseButtonEvent>(&event)) {
      mouse_.onButton(*button, ui_mouse);
    } else if (const auto* cursor = std::get_if<CursorEvent>(&event)) {
      if (mouse_.onCursor(*cursor, state_.scene.camera, window_height)) {
        state_.unsaved_changes = true;
      }
    } else if (const auto* drop = std::get_if<DropEvent>(&event)) {
      if (!drop->paths.empty()) state_.open_request = drop->paths.front();
    } else if (const auto* scroll = std::get_if<ScrollEvent>(&event)) {
      // Over the docked panel the wheel is the panel's, even before ImGui has seen the cursor
      // arrive there (its wantsMouse is the last frame's).
      const bool over_panel = state_.show_panel && cursor_x_ >= double(view_window_width_);
      if (mouse_.onScroll(*scroll, state_.scene.camera, ui_mouse || over_panel)) {
        state_.unsaved_changes = true;
      }
    }
    if (quit_) return;
  }
}

void ViewerApp::perform(Effect effect) {
  switch (effect) {
    case Effect::None:
      break;
    case Effect::SaveScene:
      report(document_.save(state_));
      break;
    case Effect::Screenshot:
      saveScreenshot();
      break;
    case Effect::WindowScreenshot:
      window_screenshot_pending_ = true;
      break;
    case Effect::FullScreen:
      if (!window_.setFullScreen(state_.full_screen)) {
        state_.full_screen = false;
        report("no monitor to fill: the window stays as it is");
      }
      break;
    case Effect::ReloadShaders:
      reloadShaders("F5");
      break;
    case Effect::PickUnderCursor:
      pickUnderCursor();
      break;
    case Effect::ReloadFromDisk: {
      std::string message;
      std::optional<LoadedModels> loaded = document_.reload(state_, &message);
      adopt(std::move(loaded), message);
      break;
    }
    case Effect::ClearPick:
      inspector_.clear();
      panel_info_.inspection = nullptr;
      break;
    case Effect::Quit:
      quit_ = true;
      break;
  }
}

}  // namespace phong
