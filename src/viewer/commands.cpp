#include "viewer/commands.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>

#include "viewer/camera_control.h"
#include "viewer/scene_edit.h"

namespace phong {
namespace {

// Every command, in the enum's order, and whether it changes the scene (applyCommand then marks it
// unsaved; the history makes the step): each says so, none by default. Undo and Redo restore a
// scene of the history and mark it unsaved themselves, when there was one to restore.
constexpr CommandInfo kCommands[] = {
    {Command::SelectLight, "select light", false},
    {Command::CycleLight, "cycle lights", false},
    {Command::MoveLight, "move light", true},
    {Command::TiltLight, "tilt light", true},
    {Command::ToggleLight, "toggle light", true},
    {Command::ToggleAmbient, "toggle ambient", true},
    {Command::ToggleDiffuse, "toggle diffuse", true},
    {Command::ToggleSpecular, "toggle specular", true},
    {Command::ToggleEmissive, "toggle emissive", true},
    {Command::AdjustAttenuation, "adjust attenuation", true},
    {Command::AdjustCutoff, "adjust cut-off", true},
    {Command::AdjustExponent, "adjust exponent", true},
    {Command::ToggleLightingModel, "toggle lighting model", true},
    {Command::OrbitCamera, "orbit camera", true},
    {Command::ZoomCamera, "zoom camera", true},
    {Command::ResetCamera, "reset camera", true},
    {Command::ToggleHelp, "toggle help", false},
    {Command::TogglePanel, "toggle panel", false},
    {Command::ToggleGizmos, "toggle gizmos", false},
    {Command::SaveScene, "save scene", false},
    {Command::Screenshot, "screenshot", false},
    {Command::WindowScreenshot, "window screenshot", false},
    {Command::ToggleFullScreen, "full screen", false},
    {Command::TogglePresentation, "presentation", false},
    {Command::ReloadShaders, "reload shaders", false},
    {Command::NextStep, "next step", false},
    {Command::PreviousStep, "previous step", false},
    {Command::ToggleSplit, "toggle split", false},
    {Command::PickPoint, "pick point", false},
    {Command::ClearPick, "clear pick", false},
    {Command::CycleMap, "cycle map", false},
    {Command::MapOff, "map off", false},
    {Command::ToggleSplitDifference, "toggle split difference", false},
    {Command::ToggleGrid, "toggle grid", false},
    {Command::ToggleCode, "toggle code", false},
    {Command::CycleLightingModel, "cycle lighting model", true},
    {Command::Undo, "undo", false},
    {Command::Redo, "redo", false},
    {Command::ScaleUi, "scale UI", false},
    {Command::OpenFile, "open file", false},
    {Command::ReloadFromDisk, "reload from disk", false},
    {Command::Quit, "quit", false},
};
static_assert(std::size(kCommands) == std::size_t(Command::Quit) + 1,
              "kCommands has a row for every Command");

constexpr bool inEnumOrder() {
  for (std::size_t i = 0; i < std::size(kCommands); ++i) {
    if (kCommands[i].command != Command(i)) return false;
  }
  return true;
}
static_assert(inEnumOrder(), "kCommands lists the commands in the enum's order");

std::string lightLabel(const ViewerState& state) {
  const Light* light = selectedLight(state);
  if (light == nullptr) return "no light";
  return "light " + std::to_string(state.selected_light + 1) + " (" + toString(light->type) + ")";
}

std::string vecText(const glm::vec3& v) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.3g, %.3g, %.3g)", double(v.x), double(v.y), double(v.z));
  return text;
}

float snapped(float value) { return std::round(value * 1e4f) / 1e4f; }

