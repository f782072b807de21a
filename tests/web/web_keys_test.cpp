// The web edition's keys (src/web/web_keys.h), natively: every key the desktop viewer binds can
// be pressed in the page, and the page's codes name the keys a keyboard has there.
#include <gtest/gtest.h>

#include "viewer/key_bindings.h"
#include "web/web_keys.h"

namespace phong {
namespace {

TEST(WebKeys, EveryKeyTheDesktopBindsCanBePressedInThePage) {
  for (const KeyBinding& binding : keyBindings()) {
    bool found = false;
    for (const auto& [code, key] : domKeyCodes()) found = found || key == binding.key;
    EXPECT_TRUE(found) << binding.keys << ": " << binding.what;
  }
}

TEST(WebKeys, CodesAreTheKeysPlaces) {
  EXPECT_EQ(keyFromDomCode("KeyW"), Key::W);
  EXPECT_EQ(keyFromDomCode("KeyZ"), Key::Z);
  EXPECT_EQ(keyFromDomCode("Digit1"), Key::Num1);
  EXPECT_EQ(keyFromDomCode("F5"), Key::F5);
  EXPECT_EQ(keyFromDomCode("F12"), Key::F12);
  EXPECT_EQ(keyFromDomCode("ArrowRight"), Key::Right);
  EXPECT_EQ(keyFromDomCode("BracketLeft"), Key::LeftBracket);
  EXPECT_EQ(keyFromDomCode("NumpadAdd"), Key::Equal);
  // A letter, not a place; a key the viewer has no name for.
  EXPECT_EQ(keyFromDomCode("w"), Key::Unknown);
  EXPECT_EQ(keyFromDomCode("F13"), Key::Unknown);
  EXPECT_EQ(keyFromDomCode("IntlBackslash"), Key::Unknown);
}

}  // namespace
}  // namespace phong
