#include "image/image_diff.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include <nlohmann/json.hpp>

namespace phong {

int maxChannelDifference(const std::uint8_t* a, const std::uint8_t* b) {
  int worst = 0;
  for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(int(a[c]) - int(b[c])));
  return worst;
}

PixelDifference largestDifference(const ImageRGBA8& expected, const ImageRGBA8& actual) {
  PixelDifference out;
  if (expected.width != actual.width || expected.height != actual.height) return out;
  for (int y = 0; y < expected.height; ++y) {
    for (int x = 0; x < expected.width; ++x) {
      const int d = maxChannelDifference(expected.pixel(x, y), actual.pixel(x, y));
      if (d > out.difference) out = {x, y, d};
    }
  }
  return out;
}

namespace {

// The largest channel's Sobel magnitude at (x, y), (|Gx| + |Gy|) / 4, edges clamped.
int sobel(const ImageRGBA8& image, int x, int y) {
  const auto at = [&](int dx, int dy, int c) {
    const int px = std::clamp(x + dx, 0, image.width - 1);
    const int py = std::clamp(y + dy, 0, image.height - 1);
    return int(image.pixel(px, py)[c]);
  };
  int largest = 0;
  for (int c = 0; c < 3; ++c) {
    const int gx = at(1, -1, c) + 2 * at(1, 0, c) + at(1, 1, c) - at(-1, -1, c) - 2 * at(-1, 0, c) -
                   at(-1, 1, c);
    const int gy = at(-1, 1, c) + 2 * at(0, 1, c) + at(1, 1, c) - at(-1, -1, c) - 2 * at(0, -1, c) -
                   at(1, -1, c);
    largest = std::max(largest, (std::abs(gx) + std::abs(gy)) / 4);
  }
  return largest;
}

}  // namespace

std::vector<std::uint8_t> edgeMask(const ImageRGBA8& expected, const ImageRGBA8& actual,
                                   int gradient) {
  const int w = expected.width, h = expected.height;
  std::vector<std::uint8_t> steep(std::size_t(w) * std::size_t(h), 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      steep[std::size_t(y) * std::size_t(w) + std::size_t(x)] =
          sobel(expected, x, y) >= gradient || sobel(actual, x, y) >= gradient ? 1 : 0;
    }
  }
  std::vector<std::uint8_t> mask(steep.size(), 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!steep[std::size_t(y) * std::size_t(w) + std::size_t(x)]) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int px = x + dx, py = y + dy;
          if (px >= 0 && py >= 0 && px < w && py < h) {
            mask[std::size_t(py) * std::size_t(w) + std::size_t(px)] = 1;
          }
        }
      }
    }
  }
  return mask;
}

namespace {

// How far `value` lies outside the range of `image`'s channel c over the 3×3 pixels round (x, y).
int outsideNeighbours(const ImageRGBA8& image, int x, int y, int c, int value) {
  int low = 255, high = 0;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int px = std::clamp(x + dx, 0, image.width - 1);
      const int py = std::clamp(y + dy, 0, image.height - 1);
      const int v = image.pixel(px, py)[c];
      low = std::min(low, v);
      high = std::max(high, v);
    }
  }
  return value < low ? low - value : value > high ? value - high : 0;
}

}  // namespace

int edgeDifference(const ImageRGBA8& expected, const ImageRGBA8& actual, int x, int y) {
  int worst = 0;
  for (int c = 0; c < 4; ++c) {
    worst = std::max({worst, outsideNeighbours(expected, x, y, c, actual.pixel(x, y)[c]),
                      outsideNeighbours(actual, x, y, c, expected.pixel(x, y)[c])});
  }
  return worst;
}

std::string ImageDiff::kind() const {
  if (!same_size) return "sizes differ";
  if (max_channel_diff == 0) return "identical";
  return rgb_same ? "alpha only" : "differs";
}