CommandResult editLight(const ViewerCommand& c, ViewerState& state) {
  Light* light = selectedLight(state);
  if (light == nullptr) return {Effect::None, "no light selected"};
  const std::string label = lightLabel(state);
  const bool is_spot = light->type == LightType::Spot;
  const bool is_directional = light->type == LightType::Directional;
  switch (c.command) {
    case Command::MoveLight:
      if (is_directional) {
        // A light at infinity has no position to move: the same keys aim it.
        const float angle = c.amount > kMoveStep ? kTiltShiftStepDeg : kTiltStepDeg;
        light->direction = tiltToward(light->direction, c.axis, angle);
        return {Effect::None, label + " direction " + vecText(light->direction)};
      }
      light->position += c.axis * c.amount;
      return {Effect::None, label + " at " + vecText(light->position)};
    case Command::TiltLight:
      if (light->type == LightType::Point) return {Effect::None, label + " has no direction"};
      light->direction = tiltToward(light->direction, c.axis, c.amount);
      return {Effect::None, label + " direction " + vecText(light->direction)};
    case Command::ToggleLight:
      light->enabled = !light->enabled;
      return {Effect::None, label + (light->enabled ? " on" : " off")};
    case Command::AdjustAttenuation: {
      if (is_directional) return {Effect::None, label + " is not attenuated"};
      const int which = int(c.axis.y);
      float& constant = light->attenuation[which];
      constant = snapped(constant + c.axis.x * c.amount);
      if (which == 0 && constant < ranges::kAttenuationC0.edit_min) {
        constant = ranges::kAttenuationC0.edit_min;
      }
      if (constant < 0.0f) constant = 0.0f;
      return {Effect::None, label + " attenuation " + vecText(light->attenuation)};
    }
    case Command::AdjustCutoff:
      if (!is_spot) return {Effect::None, label + " has no cut-off (spot lights only)"};
      light->cutoff_deg = glm::clamp(snapped(light->cutoff_deg + c.axis.x * c.amount),
                                     ranges::kCutoffDeg.edit_min, ranges::kCutoffDeg.edit_max);
      return {Effect::None, label + " cut-off " + std::to_string(light->cutoff_deg) + " deg"};
    case Command::AdjustExponent:
      if (!is_spot) return {Effect::None, label + " has no exponent (spot lights only)"};
      light->exponent = glm::clamp(snapped(light->exponent + c.axis.x * c.amount),
                                   ranges::kSpotExponent.edit_min, ranges::kSpotExponent.edit_max);
      return {Effect::None, label + " exponent " + std::to_string(light->exponent)};
    default:
      return {};
  }
}

CommandResult toggleTerm(bool& term, const char* name) {
  term = !term;
  return {Effect::None, std::string(name) + " term " + (term ? "on" : "off")};
}

// 1 ... 9, Tab and Shift+Tab.
CommandResult selectLight(const ViewerCommand& c, ViewerState& state) {
  const int count = int(state.scene.lights.size());
  if (c.command == Command::CycleLight) {
    if (count == 0) return {Effect::None, "the scene has no lights"};
    state.selected_light = ((state.selected_light + c.index) % count + count) % count;
    return {Effect::None, lightLabel(state) + " selected"};
  }
  if (c.index >= count) {
    return {Effect::None, "no light " + std::to_string(c.index + 1) + " (the scene has " +
                              std::to_string(count) + ")"};
  }
  state.selected_light = c.index;
  return {Effect::None, lightLabel(state) + " selected"};
}

// What the app does for a command that only asks it (files, screenshots, shaders).
Effect appEffect(Command command) {
  switch (command) {
    case Command::SaveScene:
      return Effect::SaveScene;
    case Command::Screenshot:
      return Effect::Screenshot;
    case Command::WindowScreenshot:
      return Effect::WindowScreenshot;
    case Command::ReloadShaders:
      return Effect::ReloadShaders;
    default:
      return Effect::None;
  }
}

