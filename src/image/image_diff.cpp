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

ImageDiff compareImages(const ImageRGBA8& expected, const ImageRGBA8& actual, int tolerance) {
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
      }
      const int worst = maxChannelDifference(e, a);
      diff.max_channel_diff = std::max(diff.max_channel_diff, worst);
      if (worst > tolerance) {
        ++diff.bad_pixels;
        diff.box_x0 = std::min(diff.box_x0, x);
        diff.box_y0 = std::min(diff.box_y0, y);
        diff.box_x1 = std::max(diff.box_x1, x);
        diff.box_y1 = std::max(diff.box_y1, y);
      }
    }
  }
  if (diff.bad_pixels == 0) diff.box_x0 = diff.box_y0 = 0;
  diff.bad_percent = diff.total_pixels ? 100.0 * double(diff.bad_pixels) / diff.total_pixels : 0;
  diff.rmse = diff.total_pixels ? std::sqrt(squared_sum / (3.0 * diff.total_pixels)) : 0.0;
  diff.psnr_db = diff.rmse > 0 ? 20.0 * std::log10(255.0 / diff.rmse)
                               : std::numeric_limits<double>::infinity();
  return diff;
}

ImageRGBA8 toleranceHeatMap(const ImageRGBA8& expected, const ImageRGBA8& actual, int tolerance) {
  ImageRGBA8 out = expected;
  const bool comparable = expected.width == actual.width && expected.height == actual.height;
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
  char psnr[32];
  if (std::isinf(diff.psnr_db)) {
    std::snprintf(psnr, sizeof psnr, "inf (identical)");
  } else {
    std::snprintf(psnr, sizeof psnr, "%.2f dB", diff.psnr_db);
  }
  std::snprintf(text, sizeof text,
                "max channel difference: %d/255\n"
                "pixels over tolerance %d: %lld of %lld (%.4f%%)\n"
                "RMSE: %.4f/255\n"
                "PSNR: %s\n"
                "changed region: %s\n",
                diff.max_channel_diff, tolerance, diff.bad_pixels, diff.total_pixels,
                diff.bad_percent, diff.rmse, psnr, box.c_str());
  return text;
}

std::string formatDiffJson(const ImageDiff& diff, int tolerance, double max_bad_percent) {
  nlohmann::ordered_json j;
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
  j["passed"] = diff.passes(max_bad_percent);
  return j.dump(2) + "\n";
}

}  // namespace phong
