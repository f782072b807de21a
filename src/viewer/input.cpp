#include "viewer/input.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "viewer/camera_control.h"
#include "viewer/scene_edit.h"

namespace phong {
namespace {

const glm::vec3 kPlusX{1, 0, 0}, kPlusY{0, 1, 0}, kPlusZ{0, 0, 1};

KeyBinding bind(Key key, Command command, const char* keys, const char* what) {
  KeyBinding b;
  b.key = key;
  b.command = command;
  b.keys = keys;
  b.what = what;
  return b;
}

KeyBinding stepped(KeyBinding b, glm::vec3 axis, float step, float shift_step) {
  b.axis = axis;
  b.step = step;
  b.shift_step = shift_step;
  b.repeats = true;
  return b;
}

KeyBinding withMods(KeyBinding b, unsigned mods) {
  b.mods = mods;
  return b;
}

KeyBinding withIndex(KeyBinding b, int index) {
  b.index = index;
  return b;
}

std::vector<KeyBinding> buildBindings() {
  std::vector<KeyBinding> t;
  const char* select_what = "select light 1 ... 9, in the scene's order";
  for (int i = 0; i < 9; ++i) {
    const Key key = static_cast<Key>(static_cast<int>(Key::Num1) + i);
    t.push_back(withIndex(bind(key, Command::SelectLight, "1 ... 9", select_what), i));
  }
  const char* cycle_what = "select the next / previous light";
  t.push_back(withIndex(bind(Key::Tab, Command::CycleLight, "Tab / Shift+Tab", cycle_what), 1));
  t.push_back(
      withMods(withIndex(bind(Key::Tab, Command::CycleLight, "Tab / Shift+Tab", cycle_what), -1),
               kModShift));

  struct AxisKey {
    Key key;
    glm::vec3 axis;
    const char* keys;
    const char* what;
  };
  const AxisKey moves[] = {
      {Key::A, -kPlusX, "A / D",
       "move the selected light along world -X / +X (a directional light turns, as with Alt)"},
      {Key::D, kPlusX, "A / D",
       "move the selected light along world -X / +X (a directional light turns, as with Alt)"},
      {Key::Q, -kPlusY, "Q / E",
       "move the selected light along world -Y / +Y (a directional light turns)"},
      {Key::E, kPlusY, "Q / E",
       "move the selected light along world -Y / +Y (a directional light turns)"},
      {Key::W, -kPlusZ, "W / S",
       "move the selected light along world -Z / +Z (a directional light turns)"},
      {Key::S, kPlusZ, "W / S",
       "move the selected light along world -Z / +Z (a directional light turns)"},
  };
  for (const AxisKey& m : moves) {
    t.push_back(stepped(bind(m.key, Command::MoveLight, m.keys, m.what), m.axis, kMoveStep,
                        kMoveShiftStep));
  }
  for (const AxisKey& m : moves) {
    t.push_back(withMods(
        stepped(
            bind(m.key, Command::TiltLight, "Alt + A D Q E W S",
                 "turn a spot's axis or a directional light towards -X +X -Y +Y -Z +Z, degrees"),
            m.axis, kTiltStepDeg, kTiltShiftStepDeg),
        kModAlt));
  }
  t.push_back(
      bind(Key::Space, Command::ToggleLight, "Space", "switch the selected light on / off"));

  struct StepKey {
    Key key;
    Command command;
    float sign, which, step, shift_step;
    const char* keys;
    const char* what;
  };
  const StepKey steps[] = {
      {Key::U, Command::AdjustAttenuation, 1, 0, 0.1f, 0.5f, "U / J",
       "attenuation c0 (constant) up / down, kept > 0"},
      {Key::J, Command::AdjustAttenuation, -1, 0, 0.1f, 0.5f, "U / J",
       "attenuation c0 (constant) up / down, kept > 0"},
      {Key::I, Command::AdjustAttenuation, 1, 1, 0.05f, 0.25f, "I / K",
       "attenuation c1 (linear) up / down"},
      {Key::K, Command::AdjustAttenuation, -1, 1, 0.05f, 0.25f, "I / K",
       "attenuation c1 (linear) up / down"},
      {Key::O, Command::AdjustAttenuation, 1, 2, 0.01f, 0.05f, "O / L",
       "attenuation c2 (quadratic) up / down"},
      {Key::L, Command::AdjustAttenuation, -1, 2, 0.01f, 0.05f, "O / L",
       "attenuation c2 (quadratic) up / down"},
      {Key::LeftBracket, Command::AdjustCutoff, -1, 0, 1.0f, 5.0f, "[ / ]",
       "spot cut-off angle down / up, degrees, kept in (0, 90]"},
      {Key::RightBracket, Command::AdjustCutoff, 1, 0, 1.0f, 5.0f, "[ / ]",
       "spot cut-off angle down / up, degrees, kept in (0, 90]"},
      {Key::Comma, Command::AdjustExponent, -1, 0, 0.1f, 1.0f, ", / .",
       "spot exponent down / up, kept in [0, 1000]"},
      {Key::Period, Command::AdjustExponent, 1, 0, 0.1f, 1.0f, ", / .",
       "spot exponent down / up, kept in [0, 1000]"},
  };
  for (const StepKey& s : steps) {
    t.push_back(stepped(bind(s.key, s.command, s.keys, s.what), glm::vec3(s.sign, s.which, 0),
                        s.step, s.shift_step));
  }

  t.push_back(bind(Key::Z, Command::ToggleAmbient, "Z", "ambient term (Ia Ka) on / off"));
  t.push_back(bind(Key::X, Command::ToggleDiffuse, "X", "diffuse terms of all lights on / off"));
  t.push_back(bind(Key::C, Command::ToggleSpecular, "C", "specular terms of all lights on / off"));
  t.push_back(bind(Key::V, Command::ToggleEmissive, "V", "emissive term (Ke) on / off"));
  t.push_back(bind(Key::M, Command::ToggleLightingModel, "M",
                   "lighting model: corrected / report-exact (the report's code as written)"));

  const char* orbit_what = "orbit the camera around its target, degrees";
  t.push_back(stepped(bind(Key::Left, Command::OrbitCamera, "arrow keys", orbit_what),
                      glm::vec3(-1, 0, 0), 5.0f, 15.0f));
  t.push_back(stepped(bind(Key::Right, Command::OrbitCamera, "arrow keys", orbit_what),
                      glm::vec3(1, 0, 0), 5.0f, 15.0f));
  t.push_back(stepped(bind(Key::Up, Command::OrbitCamera, "arrow keys", orbit_what),
                      glm::vec3(0, 1, 0), 5.0f, 15.0f));
  t.push_back(stepped(bind(Key::Down, Command::OrbitCamera, "arrow keys", orbit_what),
                      glm::vec3(0, -1, 0), 5.0f, 15.0f));
  const char* zoom_what = "zoom the camera out / in, wheel notches";
  t.push_back(stepped(bind(Key::Minus, Command::ZoomCamera, "- / =", zoom_what),
                      glm::vec3(-1, 0, 0), 1.0f, 4.0f));
  t.push_back(stepped(bind(Key::Equal, Command::ZoomCamera, "- / =", zoom_what), glm::vec3(1, 0, 0),
                      1.0f, 4.0f));
  t.push_back(bind(Key::R, Command::ResetCamera, "R", "reset the camera to the scene's"));

  t.push_back(bind(Key::H, Command::ToggleHelp, "H / F1", "show / hide this help"));
  t.push_back(bind(Key::F1, Command::ToggleHelp, "H / F1", "show / hide this help"));
  t.push_back(bind(Key::P, Command::TogglePanel, "P", "show / hide the panel"));
  t.push_back(bind(Key::G, Command::ToggleGizmos, "G", "show / hide the light gizmos"));
  t.push_back(
      withMods(bind(Key::S, Command::SaveScene, "Ctrl+S",
                    "save the scene (to --save-to, default NAME.saved.json beside the opened file; "
                    "with no scene named, default.saved.json in the current folder)"),
               kModCtrl));
  t.push_back(bind(Key::F12, Command::Screenshot, "F12",
                   "screenshot of the 3-D view alone (to --screenshot-to)"));
  t.push_back(bind(Key::F11, Command::WindowScreenshot, "F11",
                   "screenshot of the whole window, panel and gizmos included"));
  t.push_back(bind(Key::F5, Command::ReloadShaders, "F5", "reload the shaders now"));
  const char* next_what = "a lesson's next / previous step (as written: edits are dropped)";
  t.push_back(bind(Key::PageDown, Command::NextStep, "PageDown / PageUp", next_what));
  t.push_back(bind(Key::PageUp, Command::PreviousStep, "PageDown / PageUp", next_what));
  t.push_back(
      withMods(bind(Key::Right, Command::NextStep, "Ctrl+Right / Ctrl+Left", next_what), kModCtrl));
  t.push_back(withMods(bind(Key::Left, Command::PreviousStep, "Ctrl+Right / Ctrl+Left", next_what),
                       kModCtrl));
  t.push_back(
      bind(Key::T, Command::PickPoint, "T / Shift+T",
           "inspect the surface point under the mouse (as Ctrl + click) / stop inspecting"));
  t.push_back(withMods(bind(Key::T, Command::ClearPick, "T / Shift+T",
                            "inspect the surface point under the mouse (as Ctrl + click) / stop "
                            "inspecting"),
                       kModShift));
  t.push_back(bind(Key::F, Command::CycleMap, "F / Shift+F",
                   "false-colour maps of the selected light: N·L, f_att, s, R·V, its share, "
                   "then the terms and the normals / back to the shaded frame"));
  t.push_back(withMods(bind(Key::F, Command::MapOff, "F / Shift+F",
                            "false-colour maps of the selected light: N·L, f_att, s, R·V, its "
                            "share, then the terms and the normals / back to the shaded frame"),
                       kModShift));
  t.push_back(bind(Key::B, Command::ToggleSplit, "B",
                   "split view: this lighting model left, the other right (drag the divider)"));
  t.push_back(
      withMods(bind(Key::B, Command::ToggleSplitDifference, "Shift+B",
                    "the split view's difference: a heat map of abs(left - right), with its scale"),
               kModShift));
  const char* scale_what = "the panel bigger / smaller (fonts, widgets and plots together)";
  t.push_back(withMods(
      withIndex(bind(Key::Equal, Command::ScaleUi, "Ctrl+= / Ctrl+-", scale_what), 1), kModCtrl));
  t.push_back(withMods(
      withIndex(bind(Key::Minus, Command::ScaleUi, "Ctrl+= / Ctrl+-", scale_what), -1), kModCtrl));
  t.push_back(withMods(bind(Key::O, Command::OpenFile, "Ctrl+O",
                            "open another scene, lesson or model: those in the opened file's "
                            "folder and in the data folder (or drop a file on the window)"),
                       kModCtrl));
  const char* undo_what = "undo / redo the last edit (keys, panel, camera)";
  t.push_back(withMods(bind(Key::Z, Command::Undo, "Ctrl+Z / Ctrl+Y", undo_what), kModCtrl));
  t.push_back(withMods(bind(Key::Y, Command::Redo, "Ctrl+Z / Ctrl+Y", undo_what), kModCtrl));
  t.push_back(withMods(bind(Key::Z, Command::Redo, "Ctrl+Shift+Z", "redo, as Ctrl+Y"),
                       kModCtrl | kModShift));
  t.push_back(withMods(bind(Key::R, Command::ReloadFromDisk, "Ctrl+R",
                            "read the opened file again from disk (edits are dropped)"),
                       kModCtrl));
  t.push_back(bind(Key::Escape, Command::Quit, "Esc",
                   "quit (exit code 0); with unsaved changes a second Esc quits without saving"));
  return t;
}

std::string lightLabel(const ViewerState& state) {
  const Light* light = selectedLight(state);
  if (light == nullptr) return "no light";
  return "light " + std::to_string(state.selected_light + 1) + " (" + toString(light->type) + ")";
}

std::string vecText(const glm::vec3& v) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.3g, %.3g, %.3g)", double(v.x), double(v.y), double(v.z));
  return text;
}