// M and Shift+M: the code axis, and up the ladder.
CommandResult changeModel(Command command, Scene& scene) {
  switch (command) {
    case Command::ToggleLightingModel:
      // The code axis: the corrected model and the report's code, a Phong model, so on the
      // phong rung (from another rung, M goes to the report's code).
      scene.lighting_model = {kCodeAxisRung, scene.lighting_model.code == Code::Report
                                                 ? Code::Corrected
                                                 : Code::Report};
      return {Effect::None, std::string("lighting model: ") + toString(scene.lighting_model)};
    case Command::CycleLightingModel: {
      // Up the ladder (scene/lighting_model.h), then back to its foot.
      const std::vector<LightingModel>& ladder = lightingLadder();
      std::size_t at = 0;
      while (at < ladder.size() && ladder[at] != scene.lighting_model) ++at;
      scene.lighting_model = ladder[(at + 1) % ladder.size()];
      return {Effect::None, std::string("lighting model: ") + toString(scene.lighting_model)};
    }
    default:
      break;
  }
  return {};
}

// B, Shift+B, Shift+G, N: one comparison at a time (the split, its difference, the grid),
// and the step's code beside it.
CommandResult changeComparison(Command command, ViewerState& state) {
  switch (command) {
    case Command::ToggleSplitDifference:
      state.show_grid = false;
      if (!state.split) {
        state.split = true;
        state.split_difference = true;
      } else {
        state.split_difference = !state.split_difference;
      }
      return {Effect::None,
              state.split_difference
                  ? "difference: |" + splitLeftLabel(state) + " - " + splitRightLabel(state) + "|"
                  : "split view: " + splitLeftLabel(state) + " | " + splitRightLabel(state)};
    case Command::ToggleGrid: {
      if (state.grid.empty()) {
        return {Effect::None,
                "no grid here: a lesson step with variants, or view --variant, has one"};
      }
      state.show_grid = !state.show_grid;
      if (state.show_grid) state.split = false;
      std::string labels;
      for (const SceneVariant& variant : state.grid.variants) {
        labels += (labels.empty() ? "" : " | ") + variant.label;
      }
      return {Effect::None, state.show_grid ? "grid: " + labels : "grid off"};
    }
    case Command::ToggleCode: {
      const bool has_code =
          state.lesson && !state.lesson->slides.at(std::size_t(state.step)).code.empty();
      if (!has_code) {
        return {Effect::None,
                "no code here: a lesson step with \"code\" names the lines it is about"};
      }
      state.show_code = !state.show_code;
      return {Effect::None, state.show_code ? "the step's code shown" : "the step's code hidden"};
    }
    case Command::ToggleSplit:
      state.show_grid = false;  // one comparison at a time
      state.split_difference = false;
      state.split = !state.split;
      state.split_divider = 0.5f;
      return {Effect::None,
              state.split ? "split view: " + splitLeftLabel(state) + " | " + splitRightLabel(state)
                          : "split view off"};
    default:
      break;
  }
  return {};
}

CommandResult undoOrRedo(Command command, ViewerState& state) {
  switch (command) {
    case Command::Undo:
      if (!state.history.undo(state.scene)) return {Effect::None, "nothing to undo"};
      recheckUnsaved(state);  // back at the file's scene: nothing unsaved
      return {Effect::None, "undone (" + std::to_string(state.history.undoSteps()) + " more)"};
    case Command::Redo:
      if (!state.history.redo(state.scene)) return {Effect::None, "nothing to redo"};
      recheckUnsaved(state);
      return {Effect::None, "redone (" + std::to_string(state.history.redoSteps()) + " more)"};
    default:
      break;
  }
  return {};
}

