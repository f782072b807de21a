#include "web/web_app.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "scene/scene_json.h"
#include "scene/scene_overrides.h"
#include "util/error.h"
#include "util/files.h"
#include "util/paths.h"
#include "viewer/commands.h"
#include "viewer/document.h"
#include "viewer/key_bindings.h"
#include "viewer/scene_edit.h"
#include "viewer/view_regions.h"
#include "viewer/viewer_options.h"
#include "web/web_keys.h"

namespace phong {
namespace {

// Where the page's edits go: the working folder, so that errors name the file "phong.frag".
void enterShadeFolder() {
  std::filesystem::create_directories(WebApp::kShadeFolder);
  std::filesystem::current_path(WebApp::kShadeFolder);
}

const ViewOptions& webViewOptions() {
  static const ViewOptions options;  // the viewer's defaults: the model's own lights and camera
  return options;
}

}  // namespace

WebApp::WebApp(const std::string& path) : opened_path_(path) {
  enterShadeFolder();
  Document document(webViewOptions(), path);
  std::string message;
  std::optional<LoadedModels> loaded = document.reload(state_, &message);
  if (!loaded) throw std::runtime_error(message);  // "not opened: <file>: <what is wrong>"
  adopt(std::move(*loaded));
  state_.show_panel = false;  // the page's panel is HTML
  state_.show_code = false;   // the step's code is the page's too (stateJson's "code")
  state_.show_gizmos = false;
}

std::unique_ptr<SceneView> WebApp::makeView(const std::string& shader) const {
  auto view = std::make_unique<SceneView>(shader, models_.at(state_.scene.mesh_path),
                                          state_.scene.mesh_path);
  if (models_.size() > 1) view->setModels(models_);
  return view;
}

void WebApp::adopt(LoadedModels loaded) {
  models_.clear();
  if (loaded.model) {
    models_.emplace(loaded.mesh_path, std::move(*loaded.model));
  } else {
    models_ = std::move(loaded.lesson_models);
  }
  course_view_ = makeView("");
  if (student_view_) {
    try {
      student_view_ = makeView(kShadeFile);
    } catch (const Error& error) {
      student_view_.reset();
      shader_error_ = error.what();
    }
  }
  words_ = state_.lesson;
  if (state_.lesson) {
    auto drawn = std::make_shared<ViewerLesson>(*state_.lesson);
    for (LessonStep& step : drawn->lesson.steps) step.caption.clear();
    for (Slide& slide : drawn->slides) slide.caption.clear();
    state_.lesson = std::move(drawn);
    status_ = goToStep(state_, state_.step);
  }
}

std::string WebApp::open(const std::string& path) {
  Document document(webViewOptions(), path);
  state_.step = 0;
  std::string message;
  std::optional<LoadedModels> loaded = document.reload(state_, &message);
  if (!loaded) return message;
  opened_path_ = path;
  adopt(std::move(*loaded));
  return "";
}

void WebApp::draw(int width, int height) {
  const DrawReport report = view().draw(state_, PixelSize{width, height});
  if (!report.status.empty()) status_ = report.status;
  if (!report.message.empty()) status_ = report.message;
}

bool WebApp::key(const std::string& code, bool shift, bool ctrl, bool alt, bool repeat) {
  KeyEvent event;
  event.key = keyFromDomCode(code);
  if (event.key == Key::Unknown) return false;
  event.action = repeat ? KeyAction::Repeat : KeyAction::Press;
  event.mods = (shift ? kModShift : 0u) | (ctrl ? kModCtrl : 0u) | (alt ? kModAlt : 0u);
  const std::optional<ViewerCommand> command = mapKey(event);
  if (!command) return false;
  const CommandResult result = applyCommand(*command, state_);
  state_.history.settle(state_.scene, false);
  status_ = result.message;
  if (result.effect == Effect::ReloadShaders) {
    shader_error_ = view().renderer().reloadShaders();
    view().forgetPrewarm();
  }
  return true;
}

std::string WebApp::goTo(int step) {
  if (!state_.lesson) return "not a lesson";
  status_ = goToStep(state_, std::clamp(step, 0, int(state_.lesson->slides.size()) - 1));
  return status_;
}

std::string WebApp::set(const std::string& path, const std::string& value) {
  SceneOverrides overrides;
  overrides.sets.emplace_back(path, value);
  Scene changed = state_.scene;
  try {
    applySceneOverrides(changed, overrides, "the page", "the page's panel");
  } catch (const Error& error) {
    return error.what();
  }
  state_.scene = std::move(changed);
  state_.history.settle(state_.scene, false);  // one undo step, as a panel edit is
  recheckUnsaved(state_);
  return "";
}

std::string WebApp::compileShade(const std::string& source) {
  // The module's own file system, which only this page writes: no other reader to protect.
  std::ofstream(kShadeFile, std::ios::binary | std::ios::trunc) << source;
  if (!student_view_) {
    try {
      student_view_ = makeView(kShadeFile);  // its first program built from the file now
      shader_error_.clear();
    } catch (const Error& error) {
      shader_error_ = error.what();  // the course's view keeps drawing
      return shader_error_;
    }
  } else {
    shader_error_ = student_view_->renderer().reloadShaders();
    student_view_->forgetPrewarm();
  }
  drawing_student_ = true;
  return shader_error_;
}

void WebApp::useCourseShade() {
  drawing_student_ = false;
  shader_error_.clear();
}

std::string WebApp::stateJson(int width, int height) const {
  nlohmann::json out;
  out["opened"] = opened_path_;
  out["scene"] = nlohmann::json::parse(sceneToJson(state_.scene));
  out["selected_light"] = state_.selected_light;
  out["status"] = status_;
  out["shader_error"] = shader_error_;
  out["drawing"] = drawing_student_ ? "yours" : "the course's";
  out["split"] = state_.split;
  out["grid"] = gridShown(state_);
  if (words_) {
    const Lesson& lesson = words_->lesson;
    const LessonStep& step = lesson.steps.at(std::size_t(state_.step));
    // The step's code, as the desktop's column shows it: the corrected lines beside the
    // report's, each excerpt with its title, first line number and highlighted lines.
    nlohmann::json code = nlohmann::json::array();
    for (const CodeExcerpt& excerpt : words_->slides.at(std::size_t(state_.step)).code) {
      nlohmann::json highlighted = nlohmann::json::array();
      for (bool marked : excerpt.highlighted) highlighted.push_back(marked);
      code.push_back({{"title", excerpt.title},
                      {"first_line", excerpt.first_line},
                      {"lines", excerpt.lines},
                      {"highlighted", std::move(highlighted)}});
    }
    out["lesson"] = {{"title", lesson.title},        {"step", state_.step},
                     {"steps", lesson.steps.size()}, {"step_title", step.title},
                     {"caption", step.caption},      {"code", std::move(code)}};
  }
  nlohmann::json tiles = nlohmann::json::array();
  for (const ViewRegion& region : viewRegions(state_, PixelSize{width, height})) {
    tiles.push_back({{"x", region.shown.x},
                     {"y", region.shown.y},
                     {"width", region.shown.width},
                     {"height", region.shown.height},
                     {"label", region.label},
                     {"difference", region.difference}});
    // The difference tile's scale, as the desktop slide's legend gives it: viridis over
    // 0 .. its largest value.
    if (region.difference) tiles.back()["largest"] = view().differenceLargest();
  }
  out["tiles"] = std::move(tiles);
  return out.dump();
}

std::string WebApp::keyHelpJson() {
  nlohmann::json rows = nlohmann::json::array();
  for (const HelpRow& row : keyHelpRows()) rows.push_back({row.keys, row.what});
  return rows.dump();
}

}  // namespace phong