float snapped(float value) { return std::round(value * 1e4f) / 1e4f; }

CommandResult editLight(const ViewerCommand& c, ViewerState& state) {
  Light* light = selectedLight(state);
  if (light == nullptr) return {Effect::None, "no light selected"};
  const std::string label = lightLabel(state);
  const bool is_spot = light->type == LightType::Spot;
  const bool is_directional = light->type == LightType::Directional;
  switch (c.command) {
    case Command::MoveLight:
      if (is_directional) {
        // A light at infinity has no position to move: the same keys aim it.
        const float angle = c.amount > kMoveStep ? kTiltShiftStepDeg : kTiltStepDeg;
        light->direction = tiltToward(light->direction, c.axis, angle);
        return {Effect::None, label + " direction " + vecText(light->direction)};
      }
      light->position += c.axis * c.amount;
      return {Effect::None, label + " at " + vecText(light->position)};
    case Command::TiltLight:
      if (light->type == LightType::Point) return {Effect::None, label + " has no direction"};
      light->direction = tiltToward(light->direction, c.axis, c.amount);
      return {Effect::None, label + " direction " + vecText(light->direction)};
    case Command::ToggleLight:
      light->enabled = !light->enabled;
      return {Effect::None, label + (light->enabled ? " on" : " off")};
    case Command::AdjustAttenuation: {
      if (is_directional) return {Effect::None, label + " is not attenuated"};
      const int which = int(c.axis.y);
      float& constant = light->attenuation[which];
      constant = snapped(constant + c.axis.x * c.amount);
      if (which == 0 && constant < ranges::kAttenuationC0.edit_min) {
        constant = ranges::kAttenuationC0.edit_min;
      }
      if (constant < 0.0f) constant = 0.0f;
      return {Effect::None, label + " attenuation " + vecText(light->attenuation)};
    }
    case Command::AdjustCutoff:
      if (!is_spot) return {Effect::None, label + " has no cut-off (spot lights only)"};
      light->cutoff_deg = glm::clamp(snapped(light->cutoff_deg + c.axis.x * c.amount),
                                     ranges::kCutoffDeg.edit_min, ranges::kCutoffDeg.edit_max);
      return {Effect::None, label + " cut-off " + std::to_string(light->cutoff_deg) + " deg"};
    case Command::AdjustExponent:
      if (!is_spot) return {Effect::None, label + " has no exponent (spot lights only)"};
      light->exponent = glm::clamp(snapped(light->exponent + c.axis.x * c.amount),
                                   ranges::kSpotExponent.edit_min, ranges::kSpotExponent.edit_max);
      return {Effect::None, label + " exponent " + std::to_string(light->exponent)};
    default:
      return {};
  }
}

