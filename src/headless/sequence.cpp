#include "headless/sequence.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>

#include "assets/video_encoder.h"
#include "util/error.h"
#include "util/files.h"

namespace phong {
namespace {

std::atomic<bool> interrupted{false};
extern "C" void onInterrupt(int) { interrupted = true; }

// Ctrl+C asks the loop to stop; the handler is the process's only while a sequence renders.
class InterruptGuard {
 public:
  InterruptGuard() {
    interrupted = false;
    previous_ = std::signal(SIGINT, onInterrupt);
  }
  ~InterruptGuard() { std::signal(SIGINT, previous_); }

 private:
  void (*previous_)(int);
};

// Frames from the render loop to the encoding thread; at most `capacity` wait, so that a slow
// encoder holds the renderer back rather than filling memory.
class FrameQueue {
 public:
  explicit FrameQueue(std::size_t capacity) : capacity_(capacity) {}

  void push(ImageRGBA8 frame) {
    std::unique_lock<std::mutex> lock(mutex_);
    space_.wait(lock, [&] { return frames_.size() < capacity_ || closed_; });
    frames_.push_back(std::move(frame));
    ready_.notify_one();
  }
  std::optional<ImageRGBA8> pop() {
    std::unique_lock<std::mutex> lock(mutex_);
    ready_.wait(lock, [&] { return !frames_.empty() || closed_; });
    if (frames_.empty()) return std::nullopt;
    ImageRGBA8 frame = std::move(frames_.front());
    frames_.pop_front();
    space_.notify_one();
    return frame;
  }
  void close() {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
    ready_.notify_all();
    space_.notify_all();
  }

 private:
  std::size_t capacity_;
  std::deque<ImageRGBA8> frames_;
  bool closed_ = false;
  std::mutex mutex_;
  std::condition_variable ready_, space_;
};

// On a terminal, a bar redrawn in place; elsewhere (CI logs) nothing until the summary line.
class Progress {
 public:
  explicit Progress(int frames) : frames_(frames), terminal_(::isatty(STDERR_FILENO) == 1) {}

  void frameDone(int done) {
    if (!terminal_) return;
    constexpr int kWidth = 30;
    const int filled = done * kWidth / frames_;
    std::fprintf(stderr, "\r[%.*s%*s] %d/%d frames, %.1f frames/s", filled,
                 "##############################", kWidth - filled, "", done, frames_,
                 done / seconds());
    std::fflush(stderr);
  }
  void finish(const std::string& what) {
    std::fprintf(stderr, "%sphong-demo: %d frames in %.2f s (%.1f frames/s) -> %s\n",
                 terminal_ ? "\n" : "", frames_, seconds(), frames_ / seconds(), what.c_str());
  }
  void abandon() {
    if (terminal_) std::fprintf(stderr, "\n");
  }

 private:
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  int frames_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

struct Encoders {
  std::unique_ptr<FrameEncoder> mp4, gif;
};

}  // namespace

std::string sequenceFrameName(int index, int frames) {
  const int digits = std::max(4, int(std::to_string(frames).size()));
  std::string number = std::to_string(index + 1);
  return std::string(std::size_t(digits) - number.size(), '0') + number + ".png";
}

void renderSequence(HeadlessRenderer& renderer, const Scene& scene, const RenderJob& job) {
  const SequenceOutputs& sequence = *job.sequence;
  const int width = scene.render.width, height = scene.render.height;
  Encoders encoders;
  if (!sequence.video.empty()) {
    encoders.mp4 = makeFrameEncoder(VideoFormat::Mp4, width, height, sequence.fps, sequence.video);
  }
  if (!sequence.gif.empty()) {
    encoders.gif = makeFrameEncoder(VideoFormat::Gif, width, height, sequence.fps, sequence.gif);
  }

  StagedFiles files;
  FrameQueue queue(3);
  std::string encode_error;
  // Encoding overlaps rendering: PNG, H.264 and GIF work here while the next frame is drawn.
  std::thread encoder([&] {
    int index = 0;
    try {
      while (std::optional<ImageRGBA8> frame = queue.pop()) {
        if (sequence.pngs) {
          const std::string path = job.out_dir + "/" + sequenceFrameName(index, sequence.frames);
          files.add(path, encodePngChecked(*frame, path));
        }
        if (encoders.mp4) encoders.mp4->add(*frame);
        if (encoders.gif) encoders.gif->add(*frame);
        ++index;
      }
      if (encoders.mp4) files.add(sequence.video, encoders.mp4->finish());
      if (encoders.gif) files.add(sequence.gif, encoders.gif->finish());
    } catch (const Error& error) {
      encode_error = error.what();
      queue.close();
      while (queue.pop()) {
      }
    }
  });
  const InterruptGuard guard;
  Progress progress(sequence.frames);
  try {
    for (int i = 0; i < sequence.frames; ++i) {
      if (interrupted) throw Error("", "interrupted (Ctrl+C): nothing was written");
      const Scene frame_scene =
          sceneAtFrame(scene, sequence.specs, i, sequence.frames, job.inputs.front());
      queue.push(renderer.render(frame_scene));
      progress.frameDone(i + 1);
    }
  } catch (...) {
    progress.abandon();
    queue.close();
    encoder.join();
    throw;  // `files` removes its temporaries: nothing of the sequence is left
  }
  queue.close();
  encoder.join();
  if (!encode_error.empty()) {
    progress.abandon();
    throw Error("", encode_error);
  }
  if (interrupted) {
    progress.abandon();
    throw Error("", "interrupted (Ctrl+C): nothing was written");
  }
  files.commit();
  std::string written = sequence.pngs ? job.out_dir + "/" : "";
  for (const std::string& one : {sequence.video, sequence.gif}) {
    if (!one.empty()) written += (written.empty() ? "" : ", ") + one;
  }
  progress.finish(written);
}

}  // namespace phong
