// Undo and redo in the viewer, without a window: every settled edit is one step, Ctrl+Z gives
// back the exact scene (its JSON byte for byte), Ctrl+Y and Ctrl+Shift+Z redo, a drag in
// progress is not a step, a new edit drops the redo steps; Esc with unsaved changes asks first.
#include <gtest/gtest.h>

#include "scene/scene_json.h"
#include "viewer/key_bindings.h"

namespace phong {
namespace {

KeyEvent press(Key key, unsigned mods = 0) { return {key, KeyAction::Press, mods}; }

ViewerState twoLightState() {
  ViewerState state;
  Light a, b;
  a.position = {1, 2, 3};
  b.position = {-1, 0, 2};
  state.scene.lights = {a, b};
  state.history.reset(state.scene);
  markSaved(state);
  return state;
}

// A key, then the frame loop's settle, as the viewer does once per frame.
void keyThenFrame(ViewerState& state, Key key, unsigned mods = 0) {
  handleKey(press(key, mods), state);
  state.history.settle(state.scene, false);
}

TEST(SceneHistory, UndoGivesBackTheExactSceneAndRedoTheEdit) {
  ViewerState state = twoLightState();
  const std::string opened = sceneToJson(state.scene);
  keyThenFrame(state, Key::D);      // light 1 along +X
  keyThenFrame(state, Key::Space);  // light 1 off
  keyThenFrame(state, Key::M);      // the lighting model
  const std::string edited = sceneToJson(state.scene);
  ASSERT_NE(edited, opened);
  EXPECT_EQ(state.history.undoSteps(), 3u);
  for (int i = 0; i < 3; ++i) keyThenFrame(state, Key::Z, kModCtrl);
  EXPECT_EQ(sceneToJson(state.scene), opened);
  EXPECT_EQ(handleKey(press(Key::Z, kModCtrl), state).message, "nothing to undo");
  keyThenFrame(state, Key::Y, kModCtrl);
  keyThenFrame(state, Key::Z, kModCtrl | kModShift);
  keyThenFrame(state, Key::Y, kModCtrl);
  EXPECT_EQ(sceneToJson(state.scene), edited);
  EXPECT_EQ(handleKey(press(Key::Y, kModCtrl), state).message, "nothing to redo");
}

TEST(SceneHistory, ADragIsOneStepAndANewEditDropsRedo) {
  ViewerState state = twoLightState();
  const Scene opened = state.scene;
  // A drag: many frames of change while the mouse is down, one step when it ends.
  for (int frame = 0; frame < 10; ++frame) {
    state.scene.camera.position.x += 0.1f;
    state.history.settle(state.scene, true);
  }
  state.history.settle(state.scene, false);
  EXPECT_EQ(state.history.undoSteps(), 1u);
  keyThenFrame(state, Key::Z, kModCtrl);
  EXPECT_EQ(state.scene, opened);
  EXPECT_EQ(state.history.redoSteps(), 1u);
  keyThenFrame(state, Key::D);  // a new edit: the undone drag cannot come back
  EXPECT_EQ(state.history.redoSteps(), 0u);
  // An edit of this frame, not settled yet, is what Ctrl+Z undoes first.
  handleKey(press(Key::D), state);
  handleKey(press(Key::Z, kModCtrl), state);
  EXPECT_NEAR(state.scene.lights[0].position.x, opened.lights[0].position.x + kMoveStep, 1e-6f);
}

TEST(SceneHistory, EscWithUnsavedChangesAsksFirst) {
  ViewerState state = twoLightState();
  EXPECT_EQ(handleKey(press(Key::Escape), state).effect, Effect::Quit);  // nothing to lose
  keyThenFrame(state, Key::D);
  const CommandResult first = handleKey(press(Key::Escape), state);
  EXPECT_EQ(first.effect, Effect::None);
  EXPECT_NE(first.message.find("Esc again quits without saving"), std::string::npos);
  EXPECT_EQ(handleKey(press(Key::Escape), state).effect, Effect::Quit);
}

// Undoing every edit is the scene as its file holds it: the title's * goes, Esc quits at once.
TEST(SceneHistory, UndoingBackToTheSavedSceneLeavesNothingUnsaved) {
  ViewerState state = twoLightState();
  keyThenFrame(state, Key::D);
  keyThenFrame(state, Key::D);
  EXPECT_TRUE(state.unsaved_changes);
  EXPECT_EQ(handleKey(press(Key::Escape), state).effect, Effect::None);  // it asks
  keyThenFrame(state, Key::Z, kModCtrl);
  EXPECT_TRUE(state.unsaved_changes);  // one edit is left
  keyThenFrame(state, Key::Z, kModCtrl);
  EXPECT_FALSE(state.unsaved_changes);
  EXPECT_EQ(handleKey(press(Key::Escape), state).effect, Effect::Quit);
  ViewerState again = twoLightState();
  keyThenFrame(again, Key::D);
  keyThenFrame(again, Key::Z, kModCtrl);
  keyThenFrame(again, Key::Y, kModCtrl);  // redone: the edit is back, and unsaved
  EXPECT_TRUE(again.unsaved_changes);
}

}  // namespace
}  // namespace phong