CommandResult dispatch(const ViewerCommand& c, ViewerState& state) {
  Scene& scene = state.scene;
  switch (c.command) {
    case Command::SelectLight:
    case Command::CycleLight:
      return selectLight(c, state);
    case Command::MoveLight:
    case Command::TiltLight:
    case Command::ToggleLight:
    case Command::AdjustAttenuation:
    case Command::AdjustCutoff:
    case Command::AdjustExponent:
      return editLight(c, state);
    case Command::ToggleAmbient:
      return toggleTerm(scene.terms.ambient, "ambient");
    case Command::ToggleDiffuse:
      return toggleTerm(scene.terms.diffuse, "diffuse");
    case Command::ToggleSpecular:
      return toggleTerm(scene.terms.specular, "specular");
    case Command::ToggleEmissive:
      return toggleTerm(scene.terms.emissive, "emissive");
    case Command::ToggleLightingModel:
    case Command::CycleLightingModel:
      return changeModel(c.command, scene);
    case Command::OrbitCamera:
      orbitCamera(scene.camera, c.axis.x * c.amount, c.axis.y * c.amount);
      return {};
    case Command::ZoomCamera:
      zoomCamera(scene.camera, c.axis.x * c.amount);
      return {};
    case Command::ResetCamera:
      scene.camera = state.home_camera;
      return {Effect::None, "camera reset"};
    case Command::ToggleHelp:
      state.show_help = !state.show_help;
      return {};
    case Command::TogglePanel:
      state.show_panel = !state.show_panel;
      return {};
    case Command::ToggleFullScreen:
      state.full_screen = !state.full_screen;
      if (!state.full_screen && state.presenting) {
        state.presenting = false;
        state.show_panel = state.panel_before_presenting;
      }
      return {Effect::FullScreen, ""};
    case Command::TogglePresentation:
      // The slide alone on the whole screen, and back to the window as it was.
      state.presenting = !state.presenting;
      if (state.presenting) {
        state.panel_before_presenting = state.show_panel;
        state.show_panel = false;
      } else {
        state.show_panel = state.panel_before_presenting;
      }
      state.full_screen = state.presenting;
      return {Effect::FullScreen,
              state.presenting ? "presentation: Shift+F11 or F11 goes back" : ""};
    case Command::ToggleGizmos:
      state.show_gizmos = !state.show_gizmos;
      return {};
    case Command::SaveScene:
    case Command::Screenshot:
    case Command::WindowScreenshot:
    case Command::ReloadShaders:
      return {appEffect(c.command), ""};
    case Command::NextStep:
      return {Effect::None, goToStep(state, state.step + 1)};
    case Command::PreviousStep:
      return {Effect::None, goToStep(state, state.step - 1)};
    case Command::ToggleSplitDifference:
    case Command::ToggleGrid:
    case Command::ToggleCode:
    case Command::ToggleSplit:
      return changeComparison(c.command, state);
    case Command::PickPoint:
      return {Effect::PickUnderCursor, ""};
    case Command::CycleMap:
      return {Effect::None, cycleMap(state)};
    case Command::MapOff:
      state.map.reset();
      return {Effect::None, "false-colour map off"};
    case Command::ClearPick:
      return {Effect::ClearPick, "inspector off"};
    case Command::Undo:
    case Command::Redo:
      return undoOrRedo(c.command, state);
    case Command::ReloadFromDisk:
      return {Effect::ReloadFromDisk, ""};
    case Command::OpenFile:
      state.show_open = !state.show_open;
      return {Effect::None, state.show_open ? "open: pick a file in the list" : ""};
    case Command::ScaleUi: {
      const float factor = c.index > 0 ? kUiScaleStep : 1.0f / kUiScaleStep;
      state.ui_scale = std::clamp(state.ui_scale * factor, kMinUiScale, kMaxUiScale);
      char text[48];
      std::snprintf(text, sizeof text, "UI scale %.2f", double(state.ui_scale));
      return {Effect::None, text};
    }
    case Command::Quit:
      if (state.unsaved_changes && !state.quit_asked) {
        state.quit_asked = true;
        return {Effect::None, "unsaved changes: Esc again quits without saving, Ctrl+S saves them"};
      }
      return {Effect::Quit, ""};
  }
  return {};
}

}  // namespace

const CommandInfo& commandInfo(Command command) { return kCommands[std::size_t(command)]; }

CommandResult applyCommand(const ViewerCommand& command, ViewerState& state) {
  clampSelection(state);
  CommandResult result = dispatch(command, state);
  if (commandInfo(command.command).edits_scene) {
    keepValid(state.scene, state.home_camera);
    state.unsaved_changes = true;
  }
  return result;
}

}  // namespace phong
