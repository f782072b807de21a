#include "web/web_keys.h"

#include <map>

namespace phong {

const std::vector<std::pair<std::string, Key>>& domKeyCodes() {
  static const std::vector<std::pair<std::string, Key>> codes = [] {
    std::vector<std::pair<std::string, Key>> table;
    // "KeyA".."KeyZ", "Digit0".."Digit9" and "F1".."F12" follow the enum's order.
    for (int i = 0; i < 26; ++i) {
      table.emplace_back(std::string("Key") + char('A' + i), Key(int(Key::A) + i));
    }
    for (int i = 0; i < 10; ++i) {
      table.emplace_back("Digit" + std::to_string(i), Key(int(Key::Num0) + i));
    }
    for (int i = 0; i < 12; ++i) {
      table.emplace_back("F" + std::to_string(i + 1), Key(int(Key::F1) + i));
    }
    const std::pair<const char*, Key> named[] = {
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
    for (const auto& [code, key] : named) table.emplace_back(code, key);
    return table;
  }();
  return codes;
}

Key keyFromDomCode(const std::string& code) {
  static const std::map<std::string, Key> by_code(domKeyCodes().begin(), domKeyCodes().end());
  const auto found = by_code.find(code);
  return found == by_code.end() ? Key::Unknown : found->second;
}

}  // namespace phong
