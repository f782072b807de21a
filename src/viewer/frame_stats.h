// Frame times: a rolling window for the panel's FPS, and the median / 95th percentile the
// benchmark prints. Plain arithmetic, no clock (the caller measures).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace phong {

// The q-quantile (0..1) of `samples` by nearest rank on a sorted copy; 0 when empty.
double quantile(std::vector<double> samples, double q);

class RollingFrameTimes {
 public:
  static constexpr std::size_t kCapacity = 120;
  void add(double frame_ms);
  double medianMs() const;
  std::size_t size() const { return count_; }
  // The last kCapacity frame times in order, oldest first (for a plot).
  const std::array<float, kCapacity>& ordered();

 private:
  std::array<double, kCapacity> ring_{};
  std::array<float, kCapacity> history_{};
  std::size_t next_ = 0, count_ = 0;
};

struct BenchmarkSummary {
  std::size_t frames = 0;
  double median_ms = 0, p95_ms = 0, mean_ms = 0;
  double fps_median = 0;  // 1000 / median
  double fps_mean = 0;    // frames / total time
};

BenchmarkSummary summarizeFrameTimes(const std::vector<double>& frame_ms);

}  // namespace phong
