// The web edition's program (docs/web.md): the viewer's state, keyboard and scene view over a
// WebGL 2 canvas, with the page (web/site/) in place of the window's panel. What the page asks
// goes through web_api.cpp's C functions; every answer is text (JSON or a message).
#pragma once

#include <map>
#include <memory>
#include <string>

#include "gltf/model_data.h"
#include "viewer/document.h"
#include "viewer/scene_view.h"
#include "viewer/viewer_state.h"

namespace phong {

class WebApp {
 public:
  // The page's shade(): this file, in the module's own file system (its folder the working
  // one, so that errors name it "phong.frag:LINE:"), which each edit the page sends replaces.
  static constexpr char kShadeFolder[] = "/student";
  static constexpr char kShadeFile[] = "phong.frag";

  // Needs the WebGL 2 context current. Opens `path` (a scene, a model or a lesson, under /phong);
  // throws std::runtime_error ("not opened: <file>: <what is wrong>") when it does not open.
  explicit WebApp(const std::string& path);

  // Another file; "" when it opened, else why not (the one shown stays).
  std::string open(const std::string& path);

  // The slide into the canvas's drawing buffer, width × height.
  void draw(int width, int height);

  // A key as the page's keydown and keyup give it (KeyboardEvent.code, "KeyW", "ArrowLeft"),
  // through the desktop viewer's own bindings (viewer/key_bindings.h). True when it was bound.
  bool key(const std::string& code, bool shift, bool ctrl, bool alt, bool repeat);

  // A lesson's step, 0-based; the message the viewer's status line would show.
  std::string goTo(int step);

  // One field of the scene by its path in the scene file (`lights[0].position`, `ambient`),
  // as `render --set PATH=VALUE` takes it: "" when applied, else the one-line error.
  std::string set(const std::string& path, const std::string& value);

  // The page's shade(): written to kShadeFile and compiled; from then on it draws the frames
  // (until useCourseShade). "" when it builds, else the compiler's first error,
  // "phong.frag:LINE: message", and the last good program keeps drawing.
  std::string compileShade(const std::string& source);
  // The course's own shaders/phong.frag draws again, as before the first edit: the report's
  // code and Blinn-Phong are its edits (shaders/mistakes.json), which a student's file is not.
  void useCourseShade();

  // Everything the page shows around the canvas, as JSON (docs/web.md): the scene as its file
  // would hold it, the lesson's step, title and caption, the tiles and their labels in canvas
  // pixels, the status line and any shader error.
  std::string stateJson(int width, int height) const;

  // The desktop viewer's key help (viewer/key_bindings.h's rows), as [[keys, what], ...].
  static std::string keyHelpJson();

 private:
  void adopt(LoadedModels loaded);
  // A scene view over every model, drawing with `shader` ("" the course's phong.frag).
  std::unique_ptr<SceneView> makeView(const std::string& shader) const;
  SceneView& view() { return student_view_ && drawing_student_ ? *student_view_ : *course_view_; }
  const SceneView& view() const {
    return student_view_ && drawing_student_ ? *student_view_ : *course_view_;
  }

  ViewerState state_;
  // A lesson as written, for the page's words; state_.lesson draws it without its captions,
  // which the page sets under the canvas (the slide keeps no band for them).
  std::shared_ptr<const ViewerLesson> words_;
  std::map<std::string, ModelData> models_;  // every model the file draws, by mesh path
  std::unique_ptr<SceneView> course_view_, student_view_;
  bool drawing_student_ = false;
  std::string opened_path_;
  std::string status_, shader_error_;
};

}  // namespace phong
