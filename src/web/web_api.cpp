// The functions the page calls (web/site/phong-web.js, through the module's ccall): a WebGL 2
// context on the page's canvas, and the WebApp over it. Each returns text that stays valid until
// the next call.
#include <emscripten/emscripten.h>
#include <emscripten/html5.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "gl/gl.h"

#include "util/error.h"
#include "web/web_app.h"

namespace {

std::unique_ptr<phong::WebApp> app;
std::string answer;

const char* say(std::string text) {
  answer = std::move(text);
  return answer.c_str();
}

}  // namespace

extern "C" {

// The canvas `#frame` gets its context; `path` opens. "" when both did, else why not.
EMSCRIPTEN_KEEPALIVE const char* phong_start(const char* path) {
  EmscriptenWebGLContextAttributes attributes;
  emscripten_webgl_init_context_attributes(&attributes);
  attributes.majorVersion = 2;
  attributes.minorVersion = 0;
  attributes.alpha = false;
  attributes.depth = true;
  attributes.antialias = false;             // as `render` draws: one sample a pixel
  attributes.preserveDrawingBuffer = true;  // the frame can be read back after it is shown
  const EMSCRIPTEN_WEBGL_CONTEXT_HANDLE context =
      emscripten_webgl_create_context("#frame", &attributes);
  if (context <= 0) return say("this browser gives no WebGL 2 context");
  emscripten_webgl_make_context_current(context);
  try {
    app = std::make_unique<phong::WebApp>(path);
  } catch (const std::exception& error) {
    return say(error.what());
  }
  return say("");
}

EMSCRIPTEN_KEEPALIVE const char* phong_open(const char* path) {
  return say(app ? app->open(path) : "not started");
}

EMSCRIPTEN_KEEPALIVE const char* phong_draw(int width, int height) {
  if (!app) return say("not started");
  try {
    app->draw(width, height);
  } catch (const std::exception& error) {
    return say(error.what());
  }
  return say("");
}

// bench/web_frames.sh: the time of one frame at width × height, in ms: `frames` frames drawn,
// then one pixel read back (WebGL has no other wait for the GPU to finish), over `frames`.
EMSCRIPTEN_KEEPALIVE double phong_bench(int frames, int width, int height) {
  if (!app || frames <= 0) return -1.0;
  unsigned char pixel[4];
  app->draw(width, height);  // the programs built and the GPU idle first
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
  const double start = emscripten_get_now();
  for (int i = 0; i < frames; ++i) app->draw(width, height);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
  return (emscripten_get_now() - start) / frames;
}

EMSCRIPTEN_KEEPALIVE int phong_key(const char* code, int shift, int ctrl, int alt, int repeat) {
  return app && app->key(code, shift != 0, ctrl != 0, alt != 0, repeat != 0) ? 1 : 0;
}

EMSCRIPTEN_KEEPALIVE const char* phong_go_to(int step) {
  return say(app ? app->goTo(step) : "not started");
}

EMSCRIPTEN_KEEPALIVE const char* phong_set(const char* path, const char* value) {
  return say(app ? app->set(path, value) : "not started");
}

EMSCRIPTEN_KEEPALIVE const char* phong_compile(const char* source) {
  return say(app ? app->compileShade(source) : "not started");
}

EMSCRIPTEN_KEEPALIVE void phong_course_shade() {
  if (app) app->useCourseShade();
}

EMSCRIPTEN_KEEPALIVE const char* phong_keys() { return say(phong::WebApp::keyHelpJson()); }

EMSCRIPTEN_KEEPALIVE const char* phong_state(int width, int height) {
  if (!app) return say("{}");
  try {
    return say(app->stateJson(width, height));
  } catch (const std::exception& error) {
    return say(std::string("{\"error\": \"") + error.what() + "\"}");
  }
}

}  // extern "C"

int main() { return 0; }  // the page starts the program (phong_start) once its canvas is there
