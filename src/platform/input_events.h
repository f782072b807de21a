// Input events as plain data, independent of the window library: the GLFW window translates its
// callbacks into these, and the viewer's input mapping (pure code, unit-tested without a window)
// consumes them.
#pragma once

#include <string>
#include <variant>
#include <vector>

namespace phong {

// The keys the viewer can bind; every other key arrives as Unknown.
enum class Key {
  Unknown,
  A,
  B,
  C,
  D,
  E,
  F,
  G,
  H,
  I,
  J,
  K,
  L,
  M,
  N,
  O,
  P,
  Q,
  R,
  S,
  T,
  U,
  V,
  W,
  X,
  Y,
  Z,
  Num0,
  Num1,
  Num2,
  Num3,
  Num4,
  Num5,
  Num6,
  Num7,
  Num8,
  Num9,
  F1,
  F2,
  F3,
  F4,
  F5,
  F6,
  F7,
  F8,
  F9,
  F10,
  F11,
  F12,
  Escape,
  Tab,
  Space,
  Enter,
  Backspace,
  Insert,
  Delete,
  Left,
  Right,
  Up,
  Down,
  PageUp,
  PageDown,
  Home,
  End,
  Minus,
  Equal,
  LeftBracket,
  RightBracket,
  Comma,
  Period,
  Slash,
  Semicolon,
  Apostrophe,
};

// Modifier bits of an event (the keys held when it happened).
enum Modifier : unsigned { kModShift = 1u, kModCtrl = 2u, kModAlt = 4u, kModSuper = 8u };

// Repeat: the key is held and the system's key repeat fired again.
enum class KeyAction { Press, Repeat, Release };

struct KeyEvent {
  Key key = Key::Unknown;
  KeyAction action = KeyAction::Press;
  unsigned mods = 0;
};

enum class MouseButton { Left, Right, Middle, Other };

struct MouseButtonEvent {
  MouseButton button = MouseButton::Left;
  bool pressed = true;
  unsigned mods = 0;
};

// Cursor position in window coordinates (screen pixels, not framebuffer pixels), y down.
struct CursorEvent {
  double x = 0.0, y = 0.0;
};

// Wheel or touchpad scroll; y > 0 is away from the user.
struct ScrollEvent {
  double dx = 0.0, dy = 0.0;
};

// Files dropped onto the window, as the system names them.
struct DropEvent {
  std::vector<std::string> paths;
};

using InputEvent = std::variant<KeyEvent, MouseButtonEvent, CursorEvent, ScrollEvent, DropEvent>;

// "A", "F12", "Esc", "[": what the help overlay and messages print.
const char* keyName(Key key);

}  // namespace phong
