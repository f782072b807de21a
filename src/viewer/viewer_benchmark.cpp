#include "viewer/viewer_benchmark.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "viewer/frame_stats.h"

namespace phong {

double processCpuMs() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto ms = [](const timeval& t) { return double(t.tv_sec) * 1e3 + double(t.tv_usec) / 1e3; };
  return ms(usage.ru_utime) + ms(usage.ru_stime);
}

ViewerBenchmark::ViewerBenchmark(int frames) : frames_(frames), cpu_mark_ms_(processCpuMs()) {
  viewer_ms_.reserve(std::size_t(std::max(frames, 0)));
  bare_ms_.reserve(std::size_t(std::max(frames, 0)));
}

bool ViewerBenchmark::add(double frame_ms, const std::function<double()>& draw_bare) {
  // Each viewer frame is followed by one bare frame, timed apart: the two columns see the same
  // machine, frame by frame, however its load changes during the run.
  viewer_ms_.push_back(frame_ms);
  const double cpu_now_ms = processCpuMs();
  viewer_cpu_ms_ += cpu_now_ms - cpu_mark_ms_;
  bare_ms_.push_back(draw_bare());
  cpu_mark_ms_ = processCpuMs();
  bare_cpu_ms_ += cpu_mark_ms_ - cpu_now_ms;
  return int(viewer_ms_.size()) >= frames_;
}

void ViewerBenchmark::print(const Setting& setting) const {
  const BenchmarkSummary s = summarizeFrameTimes(viewer_ms_);
  std::printf("benchmark: %zu frames at %dx%d (framebuffer), panel %s, vsync off, %s\n", s.frames,
              setting.framebuffer.width, setting.framebuffer.height,
              setting.panel_open ? "open" : "hidden", setting.gl_renderer.c_str());
  std::printf("frame time: median %.2f ms, 95th percentile %.2f ms, mean %.2f ms\n", s.median_ms,
              s.p95_ms, s.mean_ms);
  std::printf("FPS: %.0f (1000 / median), %.0f (frames / total time)\n", s.fps_median, s.fps_mean);
  std::printf("CPU: %.2f ms per frame, all threads (llvmpipe renders on the CPU)\n",
              s.frames > 0 ? viewer_cpu_ms_ / double(s.frames) : 0.0);
  std::printf("panel: drawn by ImGui on %ld of %zu frames (%s)\n", setting.panel_renders, s.frames,
              setting.panel_note.c_str());
  const BenchmarkSummary bare = summarizeFrameTimes(bare_ms_);
  std::printf("bare frame: median %.2f ms (%.0f FPS): the scene alone, %dx%d, the same program\n",
              bare.median_ms, bare.fps_median, setting.view.width, setting.view.height);
  std::printf("bare CPU: %.2f ms per frame, all threads\n",
              bare.frames > 0 ? bare_cpu_ms_ / double(bare.frames) : 0.0);
  std::printf("viewer overhead over the bare frame: %+.1f %%\n",
              bare.median_ms > 0.0 ? 100.0 * (s.median_ms / bare.median_ms - 1.0) : 0.0);
  std::fflush(stdout);
}

void ViewerBenchmark::printStepChanges(int steps, const std::function<void(int)>& show_step,
                                       const std::function<void()>& rest) {
  // A step change as Page Down makes it: the step's scene, then one whole viewer frame (the
  // first with a program not drawn before includes llvmpipe's JIT of it), until it is shown.
  // Between two steps, as while a lecturer speaks, the viewer rests: the neighbours' programs
  // are built then, outside the time measured.
  using Clock = std::chrono::steady_clock;
  if (steps <= 0) return;
  for (const char* pass : {"first visit", "again"}) {
    std::vector<double> step_ms;
    for (int step = 0; step < steps; ++step) {
      const Clock::time_point start = Clock::now();
      show_step(step);
      step_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
      rest();
    }
    const BenchmarkSummary s = summarizeFrameTimes(step_ms);
    std::printf("step change (%s): median %.1f ms, slowest %.1f ms over %zu steps\n", pass,
                s.median_ms, *std::max_element(step_ms.begin(), step_ms.end()), s.frames);
  }
  std::fflush(stdout);
}

}  // namespace phong
