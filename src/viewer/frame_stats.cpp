#include "viewer/frame_stats.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace phong {

double quantile(std::vector<double> samples, double q) {
  if (samples.empty()) return 0.0;
  std::sort(samples.begin(), samples.end());
  // Nearest rank: the smallest sample with at least q of the samples at or below it.
  const double rank = std::ceil(q * double(samples.size()));
  const std::size_t index = std::size_t(std::clamp(rank, 1.0, double(samples.size()))) - 1;
  return samples[index];
}

void RollingFrameTimes::add(double frame_ms) {
  ring_[next_] = frame_ms;
  next_ = (next_ + 1) % kCapacity;
  count_ = std::min(count_ + 1, kCapacity);
}

double RollingFrameTimes::medianMs() const {
  std::array<double, kCapacity> sorted = ring_;
  auto end = sorted.begin() + std::ptrdiff_t(count_);
  if (count_ == 0) return 0.0;
  auto middle = sorted.begin() + std::ptrdiff_t(count_ / 2);
  std::nth_element(sorted.begin(), middle, end);
  return *middle;
}

const std::array<float, RollingFrameTimes::kCapacity>& RollingFrameTimes::ordered() {
  // With count_ < kCapacity the ring starts at 0; once full it starts at next_.
  const std::size_t start = count_ < kCapacity ? 0 : next_;
  for (std::size_t i = 0; i < kCapacity; ++i) {
    history_[i] = i < count_ ? float(ring_[(start + i) % kCapacity]) : 0.0f;
  }
  return history_;
}

BenchmarkSummary summarizeFrameTimes(const std::vector<double>& frame_ms) {
  BenchmarkSummary s;
  s.frames = frame_ms.size();
  if (frame_ms.empty()) return s;
  s.median_ms = quantile(frame_ms, 0.5);
  s.p95_ms = quantile(frame_ms, 0.95);
  const double total = std::accumulate(frame_ms.begin(), frame_ms.end(), 0.0);
  s.mean_ms = total / double(frame_ms.size());
  s.fps_median = s.median_ms > 0 ? 1000.0 / s.median_ms : 0.0;
  s.fps_mean = total > 0 ? 1000.0 * double(frame_ms.size()) / total : 0.0;
  return s;
}

}  // namespace phong
