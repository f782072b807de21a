// `phong-demo inspect`: why one pixel has its colour. The frame is rendered as `render` renders
// it; a probe of the same frame reads what shade() was given at the pixel (P, N, Kd, Ke); the
// CPU reference (shading/phong_reference.h) then gives every vector and factor of the equations
// there, for the scene's lighting model, beside the GPU's pixel.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "headless/cpu_map.h"
#include "headless/render_job.h"
#include "shading/phong_reference.h"
#include "util/error.h"

namespace phong {

struct InspectJob {
  std::string input;  // a scene file, a model, or a lesson (with `step`)
  int step = 0;       // a lesson's step, from 1 (--step); 0: not given
  int x = 0, y = 0;   // pixels from the image's top-left corner, as image viewers count them
  int width = 0, height = 0;  // 0: the scene's own size
  std::optional<LightingModel> lighting_model;
  LoadOptions load;
  SceneOverrides overrides;
  HeadlessOptions headless;
  std::optional<MapSpec> map;  // --show: also the map's value and colour at the pixel
  bool captions = false;       // --captions: a lesson's step laid out as its captioned slide
  bool code = false;           // --code: ... and beside its code, as render --code lays it out
};

struct PixelReport {
  int x = 0, y = 0;  // in the image (a lesson's slide)
  int slide_width = 0, slide_height = 0;
  std::string tile;            // a lesson grid's tile or split's side under the pixel; "" none
  int tile_x = 0, tile_y = 0;  // the pixel in that tile's frame (scene.render's size)
  bool surface = false;        // false: the pixel shows the background; no terms
  Scene scene;                 // as rendered (overrides applied)
  glm::vec3 position_world{0.0f};
  ShadeTerms terms;
  std::array<int, 3> reference_8bit{};  // the reference's clamped colour, rounded to 8 bits
  std::array<int, 3> rendered_8bit{};   // the pixel `render` writes there
  std::optional<MapSpec> map;
  std::optional<float> map_value;  // the scalar the map shows (not for colour maps)
  std::array<int, 3> map_8bit{};   // the pixel `render --show` writes there
};

// A pixel outside the image, a lesson without --step: bad usage (exit 2), not bad input.
class InspectBadUsage : public Error {
 public:
  using Error::Error;
};

PixelReport inspectPixel(const InspectJob& job);

// A table to read: the point, then each light's vectors and factors, then the sum.
std::string formatPixelReport(const PixelReport& report);
// The fields of docs/inspector.md, as one JSON object.
std::string formatPixelReportJson(const PixelReport& report);

}  // namespace phong
