#include "platform/input_events.h"

namespace phong {

const char* keyName(Key key) {
  static const char* const kLetters[] = {"A", "B", "C", "D", "E", "F", "G", "H", "I",
                                         "J", "K", "L", "M", "N", "O", "P", "Q", "R",
                                         "S", "T", "U", "V", "W", "X", "Y", "Z"};
  static const char* const kDigits[] = {"0", "1", "2", "3", "4", "5", "6", "7", "8", "9"};
  static const char* const kFunction[] = {"F1", "F2", "F3", "F4",  "F5",  "F6",
                                          "F7", "F8", "F9", "F10", "F11", "F12"};
  const int k = static_cast<int>(key);
  if (key >= Key::A && key <= Key::Z) return kLetters[k - static_cast<int>(Key::A)];
  if (key >= Key::Num0 && key <= Key::Num9) return kDigits[k - static_cast<int>(Key::Num0)];
  if (key >= Key::F1 && key <= Key::F12) return kFunction[k - static_cast<int>(Key::F1)];
  switch (key) {
    case Key::Escape:
      return "Esc";
    case Key::Tab:
      return "Tab";
    case Key::Space:
      return "Space";
    case Key::Enter:
      return "Enter";
    case Key::Backspace:
      return "Backspace";
    case Key::Insert:
      return "Insert";
    case Key::Delete:
      return "Delete";
    case Key::Left:
      return "Left";
    case Key::Right:
      return "Right";
    case Key::Up:
      return "Up";
    case Key::Down:
      return "Down";
    case Key::PageUp:
      return "PageUp";
    case Key::PageDown:
      return "PageDown";
    case Key::Home:
      return "Home";
    case Key::End:
      return "End";
    case Key::Minus:
      return "-";
    case Key::Equal:
      return "=";
    case Key::LeftBracket:
      return "[";
    case Key::RightBracket:
      return "]";
    case Key::Comma:
      return ",";
    case Key::Period:
      return ".";
    case Key::Slash:
      return "/";
    case Key::Semicolon:
      return ";";
    case Key::Apostrophe:
      return "'";
    default:
      return "?";
  }
}

}  // namespace phong
