// The viewer's keyboard: one table of bindings (the help overlay and docs/viewer.md list it, the
// mapper matches against it), each a key to a command (viewer/commands.h). No window, no GL:
// unit-tested in tests/viewer/viewer_input_test.cpp.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "platform/input_events.h"
#include "viewer/commands.h"

namespace phong {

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

// The binding an event triggers, if any: Release never does, Repeat only for repeating keys.
std::optional<ViewerCommand> mapKey(const KeyEvent& event);

// mapKey then applyCommand; an unbound key does nothing.
CommandResult handleKey(const KeyEvent& event, ViewerState& state);

}  // namespace phong