bool editsScene(Command command) {
  switch (command) {
    case Command::SelectLight:
    case Command::CycleLight:
    case Command::ToggleHelp:
    case Command::TogglePanel:
    case Command::ToggleGizmos:
    case Command::SaveScene:
    case Command::Screenshot:
    case Command::WindowScreenshot:
    case Command::ReloadShaders:
    case Command::NextStep:
    case Command::PreviousStep:
    case Command::ToggleSplit:
    case Command::PickPoint:
    case Command::ClearPick:
    case Command::CycleMap:
    case Command::MapOff:
    case Command::ToggleSplitDifference:
    case Command::Undo:
    case Command::Redo:
    case Command::ScaleUi:
    case Command::OpenFile:
    case Command::ReloadFromDisk:
    case Command::Quit:
      return false;
    default:
      return true;
  }
}

CommandResult toggleTerm(bool& term, const char* name) {
  term = !term;
  return {Effect::None, std::string(name) + " term " + (term ? "on" : "off")};
}

CommandResult dispatch(const ViewerCommand& c, ViewerState& state) {
  Scene& scene = state.scene;
  const int count = int(scene.lights.size());
  switch (c.command) {
    case Command::SelectLight:
      if (c.index >= count) {
        return {Effect::None, "no light " + std::to_string(c.index + 1) + " (the scene has " +
                                  std::to_string(count) + ")"};
      }
      state.selected_light = c.index;
      return {Effect::None, lightLabel(state) + " selected"};
    case Command::CycleLight:
      if (count == 0) return {Effect::None, "the scene has no lights"};
      state.selected_light = ((state.selected_light + c.index) % count + count) % count;
      return {Effect::None, lightLabel(state) + " selected"};
    case Command::MoveLight:
    case Command::TiltLight:
    case Command::ToggleLight:
    case Command::AdjustAttenuation:
    case Command::AdjustCutoff:
    case Command::AdjustExponent:
      return editLight(c, state);
    case Command::ToggleAmbient:
      return toggleTerm(scene.terms.ambient, "ambient");
    case Command::ToggleDiffuse:
      return toggleTerm(scene.terms.diffuse, "diffuse");
    case Command::ToggleSpecular:
      return toggleTerm(scene.terms.specular, "specular");
    case Command::ToggleEmissive:
      return toggleTerm(scene.terms.emissive, "emissive");
    case Command::ToggleLightingModel:
      scene.lighting_model = scene.lighting_model == LightingModel::Corrected
                                 ? LightingModel::ReportExact
                                 : LightingModel::Corrected;
      return {Effect::None, std::string("lighting model: ") + toString(scene.lighting_model)};
    case Command::OrbitCamera:
      orbitCamera(scene.camera, c.axis.x * c.amount, c.axis.y * c.amount);
      return {};
    case Command::ZoomCamera:
      zoomCamera(scene.camera, c.axis.x * c.amount);
      return {};
    case Command::ResetCamera:
      scene.camera = state.home_camera;
      return {Effect::None, "camera reset"};
    case Command::ToggleHelp:
      state.show_help = !state.show_help;
      return {};
    case Command::TogglePanel:
      state.show_panel = !state.show_panel;
      return {};
    case Command::ToggleGizmos:
      state.show_gizmos = !state.show_gizmos;
      return {};
    case Command::SaveScene:
      return {Effect::SaveScene, ""};
    case Command::Screenshot:
      return {Effect::Screenshot, ""};
    case Command::WindowScreenshot:
      return {Effect::WindowScreenshot, ""};
    case Command::ReloadShaders:
      return {Effect::ReloadShaders, ""};
    case Command::NextStep:
      return {Effect::None, goToStep(state, state.step + 1)};
    case Command::PreviousStep:
      return {Effect::None, goToStep(state, state.step - 1)};
    case Command::ToggleSplitDifference:
      if (!state.split) {
        state.split = true;
        state.split_difference = true;
      } else {
        state.split_difference = !state.split_difference;
      }
      return {Effect::None,
              state.split_difference
                  ? "difference: |" + splitLeftLabel(state) + " - " + splitRightLabel(state) + "|"
                  : "split view: " + splitLeftLabel(state) + " | " + splitRightLabel(state)};
    case Command::ToggleSplit:
      state.split_difference = false;
      state.split = !state.split;
      state.split_divider = 0.5f;
      return {Effect::None,
              state.split ? "split view: " + splitLeftLabel(state) + " | " + splitRightLabel(state)
                          : "split view off"};
    case Command::PickPoint:
      return {Effect::PickUnderCursor, ""};
    case Command::CycleMap:
      return {Effect::None, cycleMap(state)};
    case Command::MapOff:
      state.map.reset();
      return {Effect::None, "false-colour map off"};
    case Command::ClearPick:
      return {Effect::ClearPick, "inspector off"};
    case Command::Undo:
      if (!state.history.undo(state.scene)) return {Effect::None, "nothing to undo"};
      state.unsaved_changes = true;
      return {Effect::None, "undone (" + std::to_string(state.history.undoSteps()) + " more)"};
    case Command::Redo:
      if (!state.history.redo(state.scene)) return {Effect::None, "nothing to redo"};
      state.unsaved_changes = true;
      return {Effect::None, "redone (" + std::to_string(state.history.redoSteps()) + " more)"};
    case Command::ReloadFromDisk:
      return {Effect::ReloadFromDisk, ""};
    case Command::OpenFile:
      state.show_open = !state.show_open;
      return {Effect::None, state.show_open ? "open: pick a file in the list" : ""};
    case Command::ScaleUi: {
      const float factor = c.index > 0 ? kUiScaleStep : 1.0f / kUiScaleStep;
      state.ui_scale = std::clamp(state.ui_scale * factor, kMinUiScale, kMaxUiScale);
      char text[48];
      std::snprintf(text, sizeof text, "UI scale %.2f", double(state.ui_scale));
      return {Effect::None, text};
    }
    case Command::Quit:
      if (state.unsaved_changes && !state.quit_asked) {
        state.quit_asked = true;
        return {Effect::None, "unsaved changes: Esc again quits without saving, Ctrl+S saves them"};
      }
      return {Effect::Quit, ""};
  }
  return {};
}

}  // namespace

