// The viewer's keyboard: one table of bindings (the help overlay and docs/viewer.md list it, the
// mapper matches against it) and pure functions from key events to scene changes. No window, no
// GL: unit-tested in tests/viewer_input_test.cpp.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "platform/input_events.h"
#include "viewer/viewer_state.h"

namespace phong {

constexpr float kMoveStep = 0.25f;  // world units per press or repeat
constexpr float kMoveShiftStep = 1.0f;
constexpr float kTiltStepDeg = 5.0f;  // Alt + move keys, and move keys on a directional light
constexpr float kTiltShiftStepDeg = 15.0f;
constexpr float kUiScaleStep = 1.25f;  // Ctrl + / Ctrl -: a quarter bigger or smaller
constexpr float kMinUiScale = 0.5f, kMaxUiScale = 4.0f;

enum class Command {
  SelectLight,
  CycleLight,
  MoveLight,
  TiltLight,
  ToggleLight,
  ToggleAmbient,
  ToggleDiffuse,
  ToggleSpecular,
  ToggleEmissive,
  AdjustAttenuation,
  AdjustCutoff,
  AdjustExponent,
  ToggleLightingModel,
  OrbitCamera,
  ZoomCamera,
  ResetCamera,
  ToggleHelp,
  TogglePanel,
  ToggleGizmos,
  SaveScene,
  Screenshot,
  WindowScreenshot,
  ReloadShaders,
  NextStep,
  PreviousStep,
  ToggleSplit,
  PickPoint,
  ClearPick,
  CycleMap,
  MapOff,
  ToggleSplitDifference,
  Undo,
  Redo,
  ScaleUi,
  OpenFile,
  ReloadFromDisk,
  Quit,
};

struct KeyBinding {
  Key key = Key::Unknown;
  unsigned mods = 0;  // Ctrl / Alt / Shift that must be held; others must not (Shift: see
                      // shift_step)
  Command command = Command::Quit;
  glm::vec3 axis{0.0f};     // Move/Tilt: world axis; Orbit: (yaw, pitch) signs; Adjust: x = sign,
                            // AdjustAttenuation: y = which constant (0, 1, 2)
  int index = 0;            // SelectLight: the light; CycleLight: +1 or -1
  float step = 0.0f;        // the amount of one press (units, degrees, ...)
  float shift_step = 0.0f;  // with Shift held; 0: Shift is not a step modifier for this key
  bool repeats = false;     // acts on key-repeat events too (moves, steps), not only on presses
  const char* keys = "";    // help label: entries of one row share it
  const char* what = "";
};

// Every binding, in the order the help lists them.
const std::vector<KeyBinding>& keyBindings();

// One row of the help: a label ("A / D") and what it does; consecutive bindings with the same
// label make one row.
struct HelpRow {
  std::string keys;
  std::string what;
};
const std::vector<HelpRow>& keyHelpRows();
const std::vector<HelpRow>& mouseHelpRows();

// A matched key: the binding's command with the amount that applies (Shift taken into account).
struct ViewerCommand {
  Command command = Command::Quit;
  glm::vec3 axis{0.0f};
  int index = 0;
  float amount = 0.0f;
};

// The binding an event triggers, if any: Release never does, Repeat only for repeating keys.
std::optional<ViewerCommand> mapKey(const KeyEvent& event);

// What the frame loop must do after a command; scene changes are already made.
enum class Effect {
  None,
  SaveScene,
  Screenshot,
  WindowScreenshot,
  ReloadShaders,
  PickUnderCursor,  // the inspector: the surface point under the mouse
  ClearPick,
  ReloadFromDisk,  // the opened scene, model or lesson read again
  Quit
};

struct CommandResult {
  Effect effect = Effect::None;
  std::string message;  // for the status line, e.g. "light 2 is a directional light: no cut-off"
};

// Applies a command to the state: the pure half of the keyboard.
CommandResult applyCommand(const ViewerCommand& command, ViewerState& state);

// mapKey then applyCommand; an unbound key does nothing.
CommandResult handleKey(const KeyEvent& event, ViewerState& state);

}  // namespace phong
