// The page's keys in the desktop's terms: KeyboardEvent.code ("KeyW", "ArrowLeft", "Digit1",
// "BracketLeft") to the viewer's Key, so that the web edition is driven by the desktop viewer's
// own bindings (viewer/key_bindings.h). A code is the key's place, not its letter: W is W on a
// Spanish keyboard too, as GLFW's key codes are on the desktop.
#pragma once

#include <string>

#include "platform/input_events.h"

namespace phong {

// Key::Unknown for a code the viewer does not bind.
Key keyFromDomCode(const std::string& code);

}  // namespace phong