ImageDiff compareImages(const ImageRGBA8& expected, const ImageRGBA8& actual, int tolerance,
                        int edge_gradient) {
  ImageDiff diff;
  diff.expected_width = expected.width;
  diff.expected_height = expected.height;
  diff.actual_width = actual.width;
  diff.actual_height = actual.height;
  if (expected.width != actual.width || expected.height != actual.height) {
    diff.same_size = false;
    diff.total_pixels = std::max<long long>(1, (long long)expected.width * expected.height);
    diff.bad_pixels = diff.total_pixels;
    diff.bad_percent = 100.0;
    diff.max_channel_diff = 255;
    diff.psnr_db = 0.0;
    return diff;
  }
  diff.total_pixels = (long long)expected.width * expected.height;
  diff.fuzzy = edge_gradient > 0;
  diff.edge_gradient = edge_gradient;
  const std::vector<std::uint8_t> edges =
      diff.fuzzy ? edgeMask(expected, actual, edge_gradient) : std::vector<std::uint8_t>();
  double squared_sum = 0.0;
  diff.box_x0 = expected.width;
  diff.box_y0 = expected.height;
  for (int y = 0; y < expected.height; ++y) {
    for (int x = 0; x < expected.width; ++x) {
      const std::uint8_t* e = expected.pixel(x, y);
      const std::uint8_t* a = actual.pixel(x, y);
      for (int c = 0; c < 3; ++c) {
        const double d = double(e[c]) - double(a[c]);
        squared_sum += d * d;
        if (e[c] != a[c]) diff.rgb_same = false;
      }
      const int worst = maxChannelDifference(e, a);
      diff.max_channel_diff = std::max(diff.max_channel_diff, worst);
      const bool edge =
          diff.fuzzy && edges[std::size_t(y) * std::size_t(expected.width) + std::size_t(x)];
      diff.edge_pixels += edge ? 1 : 0;
      if (!edge) diff.interior_max_diff = std::max(diff.interior_max_diff, worst);
      // On an edge a pixel is within the tolerance of what either frame shows round it (an edge
      // one pixel over, a texel filtered otherwise), both ways round.
      if (edge && worst > tolerance && edgeDifference(expected, actual, x, y) > tolerance) {
        ++diff.edge_bad_pixels;
      }
      if (worst > tolerance) {
        if (!edge) ++diff.interior_bad_pixels;
        ++diff.bad_pixels;
        diff.box_x0 = std::min(diff.box_x0, x);
        diff.box_y0 = std::min(diff.box_y0, y);
        diff.box_x1 = std::max(diff.box_x1, x);
        diff.box_y1 = std::max(diff.box_y1, y);
      }
    }
  }
  if (diff.bad_pixels == 0) diff.box_x0 = diff.box_y0 = 0;
  const auto percent = [&](long long pixels) {
    return diff.total_pixels ? 100.0 * double(pixels) / double(diff.total_pixels) : 0.0;
  };
  diff.bad_percent = percent(diff.bad_pixels);
  diff.interior_bad_percent = percent(diff.fuzzy ? diff.interior_bad_pixels : diff.bad_pixels);
  diff.edge_bad_percent = percent(diff.edge_bad_pixels);
  diff.rmse = diff.total_pixels ? std::sqrt(squared_sum / (3.0 * diff.total_pixels)) : 0.0;
  diff.psnr_db = diff.rmse > 0 ? 20.0 * std::log10(255.0 / diff.rmse)
                               : std::numeric_limits<double>::infinity();
  return diff;
}

ImageRGBA8 toleranceHeatMap(const ImageRGBA8& expected, const ImageRGBA8& actual, int tolerance,
                            int edge_gradient) {
  ImageRGBA8 out = expected;
  const bool comparable = expected.width == actual.width && expected.height == actual.height;
  const std::vector<std::uint8_t> edges = comparable && edge_gradient > 0
                                              ? edgeMask(expected, actual, edge_gradient)
                                              : std::vector<std::uint8_t>();
  // With different sizes every pixel is marked at full scale.
  int max_diff = comparable ? 1 : 255;
  if (comparable) {
    for (int y = 0; y < expected.height; ++y) {
      for (int x = 0; x < expected.width; ++x) {
        max_diff =
            std::max(max_diff, maxChannelDifference(expected.pixel(x, y), actual.pixel(x, y)));
      }
    }
  }
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      std::uint8_t* o = out.pixel(x, y);
      const std::uint8_t* e = expected.pixel(x, y);
      // Dimmed grey copy: a quarter of the luminance, so any heat stands out.
      const int grey = (e[0] * 77 + e[1] * 150 + e[2] * 29) >> 10;
      o[0] = o[1] = o[2] = std::uint8_t(grey);
      o[3] = 255;
      const int d = comparable ? maxChannelDifference(e, actual.pixel(x, y)) : 255;
      const bool edge =
          !edges.empty() && edges[std::size_t(y) * std::size_t(out.width) + std::size_t(x)];
      if (edge) {
        // Judged as an edge: a blue tint, bright blue where it is over the tolerance.
        o[2] = std::uint8_t(std::min(255, o[2] + (d > tolerance ? 200 : 40)));
        continue;
      }
      if (d <= tolerance && comparable) continue;
      // sqrt scaling keeps small differences visible next to large ones; the ramp is red up to
      // t = 0.25, yellow at 0.75, white at the largest difference.
      const double t = std::sqrt(double(d) / max_diff);
      o[0] = 255;
      o[1] = std::uint8_t(std::clamp(t * 2.0 - 0.5, 0.0, 1.0) * 255);
      o[2] = std::uint8_t(std::clamp(t * 4.0 - 3.0, 0.0, 1.0) * 255);
    }
  }
  return out;
}

