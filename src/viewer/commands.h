// The viewer's commands: what a key (or the close button) asks, applied to the ViewerState as pure
// functions. Each command says in one table whether it edits the scene. The keys that trigger
// them are viewer/key_bindings.h. No window, no GL: unit-tested in
// tests/viewer/viewer_input_test.cpp.
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "viewer/viewer_state.h"

namespace phong {

// The amounts of the keys' steps (key_bindings.cpp binds them; a move tells Shift by its amount).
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
  ToggleFullScreen,    // F11
  TogglePresentation,  // Shift+F11, view --present: full screen, the panel hidden
  ReloadShaders,
  NextStep,
  PreviousStep,
  ToggleSplit,
  PickPoint,
  ClearPick,
  CycleMap,
  MapOff,
  ToggleSplitDifference,
  ToggleGrid,
  ToggleCode,  // a lesson step's code beside the frame (N)
  CycleLightingModel,
  Undo,
  Redo,
  ScaleUi,
  OpenFile,
  ReloadFromDisk,
  Quit,
};

struct CommandInfo {
  Command command;
  const char* name;
  // True: the command changes the scene, which is then unsaved (the title's *) and one undo step.
  bool edits_scene;
};
const CommandInfo& commandInfo(Command command);

// A matched key: the binding's command with the amount that applies (Shift taken into account).
struct ViewerCommand {
  Command command = Command::Quit;
  glm::vec3 axis{0.0f};
  int index = 0;
  float amount = 0.0f;
};

// What the frame loop must do after a command; scene changes are already made.
enum class Effect {
  None,
  SaveScene,
  Screenshot,
  WindowScreenshot,
  FullScreen,  // to full screen or back: ViewerState::full_screen says which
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

}  // namespace phong
