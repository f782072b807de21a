// `view --benchmark-frames N`: the viewer's frame time beside the bare frame's (the same mesh,
// program and view, draw and swap only), frame by frame, and the CPU time of each; then, for a
// lesson, the time a step change takes to show. It draws nothing itself: the app hands it each
// frame's time and a way to draw the bare frame, and it prints the figures (docs/viewer.md).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "platform/glfw_window.h"

namespace phong {

class ViewerBenchmark {
 public:
  explicit ViewerBenchmark(int frames);

  // One viewer frame of `frame_ms` was shown; `draw_bare` draws one bare frame and returns its
  // time. True when the run has all its frames.
  bool add(double frame_ms, const std::function<double()>& draw_bare);

  // What was drawn: the window's framebuffer and its 3-D view, whether the panel was open, the
  // GL renderer, and the panel's own count of the frames ImGui drew ("" no note).
  struct Setting {
    PixelSize framebuffer, view;
    bool panel_open = true;
    std::string gl_renderer;
    long panel_renders = 0;
    std::string panel_note;
  };
  void print(const Setting& setting) const;

  // Each step shown as Page Down shows it (`show_step` goes to the step and draws a whole frame,
  // timed), then `rest` (untimed: the neighbours built ahead, as the viewer at rest does); first
  // visits, then again.
  static void printStepChanges(int steps, const std::function<void(int)>& show_step,
                               const std::function<void()>& rest);

 private:
  int frames_;
  std::vector<double> viewer_ms_, bare_ms_;
  double viewer_cpu_ms_ = 0.0, bare_cpu_ms_ = 0.0, cpu_mark_ms_ = 0.0;
};

// User + system time of every thread of the process, in ms: on a shared machine, wall-clock
// frame times follow the other load; CPU time per frame much less so.
double processCpuMs();

}  // namespace phong