const std::vector<KeyBinding>& keyBindings() {
  static const std::vector<KeyBinding> table = buildBindings();
  return table;
}

static std::vector<HelpRow> buildHelpRows() {
  std::vector<HelpRow> rows;
  for (const KeyBinding& b : keyBindings()) {
    if (!rows.empty() && rows.back().keys == b.keys) continue;
    std::string what = b.what;
    if (b.shift_step != 0.0f) {
      char step[64];
      std::snprintf(step, sizeof step, "; step %g, %g with Shift", double(b.step),
                    double(b.shift_step));
      what += step;
    }
    rows.push_back({b.keys, what});
  }
  return rows;
}

const std::vector<HelpRow>& keyHelpRows() {
  static const std::vector<HelpRow> rows = buildHelpRows();
  return rows;
}

const std::vector<HelpRow>& mouseHelpRows() {
  static const std::vector<HelpRow> rows = {
      {"left drag", "orbit the camera around its target"},
      {"right or middle drag", "pan (move camera and target together)"},
      {"wheel", "zoom towards / away from the target"},
      {"Ctrl + left click", "inspect the surface point clicked: the panel's Pixel section"},
      {"drag the split divider", "move it (within 8 px of it)"}};
  return rows;
}

std::optional<ViewerCommand> mapKey(const KeyEvent& event) {
  if (event.action == KeyAction::Release || event.key == Key::Unknown) return std::nullopt;
  const unsigned held = event.mods & (kModCtrl | kModAlt | kModShift);
  const KeyBinding* match = nullptr;
  // An exact match first (Shift+Tab), then one that ignores Shift (Shift+D is D with a bigger step;
  // Shift+H is still the help).
  for (const KeyBinding& b : keyBindings()) {
    if (b.key == event.key && b.mods == held) {
      match = &b;
      break;
    }
  }
  if (match == nullptr) {
    for (const KeyBinding& b : keyBindings()) {
      if (b.key == event.key && (b.mods & ~kModShift) == (held & ~kModShift)) {
        match = &b;
        break;
      }
    }
  }
  if (match == nullptr) return std::nullopt;
  if (event.action == KeyAction::Repeat && !match->repeats) return std::nullopt;
  ViewerCommand command;
  command.command = match->command;
  command.axis = match->axis;
  command.index = match->index;
  const bool shift_steps = match->shift_step != 0.0f && (held & kModShift) != 0;
  command.amount = shift_steps ? match->shift_step : match->step;
  return command;
}

CommandResult applyCommand(const ViewerCommand& command, ViewerState& state) {
  clampSelection(state);
  CommandResult result = dispatch(command, state);
  if (editsScene(command.command)) {
    keepValid(state.scene, state.home_camera);
    state.unsaved_changes = true;
  }
  return result;
}

CommandResult handleKey(const KeyEvent& event, ViewerState& state) {
  const std::optional<ViewerCommand> command = mapKey(event);
  if (!command) return {};
  return applyCommand(*command, state);
}

}  // namespace phong
