#include "headless/sequence.h"

#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>
#include <tuple>

#include "headless/slide_render.h"
#include "text/burned_text.h"
#include "util/error.h"
#include "util/files.h"
#include "util/interrupt.h"
#include "util/limits.h"
#include "video/video_encoder.h"

namespace phong {
namespace {

// Every frame is held as a temporary until the last one is done (all or nothing), so the whole
// sequence must fit at once: judged from the first frame's PNG, before the second is drawn.
void checkRoomForFrames(const std::string& out_dir, std::size_t first_frame_bytes, int frames) {
  struct statvfs disk = {};
  if (::statvfs(out_dir.c_str(), &disk) != 0) return;  // unknown: the writes will tell
  const double available = double(disk.f_bavail) * double(disk.f_frsize);
  // Frames of one sequence differ little in size; a tenth more, and 1 MiB, for the others'
  // sizes and the file system's own blocks.
  const double needed = double(first_frame_bytes) * frames * 1.1 + double(kMiB);
  if (needed > available) {
    char message[200];
    std::snprintf(message, sizeof message,
                  "the sequence needs about %.0f MiB (%d frames of %.0f KiB), and the disk has "
                  "%.0f MiB free: nothing was written",
                  needed / double(kMiB), frames, double(first_frame_bytes) / 1024.0,
                  available / double(kMiB));
    throw Error(out_dir, message);
  }
}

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

void renderSequence(HeadlessRenderer& renderer, const Slide& slide, const RenderJob& job) {
  const SequenceOutputs& sequence = *job.sequence;
  const Scene& scene = slide.scene;
  const int width = scene.render.width, height = scene.render.height;
  // The sweeps' ends read once, before anything is made: a bad end is said now. Each side of a
  // split and each variant of a grid has its own (a variant may change what a sweep sweeps).
  const SceneSequence scenes(scene, sequence.specs, job.inputs.front());
  std::optional<SceneSequence> right_scenes;
  if (slide.split_right)
    right_scenes.emplace(*slide.split_right, sequence.specs, job.inputs.front());
  std::vector<SceneSequence> variant_scenes;
  for (const Scene& variant : slide.variants) {
    variant_scenes.emplace_back(variant, sequence.specs, job.inputs.front());
  }
  // Captioned, the frame (or the split, or the grid) keeps one size: the caption's band is the
  // tallest any frame's caption needs.
  int caption_band = -1;
  if (job.captions) {
    // Up to 256 frames evenly apart, the first and the last among them: the captions differ
    // only in their numbers.
    const int samples = std::min(sequence.frames, 256);
    for (int k = 0; k < samples; ++k) {
      const int i = samples > 1 ? int(std::int64_t(k) * (sequence.frames - 1) / (samples - 1)) : 0;
      caption_band =
          std::max(caption_band, captionBandFor(slide, scenes.describe(i, sequence.frames)));
    }
  }
  const auto frameSlide = [&](int i) {
    Slide frame = slide;
    frame.caption_band = caption_band;
    frame.scene = scenes.at(i, sequence.frames);
    if (right_scenes) frame.split_right = right_scenes->at(i, sequence.frames);
    for (std::size_t v = 0; v < variant_scenes.size(); ++v) {
      frame.variants[v] = variant_scenes[v].at(i, sequence.frames);
    }
    if (job.captions) {
      frame.title = scenes.title();
      frame.caption = scenes.describe(i, sequence.frames);
    }
    return frame;
  };
  // Before the first frame: a video too large to be made in memory is refused now, not after
  // hours of rendering.
  const std::uint64_t pixels =
      std::uint64_t(sequence.frames) * std::uint64_t(width) * std::uint64_t(height);
  for (const auto& [path, limit, what] :
       {std::tuple<std::string, std::uint64_t, const char*>{sequence.gif, kMaxGifPixels, "a GIF"},
        std::tuple<std::string, std::uint64_t, const char*>{sequence.video, kMaxMp4Pixels,
                                                            "an MP4"}}) {
    if (path.empty() || pixels <= limit) continue;
    char message[240];
    std::snprintf(message, sizeof message,
                  "%d frames at %dx%d are %.1f Gpx; %s is made in memory, at most %.0f Gpx "
                  "(fewer frames, or a smaller size): nothing was rendered",
                  sequence.frames, width, height, double(pixels) / double(1u << 30), what,
                  double(limit) / double(1u << 30));
    throw Error(path, message);
  }
  Encoders encoders;
  if (!sequence.video.empty()) {
    encoders.mp4 = makeFrameEncoder(VideoFormat::Mp4, width, height, sequence.fps, sequence.video);
  }
  if (!sequence.gif.empty()) {
    encoders.gif = makeFrameEncoder(VideoFormat::Gif, width, height, sequence.fps, sequence.gif);
  }

  StagedFiles files;
  FrameQueue queue(3);
  std::string encode_error;                // the encoder thread's, read after join()
  std::atomic<bool> encode_failed{false};  // read by the render loop while it runs
  // Encoding overlaps rendering: PNG, H.264 and GIF work here while the next frame is drawn.
  std::thread encoder([&] {
    int index = 0;
    try {
      while (std::optional<ImageRGBA8> frame = queue.pop()) {
        if (sequence.pngs) {
          const std::string path = job.out_dir + "/" + sequenceFrameName(index, sequence.frames);
          std::vector<std::uint8_t> png = encodePngChecked(*frame, path);
          if (index == 0) checkRoomForFrames(job.out_dir, png.size(), sequence.frames);
          files.add(path, std::move(png));
        }
        if (encoders.mp4) encoders.mp4->add(*frame);
        if (encoders.gif) encoders.gif->add(*frame);
        ++index;
      }
      if (encoders.mp4) files.add(sequence.video, encoders.mp4->finish());
      if (encoders.gif) files.add(sequence.gif, encoders.gif->finish());
    } catch (const Error& error) {
      encode_error = error.what();
      encode_failed = true;
      queue.close();
      while (queue.pop()) {
      }
    }
  });
  // Ctrl+C, `kill` and a closed terminal stop the loop, so that the frames' temporaries are
  // removed as the error unwinds.
  const InterruptWatch watch;
  Progress progress(sequence.frames);
  try {
    for (int i = 0; i < sequence.frames; ++i) {
      if (InterruptWatch::signal() != 0) {
        throw Interrupted(InterruptWatch::signal(), "nothing was written");
      }
      if (encode_failed) break;  // the encoder stopped (a failed write, no room): say why
      queue.push(
          renderSlide(renderer, frameSlide(i), job.map ? &*job.map : nullptr, job.map_legend));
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
  if (InterruptWatch::signal() != 0) {
    progress.abandon();
    throw Interrupted(InterruptWatch::signal(), "nothing was written");
  }
  files.commit();
  std::string written = sequence.pngs ? job.out_dir + "/" : "";
  for (const std::string& one : {sequence.video, sequence.gif}) {
    if (!one.empty()) written += (written.empty() ? "" : ", ") + one;
  }
  progress.finish(written);
}

}  // namespace phong
