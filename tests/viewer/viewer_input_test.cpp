// The viewer's keyboard without a window: key events → scene changes, through the same table the
// help overlay and docs/viewer.md list. A broken binding fails here before any X server runs.
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "scene/scene_json.h"
#include "viewer/key_bindings.h"
#include "viewer/scene_edit.h"
#include "viewer/viewer_state.h"

namespace phong {
namespace {

ViewerState testState() {
  ViewerState state;
  Scene& scene = state.scene;
  scene.mesh = "cube.gltf";
  scene.mesh_path = "/models/cube.gltf";
  scene.camera.position = {0, 1.5f, 6};
  Light point;
  point.name = "point";
  point.position = {1.5f, -2.0f, 0.5f};
  point.attenuation = {1.0f, 0.3f, 0.0f};
  Light directional;
  directional.type = LightType::Directional;
  directional.direction = {0, 0, -1};
  Light spot;
  spot.type = LightType::Spot;
  spot.position = {0, 5, 2};
  spot.direction = {0, -1, 0};
  spot.cutoff_deg = 15.0f;
  spot.exponent = 0.5f;
  scene.lights = {point, directional, spot};
  state.home_camera = scene.camera;
  return state;
}

KeyEvent press(Key key, unsigned mods = 0) { return {key, KeyAction::Press, mods}; }
KeyEvent repeat(Key key, unsigned mods = 0) { return {key, KeyAction::Repeat, mods}; }

struct MoveCase {
  Key key;
  glm::vec3 axis;
};
const MoveCase kMoves[] = {{Key::A, {-1, 0, 0}}, {Key::D, {1, 0, 0}},  {Key::Q, {0, -1, 0}},
                           {Key::E, {0, 1, 0}},  {Key::W, {0, 0, -1}}, {Key::S, {0, 0, 1}}};

TEST(ViewerKeys, EachMoveKeyPressAndRepeatMovesExactlyAStep) {
  for (const MoveCase& move : kMoves) {
    for (bool shift : {false, true}) {
      ViewerState state = testState();
      const glm::vec3 start = state.scene.lights[0].position;
      const unsigned mods = shift ? kModShift : 0u;
      handleKey(press(move.key, mods), state);
      handleKey(repeat(move.key, mods), state);
      handleKey(repeat(move.key, mods), state);
      handleKey({move.key, KeyAction::Release, mods}, state);  // a release moves nothing
      const float step = shift ? 1.0f : 0.25f;
      EXPECT_EQ(state.scene.lights[0].position, start + 3.0f * step * move.axis)
          << keyName(move.key) << (shift ? " with Shift" : "");
      EXPECT_EQ(state.scene.lights[2].position, testState().scene.lights[2].position);
      EXPECT_TRUE(state.unsaved_changes);
    }
  }
}

TEST(ViewerKeys, MovesApplyToTheSelectedLightOnly) {
  ViewerState state = testState();
  handleKey(press(Key::Num3), state);
  EXPECT_EQ(state.selected_light, 2);
  handleKey(press(Key::D), state);
  EXPECT_EQ(state.scene.lights[2].position, glm::vec3(0.25f, 5, 2));
  EXPECT_EQ(state.scene.lights[2].direction, glm::vec3(0, -1, 0));  // the axis stays
  EXPECT_EQ(state.scene.lights[0].position, testState().scene.lights[0].position);
}

TEST(ViewerKeys, NumberKeysSelectExistingLightsOnly) {
  ViewerState state = testState();
  handleKey(press(Key::Num2), state);
  EXPECT_EQ(state.selected_light, 1);
  const CommandResult result = handleKey(press(Key::Num9), state);
  EXPECT_EQ(state.selected_light, 1);
  EXPECT_NE(result.message.find("no light 9"), std::string::npos) << result.message;
  handleKey(repeat(Key::Num1), state);  // selection is not a repeating key
  EXPECT_EQ(state.selected_light, 1);
}

TEST(ViewerKeys, TabCyclesAndWrapsShiftTabGoesBack) {
  ViewerState state = testState();
  handleKey(press(Key::Tab), state);
  handleKey(press(Key::Tab), state);
  EXPECT_EQ(state.selected_light, 2);
  handleKey(press(Key::Tab), state);
  EXPECT_EQ(state.selected_light, 0);
  handleKey(press(Key::Tab, kModShift), state);
  EXPECT_EQ(state.selected_light, 2);
}

TEST(ViewerKeys, CtrlSSavesAndDoesNotMove) {
  ViewerState state = testState();
  const CommandResult result = handleKey(press(Key::S, kModCtrl), state);
  EXPECT_EQ(result.effect, Effect::SaveScene);
  EXPECT_EQ(state.scene.lights[0].position, testState().scene.lights[0].position);
  EXPECT_EQ(handleKey(press(Key::D, kModCtrl), state).effect, Effect::None);
  EXPECT_EQ(state.scene.lights[0].position, testState().scene.lights[0].position);
}

TEST(ViewerKeys, EffectKeys) {
  ViewerState state = testState();
  EXPECT_EQ(handleKey(press(Key::F12), state).effect, Effect::Screenshot);
  EXPECT_EQ(handleKey(press(Key::F12, kModCtrl), state).effect, Effect::WindowScreenshot);
  // F11 full screen and back, as lecturers expect; Shift+F11 the presentation (the panel hidden,
  // and as it was after).
  ASSERT_TRUE(state.show_panel);
  EXPECT_EQ(handleKey(press(Key::F11), state).effect, Effect::FullScreen);
  EXPECT_TRUE(state.full_screen);
  EXPECT_TRUE(state.show_panel);
  EXPECT_EQ(handleKey(press(Key::F11), state).effect, Effect::FullScreen);
  EXPECT_FALSE(state.full_screen);
  EXPECT_EQ(handleKey(press(Key::F11, kModShift), state).effect, Effect::FullScreen);
  EXPECT_TRUE(state.full_screen && state.presenting && !state.show_panel);
  EXPECT_EQ(handleKey(press(Key::F11), state).effect, Effect::FullScreen);  // F11 ends it too
  EXPECT_TRUE(!state.full_screen && !state.presenting && state.show_panel);
  EXPECT_EQ(handleKey(press(Key::F5), state).effect, Effect::ReloadShaders);
  EXPECT_EQ(handleKey(press(Key::Escape), state).effect, Effect::Quit);
  EXPECT_EQ(handleKey(repeat(Key::F12), state).effect, Effect::None);  // one shot per press
  EXPECT_EQ(handleKey(press(Key::Unknown), state).effect, Effect::None);
}

TEST(ViewerKeys, DirectionalLightTurnsInsteadOfMoving) {
  ViewerState state = testState();
  state.selected_light = 1;
  handleKey(press(Key::D), state);
  const glm::vec3 d = state.scene.lights[1].direction;
  EXPECT_NEAR(glm::length(d), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::degrees(std::acos(glm::dot(d, glm::vec3(0, 0, -1)))), kTiltStepDeg, 1e-3f);
  EXPECT_GT(d.x, 0.0f);  // towards +X
  handleKey(press(Key::A, kModShift), state);
  EXPECT_NEAR(glm::degrees(std::acos(glm::dot(state.scene.lights[1].direction, d))),
              kTiltShiftStepDeg, 1e-3f);
}

TEST(ViewerKeys, AltTurnsTheSpotAxisAndLeavesItsPosition) {
  ViewerState state = testState();
  state.selected_light = 2;
  handleKey(press(Key::S, kModAlt), state);  // towards +Z
  const Light& spot = state.scene.lights[2];
  EXPECT_EQ(spot.position, glm::vec3(0, 5, 2));
  EXPECT_GT(spot.direction.z, 0.0f);
  EXPECT_NEAR(
      glm::degrees(std::acos(glm::dot(glm::normalize(spot.direction), glm::vec3(0, -1, 0)))),
      kTiltStepDeg, 1e-3f);
  // A point light has no direction to turn.
  state.selected_light = 0;
  handleKey(press(Key::S, kModAlt), state);
  EXPECT_EQ(state.scene.lights[0].position, testState().scene.lights[0].position);
}

TEST(ViewerKeys, TiltLandsOnTheAxisAndEscapesTheOppositeOne) {
  const glm::vec3 near_x = glm::normalize(glm::vec3(1, 0.02f, 0));
  const glm::vec3 landed = tiltToward(near_x, {1, 0, 0}, 5.0f);
  EXPECT_EQ(landed.y, 0.0f);  // on the axis, not 3 degrees past it
  EXPECT_EQ(landed.z, 0.0f);
  EXPECT_NEAR(landed.x, 1.0f, 1e-6f);
  const glm::vec3 turned = tiltToward({-1, 0, 0}, {1, 0, 0}, 5.0f);
  EXPECT_NEAR(glm::degrees(std::acos(glm::dot(turned, glm::vec3(-1, 0, 0)))), 5.0f, 1e-3f);
  EXPECT_NEAR(glm::length(tiltToward({0, 0, -3}, {0, 1, 0}, 30.0f)), 3.0f, 1e-5f);
}

TEST(ViewerKeys, SpaceTogglesTheSelectedLightOncePerPress) {
  ViewerState state = testState();
  handleKey(press(Key::Space), state);
  EXPECT_FALSE(state.scene.lights[0].enabled);
  handleKey(repeat(Key::Space), state);
  EXPECT_FALSE(state.scene.lights[0].enabled);
  handleKey(press(Key::Space), state);
  EXPECT_TRUE(state.scene.lights[0].enabled);
}

TEST(ViewerKeys, TermAndModelToggles) {
  ViewerState state = testState();
  handleKey(press(Key::Z), state);
  handleKey(press(Key::X), state);
  handleKey(press(Key::C), state);
  handleKey(press(Key::V), state);
  const Terms& terms = state.scene.terms;
  EXPECT_FALSE(terms.ambient || terms.diffuse || terms.specular || terms.emissive);
  handleKey(press(Key::M), state);
  EXPECT_EQ(state.scene.lighting_model, (LightingModel{Rung::Phong, Code::Report}));
  handleKey(press(Key::M), state);
  EXPECT_EQ(state.scene.lighting_model, (LightingModel{Rung::Phong, Code::Corrected}));
  // M is the code axis, which the phong rung alone has: from another rung, the report's code.
  state.scene.lighting_model = {Rung::BlinnPhong};
  handleKey(press(Key::M), state);
  EXPECT_EQ(state.scene.lighting_model, (LightingModel{Rung::Phong, Code::Report}));
}

// Shift+M climbs the table's ladder, the rungs then the report's code, and starts again.
TEST(ViewerKeys, ShiftMClimbsTheLadder) {
  ViewerState state = testState();
  state.scene.lighting_model = {Rung::Flat};
  std::string seen = toString(state.scene.lighting_model);
  for (int i = 0; i < 5; ++i) {
    handleKey(press(Key::M, kModShift), state);
    seen += std::string(" ") + toString(state.scene.lighting_model);
    EXPECT_NO_THROW(validateScene(state.scene, "edited"));
  }
  EXPECT_EQ(seen, "flat gouraud corrected blinn-phong report-exact flat");
}

// The split sets the other code beside a phong-rung model, the phong rung beside another rung,
// and labels each side by what differs.
TEST(ViewerKeys, TheSplitFlipsTheCodeOnThePhongRungElseShowsPhong) {
  ViewerState state = testState();
  const auto split = [&](LightingModel model) {
    state.scene.lighting_model = model;
    const Scene right = splitRightScene(state);
    return splitLeftLabel(state) + " | " + splitRightLabel(state) + " = " +
           toString(right.lighting_model);
  };
  EXPECT_EQ(split({Rung::Phong, Code::Corrected}), "corrected | report-exact = report-exact");
  EXPECT_EQ(split({Rung::Phong, Code::Report}), "report-exact | corrected = corrected");
  EXPECT_EQ(split({Rung::BlinnPhong}), "blinn-phong | phong = corrected");
  EXPECT_EQ(split({Rung::Gouraud}), "gouraud | phong = corrected");
}

TEST(ViewerKeys, AttenuationStepsAndStaysValid) {
  ViewerState state = testState();
  handleKey(press(Key::U), state);
  EXPECT_FLOAT_EQ(state.scene.lights[0].attenuation.x, 1.1f);
  handleKey(press(Key::I, kModShift), state);
  EXPECT_FLOAT_EQ(state.scene.lights[0].attenuation.y, 0.55f);
  handleKey(press(Key::O), state);
  EXPECT_FLOAT_EQ(state.scene.lights[0].attenuation.z, 0.01f);
  for (int i = 0; i < 40; ++i) {
    for (Key key : {Key::J, Key::K, Key::L}) handleKey(repeat(key, kModShift), state);
  }
  const glm::vec3 c = state.scene.lights[0].attenuation;
  EXPECT_GT(c.x, 0.0f);
  EXPECT_EQ(c.y, 0.0f);
  EXPECT_EQ(c.z, 0.0f);
  EXPECT_NO_THROW(validateScene(state.scene, "edited"));
}

TEST(ViewerKeys, CutoffAndExponentOnlyForSpotsAndClamped) {
  ViewerState state = testState();
  const CommandResult refused = handleKey(press(Key::RightBracket), state);  // a point light
  EXPECT_NE(refused.message.find("spot"), std::string::npos);
  state.selected_light = 2;
  handleKey(press(Key::RightBracket), state);
  EXPECT_FLOAT_EQ(state.scene.lights[2].cutoff_deg, 16.0f);
  for (int i = 0; i < 30; ++i) handleKey(repeat(Key::RightBracket, kModShift), state);
  EXPECT_EQ(state.scene.lights[2].cutoff_deg, 90.0f);
  for (int i = 0; i < 100; ++i) handleKey(repeat(Key::LeftBracket, kModShift), state);
  EXPECT_GT(state.scene.lights[2].cutoff_deg, 0.0f);
  handleKey(press(Key::Period), state);
  EXPECT_FLOAT_EQ(state.scene.lights[2].exponent, 0.6f);
  for (int i = 0; i < 10; ++i) handleKey(repeat(Key::Comma, kModShift), state);
  EXPECT_EQ(state.scene.lights[2].exponent, 0.0f);
  EXPECT_NO_THROW(validateScene(state.scene, "edited"));
}

TEST(ViewerKeys, CameraKeysOrbitZoomAndReset) {
  ViewerState state = testState();
  const float distance = glm::length(state.scene.camera.position - state.scene.camera.target);
  handleKey(press(Key::Right), state);
  handleKey(repeat(Key::Up, kModShift), state);
  EXPECT_NEAR(glm::length(state.scene.camera.position - state.scene.camera.target), distance,
              1e-4f);
  EXPECT_NE(state.scene.camera.position, state.home_camera.position);
  handleKey(press(Key::Equal), state);
  EXPECT_LT(glm::length(state.scene.camera.position - state.scene.camera.target), distance);
  handleKey(press(Key::R), state);
  EXPECT_EQ(state.scene.camera.position, state.home_camera.position);
}

TEST(ViewerKeys, ViewToggles) {
  ViewerState state = testState();
  handleKey(press(Key::H), state);
  EXPECT_TRUE(state.show_help);
  handleKey(press(Key::F1), state);
  EXPECT_FALSE(state.show_help);
  handleKey(press(Key::H, kModShift), state);  // Shift does not change what H means
  EXPECT_TRUE(state.show_help);
  handleKey(press(Key::P), state);
  EXPECT_FALSE(state.show_panel);
  handleKey(press(Key::G), state);
  EXPECT_FALSE(state.show_gizmos);
  EXPECT_FALSE(state.unsaved_changes);  // none of these is a scene edit
}

TEST(ViewerKeys, NoLightsNothingBreaks) {
  ViewerState state = testState();
  state.scene.lights.clear();
  for (const KeyBinding& binding : keyBindings()) {
    handleKey(press(binding.key, binding.mods), state);
  }
  EXPECT_EQ(state.selected_light, -1);
}

// Every binding, pressed and repeated many times in turn with and without Shift, on every light
// type: the scene stays one that validateScene (and so saveScene → loadScene) accepts.
TEST(ViewerKeys, EveryBindingKeepsTheSceneValid) {
  ViewerState state = testState();
  for (int round = 0; round < 30; ++round) {
    state.selected_light = round % 3;
    for (const KeyBinding& binding : keyBindings()) {
      if (binding.command == Command::ResetCamera) continue;
      for (unsigned shift : {0u, unsigned(kModShift)}) {
        handleKey(press(binding.key, binding.mods | shift), state);
        handleKey(repeat(binding.key, binding.mods | shift), state);
      }
      ASSERT_NO_THROW(validateScene(state.scene, "edited")) << binding.keys;
    }
  }
}

TEST(ViewerBindings, EachKeyAndModifierCombinationIsBoundOnce) {
  std::set<std::pair<Key, unsigned>> seen;
  for (const KeyBinding& binding : keyBindings()) {
    EXPECT_TRUE(seen.insert({binding.key, binding.mods}).second)
        << keyName(binding.key) << " mods " << binding.mods << " bound twice";
    EXPECT_NE(std::string(binding.what), "");
  }
}

TEST(ViewerBindings, TheFixedBindingsOfTheIssue) {
  const auto command = [](KeyEvent e) { return mapKey(e).value().command; };
  for (int i = 0; i < 9; ++i) {
    const auto c = mapKey(press(static_cast<Key>(static_cast<int>(Key::Num1) + i)));
    ASSERT_TRUE(c.has_value());
    EXPECT_EQ(c->command, Command::SelectLight);
    EXPECT_EQ(c->index, i);
  }
  EXPECT_EQ(command(press(Key::Tab)), Command::CycleLight);
  EXPECT_EQ(command(press(Key::Space)), Command::ToggleLight);
  EXPECT_EQ(command(press(Key::S, kModCtrl)), Command::SaveScene);
  EXPECT_EQ(command(press(Key::F12)), Command::Screenshot);
  EXPECT_EQ(command(press(Key::H)), Command::ToggleHelp);
  EXPECT_EQ(command(press(Key::F1)), Command::ToggleHelp);
  EXPECT_EQ(command(press(Key::Escape)), Command::Quit);
  EXPECT_EQ(mapKey(repeat(Key::W)).value().amount, kMoveStep);
  EXPECT_EQ(mapKey(repeat(Key::W, kModShift)).value().amount, kMoveShiftStep);
}

// docs/viewer.md carries the same table as the help overlay, row for row.
TEST(ViewerBindings, DocsListEveryHelpRow) {
  std::ifstream in(std::string(PHONG_SOURCE_DIR) + "/docs/viewer.md");
  ASSERT_TRUE(in) << "docs/viewer.md is missing";
  std::stringstream text;
  text << in.rdbuf();
  for (const std::vector<HelpRow>* rows : {&keyHelpRows(), &mouseHelpRows()}) {
    for (const HelpRow& row : *rows) {
      const std::string line = "| " + row.keys + " | " + row.what + " |";
      EXPECT_NE(text.str().find(line), std::string::npos) << "docs/viewer.md lacks: " << line;
    }
  }
}

// Whether a command edits the scene is said once per command (commands.h): a key whose command
// does not edit never marks the scene unsaved, and every key whose command edits it, pressed on a
// state where it applies, changes the scene.
TEST(ViewerInput, EachCommandSaysWhetherItEditsTheScene) {
  for (const KeyBinding& binding : keyBindings()) {
    const CommandInfo& info = commandInfo(binding.command);
    EXPECT_EQ(info.command, binding.command);
    EXPECT_NE(std::string(info.name), "");
    ViewerState state = testState();
    state.selected_light = 2;  // the spot: every light command applies to it
    state.scene.lights[2].attenuation = {1.0f, 0.5f, 0.1f};  // each constant can go up or down
    const std::string before = sceneToJson(state.scene);
    handleKey({binding.key, KeyAction::Press, binding.mods}, state);
    const bool changed = sceneToJson(state.scene) != before;
    if (binding.command == Command::Undo || binding.command == Command::Redo) {
      continue;  // they restore a scene of the history, and say so themselves when they do
    }
    if (!info.edits_scene) {
      EXPECT_FALSE(state.unsaved_changes) << binding.keys << ": " << info.name;
    } else {
      EXPECT_TRUE(state.unsaved_changes) << binding.keys << ": " << info.name;
      if (binding.command != Command::ResetCamera) {  // the camera starts at home
        EXPECT_TRUE(changed) << binding.keys << ": " << info.name;
      }
    }
  }
}

}  // namespace
}  // namespace phong
