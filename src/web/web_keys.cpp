#include "web/web_keys.h"

#include <map>

namespace phong {

Key keyFromDomCode(const std::string& code) {
  // "KeyA".."KeyZ" and "Digit0".."Digit9" follow the enum's order.
  if (code.size() == 4 && code.rfind("Key", 0) == 0 && code[3] >= 'A' && code[3] <= 'Z') {
    return Key(int(Key::A) + (code[3] - 'A'));
  }
  if (code.size() == 6 && code.rfind("Digit", 0) == 0 && code[5] >= '0' && code[5] <= '9') {
    return Key(int(Key::Num0) + (code[5] - '0'));
  }
  if (code.size() >= 2 && code[0] == 'F' &&
      code.find_first_not_of("0123456789", 1) == std::string::npos) {
    const int number = std::stoi(code.substr(1));
    if (number >= 1 && number <= 12) return Key(int(Key::F1) + number - 1);
  }
  static const std::map<std::string, Key> kNamed = {
      {"Escape", Key::Escape},
      {"Tab", Key::Tab},
      {"Space", Key::Space},
      {"Enter", Key::Enter},
      {"NumpadEnter", Key::Enter},
      {"Backspace", Key::Backspace},
      {"Insert", Key::Insert},
      {"Delete", Key::Delete},
      {"ArrowLeft", Key::Left},
      {"ArrowRight", Key::Right},
      {"ArrowUp", Key::Up},
      {"ArrowDown", Key::Down},
      {"PageUp", Key::PageUp},
      {"PageDown", Key::PageDown},
      {"Home", Key::Home},
      {"End", Key::End},
      {"Minus", Key::Minus},
      {"NumpadSubtract", Key::Minus},
      {"Equal", Key::Equal},
      {"NumpadAdd", Key::Equal},
      {"BracketLeft", Key::LeftBracket},
      {"BracketRight", Key::RightBracket},
      {"Comma", Key::Comma},
      {"Period", Key::Period},
      {"Slash", Key::Slash},
      {"Semicolon", Key::Semicolon},
      {"Quote", Key::Apostrophe},
  };
  const auto found = kNamed.find(code);
  return found == kNamed.end() ? Key::Unknown : found->second;
}

}  // namespace phong