std::string formatDiffText(const ImageDiff& diff, int tolerance) {
  char text[512];
  if (!diff.same_size) {
    std::snprintf(text, sizeof text, "sizes differ: expected %dx%d, actual %dx%d\n",
                  diff.expected_width, diff.expected_height, diff.actual_width, diff.actual_height);
    return text;
  }
  const std::string box =
      diff.bad_pixels == 0
          ? "none"
          : "x " + std::to_string(diff.box_x0) + ".." + std::to_string(diff.box_x1) + ", y " +
                std::to_string(diff.box_y0) + ".." + std::to_string(diff.box_y1);
  char psnr[64];
  if (std::isinf(diff.psnr_db)) {
    std::snprintf(psnr, sizeof psnr, "inf (identical)");
  } else {
    std::snprintf(psnr, sizeof psnr, "%.2f dB", diff.psnr_db);
  }
  if (diff.max_channel_diff == 0) {
    std::snprintf(psnr, sizeof psnr, "inf (identical)");
  } else if (diff.rgb_same) {
    std::snprintf(psnr, sizeof psnr, "inf (RGB identical: alpha alone differs)");
  }
  std::snprintf(text, sizeof text,
                "max channel difference: %d/255\n"
                "pixels over tolerance %d: %lld of %lld (%.4f%%)\n"
                "RMSE: %.4f/255\n"
                "PSNR: %s\n"
                "changed region: %s\n",
                diff.max_channel_diff, tolerance, diff.bad_pixels, diff.total_pixels,
                diff.bad_percent, diff.rmse, psnr, box.c_str());
  std::string out = text;
  if (diff.fuzzy) {
    std::snprintf(text, sizeof text,
                  "edges (Sobel gradient %d and their neighbours): %lld pixels, %lld over the "
                  "tolerance (%.4f%% of all)\n"
                  "off the edges: %lld over the tolerance (%.4f%%), largest difference %d/255\n",
                  diff.edge_gradient, diff.edge_pixels, diff.edge_bad_pixels, diff.edge_bad_percent,
                  diff.interior_bad_pixels, diff.interior_bad_percent, diff.interior_max_diff);
    out += text;
  }
  return out;
}

std::string formatDiffJson(const ImageDiff& diff, int tolerance, double max_bad_percent,
                           double max_edge_percent) {
  nlohmann::ordered_json j;
  j["kind"] = diff.kind();  // identical | sizes differ | alpha only | differs
  j["same_size"] = diff.same_size;
  j["expected_size"] = {diff.expected_width, diff.expected_height};
  j["actual_size"] = {diff.actual_width, diff.actual_height};
  j["tolerance"] = tolerance;
  j["max_bad_percent"] = max_bad_percent;
  j["max_channel_diff"] = diff.max_channel_diff;
  j["bad_pixels"] = diff.bad_pixels;
  j["total_pixels"] = diff.total_pixels;
  j["bad_percent"] = diff.bad_percent;
  // null: not measured (sizes differ) or, for PSNR, infinite (identical frames).
  j["rmse"] = diff.same_size ? nlohmann::ordered_json(diff.rmse) : nlohmann::ordered_json(nullptr);
  j["psnr_db"] = !diff.same_size || std::isinf(diff.psnr_db) ? nlohmann::ordered_json(nullptr)
                                                             : nlohmann::ordered_json(diff.psnr_db);
  if (diff.bad_pixels > 0 && diff.same_size) {
    j["changed_region"] = {
        {"x0", diff.box_x0}, {"y0", diff.box_y0}, {"x1", diff.box_x1}, {"y1", diff.box_y1}};
  } else {
    j["changed_region"] = nullptr;
  }
  if (diff.fuzzy) {
    j["edge_gradient"] = diff.edge_gradient;
    j["max_edge_percent"] = max_edge_percent;
    j["edge_pixels"] = diff.edge_pixels;
    j["edge_bad_pixels"] = diff.edge_bad_pixels;
    j["edge_bad_percent"] = diff.edge_bad_percent;
    j["interior_bad_pixels"] = diff.interior_bad_pixels;
    j["interior_bad_percent"] = diff.interior_bad_percent;
    j["interior_max_diff"] = diff.interior_max_diff;
  }
  j["passed"] = diff.passes(max_bad_percent, max_edge_percent);
  return j.dump(2) + "\n";
}

}  // namespace phong
