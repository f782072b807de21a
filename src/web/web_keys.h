// The page's keys in the desktop's terms: KeyboardEvent.code ("KeyW", "ArrowLeft", "Digit1",
// "BracketLeft") to the viewer's Key, so that the web edition is driven by the desktop viewer's
// own bindings (viewer/key_bindings.h). A code is the key's place, not its letter: W is W on a
// Spanish keyboard too, as GLFW's key codes are on the desktop.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "platform/input_events.h"

namespace phong {

// Every code the page passes on, with its key: one table (tests/web/web_keys_test.cpp checks
// that every key the desktop binds is in it).
const std::vector<std::pair<std::string, Key>>& domKeyCodes();

// Key::Unknown for a code the table does not hold.
Key keyFromDomCode(const std::string& code);

}  // namespace phong
