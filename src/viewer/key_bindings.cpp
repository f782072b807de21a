#include "viewer/key_bindings.h"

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

// Selecting a light, moving and tilting it, its parameters in steps.
void addLightKeys(std::vector<KeyBinding>& t) {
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
}

// The terms on and off, and the lighting model (its table: scene/lighting_model.h).
void addShadingKeys(std::vector<KeyBinding>& t) {
  t.push_back(bind(Key::Z, Command::ToggleAmbient, "Z", "ambient term (Ia Ka) on / off"));
  t.push_back(bind(Key::X, Command::ToggleDiffuse, "X", "diffuse terms of all lights on / off"));
  t.push_back(bind(Key::C, Command::ToggleSpecular, "C", "specular terms of all lights on / off"));
  t.push_back(bind(Key::V, Command::ToggleEmissive, "V", "emissive term (Ke) on / off"));
  static const std::string ladder =
      std::string("up the ladder of lighting models: ") + lightingLadderText();
  t.push_back(
      withMods(bind(Key::M, Command::CycleLightingModel, "Shift+M", ladder.c_str()), kModShift));
  // The code axis (scene/lighting_model.h), on the phong rung: "corrected / report-exact (...)".
  static const std::string codes = [] {
    std::string names, helps;
    for (const LightingCode& code : kLightingCodes) {
      names += (names.empty() ? "" : " / ") + std::string(code.name);
      if (*code.help != 0) helps += (helps.empty() ? "" : "; ") + std::string(code.help);
    }
    return "lighting model: " + names + " (" + helps + ")";
  }();
  t.push_back(bind(Key::M, Command::ToggleLightingModel, "M", codes.c_str()));
}

// The camera: orbit, zoom, reset.
void addCameraKeys(std::vector<KeyBinding>& t) {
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
}

// What is shown (panel, help, gizmos, grid, code, split, maps, the inspector), the files, undo, the
// lesson's steps, quit.
void addViewKeys(std::vector<KeyBinding>& t) {
  t.push_back(bind(Key::H, Command::ToggleHelp, "H / F1", "show / hide this help"));
  t.push_back(bind(Key::F1, Command::ToggleHelp, "H / F1", "show / hide this help"));
  t.push_back(bind(Key::P, Command::TogglePanel, "P", "show / hide the panel"));
  t.push_back(bind(Key::G, Command::ToggleGizmos, "G", "show / hide the light gizmos"));
  t.push_back(withMods(bind(Key::G, Command::ToggleGrid, "Shift+G",
                            "the grid of variants (a lesson step's, or view --variant) off / on"),
                       kModShift));
  t.push_back(bind(
      Key::N, Command::ToggleCode, "N",
      "a lesson step's code beside its frame, above the caption (the step's \"code\") off / on"));
  t.push_back(
      withMods(bind(Key::S, Command::SaveScene, "Ctrl+S",
                    "save the scene (to --save-to, default NAME.saved.json beside the opened file; "
                    "with no scene named, default.saved.json in the current folder)"),
               kModCtrl));
  t.push_back(bind(Key::F12, Command::Screenshot, "F12",
                   "screenshot of the 3-D view alone (to --screenshot-to)"));
  t.push_back(withMods(bind(Key::F12, Command::WindowScreenshot, "Ctrl+F12",
                            "screenshot of the whole window, panel and gizmos included"),
                       kModCtrl));
  t.push_back(bind(Key::F11, Command::ToggleFullScreen, "F11", "full screen / back to the window"));
  t.push_back(withMods(bind(Key::F11, Command::TogglePresentation, "Shift+F11",
                            "presentation: full screen with the panel hidden (view --present) / "
                            "back, the panel as it was"),
                       kModShift));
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
}

std::vector<KeyBinding> buildBindings() {
  // One table, in the order the help lists it.
  std::vector<KeyBinding> t;
  addLightKeys(t);
  addShadingKeys(t);
  addCameraKeys(t);
  addViewKeys(t);
  return t;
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

CommandResult handleKey(const KeyEvent& event, ViewerState& state) {
  const std::optional<ViewerCommand> command = mapKey(event);
  if (!command) return {};
  return applyCommand(*command, state);
}

}  // namespace phong
