#include "headless/lesson_claims.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "headless/headless_renderer.h"
#include "shading/difference_map.h"
#include "shading/false_colour.h"
#include "shading/phong_reference.h"
#include "util/error.h"

namespace phong {
namespace {

// One tile as rendered and probed: the GPU's frame, and the CPU reference's terms at every
// pixel of the model (nullopt: the background, or outside the part of a split that shows).
struct MeasuredTile {
  std::string label;
  Scene scene;
  ImageRGBA8 frame;
  std::vector<std::optional<ShadeTerms>> terms;
};

int brightness(const ImageRGBA8& image, std::size_t pixel) {
  const std::uint8_t* p = &image.pixels[pixel * 4];
  return std::max({int(p[0]), int(p[1]), int(p[2])});
}

// The brightest channel the light gives a pixel: its colour less what the surface emits (the
// CPU's Ke there), so that glowing edges do not pass for a lit model.
int litBrightness(const ImageRGBA8& image, std::size_t pixel, const ShadeTerms& terms) {
  const std::uint8_t* p = &image.pixels[pixel * 4];
  int out = 0;
  for (int c = 0; c < 3; ++c) {
    const int emitted = int(std::lround(255.0f * std::clamp(terms.emissive[c], 0.0f, 1.0f)));
    out = std::max(out, int(p[c]) - emitted);
  }
  return out;
}

// The brightest lit channel of a tile's model; -1 where the tile shows no model.
int tileBrightest(const MeasuredTile& tile) {
  int brightest = -1;
  for (std::size_t i = 0; i < tile.terms.size(); ++i) {
    if (tile.terms[i])
      brightest = std::max(brightest, litBrightness(tile.frame, i, *tile.terms[i]));
  }
  return brightest;
}

// Tiles as the claims number them, each measured over the part of the slide it shows.
std::vector<MeasuredTile> measureTiles(HeadlessRenderer& renderer, const Slide& slide) {
  // Each tile's scene at its frame's size (above the caption's band); a grid's difference tile
  // is no scene.
  std::vector<std::pair<Scene, std::string>> scenes;
  std::vector<TileRect> shown;
  for (const SlideTile& tile : slideTiles(slide)) {
    if (tile.difference) continue;
    scenes.emplace_back(tile.scene,
                        slide.variants.empty() && !slide.split_right ? "the frame" : tile.label);
    shown.push_back({tile.shown.x - tile.frame.x, tile.shown.y - tile.frame.y, tile.shown.width,
                     tile.shown.height});
  }
  std::vector<MeasuredTile> out;
  for (std::size_t t = 0; t < scenes.size(); ++t) {
    MeasuredTile tile{scenes[t].second, scenes[t].first, renderer.render(scenes[t].first), {}};
    const std::vector<std::optional<SurfaceSample>> samples = renderer.probeSurfaces(tile.scene);
    const glm::mat4 view = tile.scene.camera.view();
    const int width = tile.scene.render.width;
    tile.terms.resize(samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const int x = int(i % std::size_t(width)), y = int(i / std::size_t(width));
      // A split's sides show only their part: a claim about a side is about what shows of it.
      const bool shows = shown[t].contains(x, y);
      if (samples[i] && shows) tile.terms[i] = explainShade(tile.scene, view, *samples[i]);
    }
    out.push_back(std::move(tile));
  }
  return out;
}

// A claim's map, read once per claim (not per pixel): a map of `render --show`, or distance:K
// (d of light K).
struct ClaimMap {
  int distance_of = -1;  // K of distance:K; -1: `spec`
  MapSpec spec;
};

ClaimMap claimMap(const std::string& map, const Scene& scene, const std::string& file) {
  ClaimMap out;
  if (map.rfind("distance:", 0) == 0) {
    out.distance_of = std::atoi(map.c_str() + 9);
    if (out.distance_of < 0 || out.distance_of >= int(scene.lights.size())) {
      throw Error(file, "claim map " + map + ": the scene has no lights[" +
                            std::to_string(out.distance_of) + "]");
    }
    return out;
  }
  out.spec = parseMapSpec(map);
  checkMapSpec(out.spec, scene, file);
  return out;
}

std::optional<float> claimValue(const ClaimMap& map, const ShadeTerms& terms) {
  if (map.distance_of >= 0) return terms.lights[std::size_t(map.distance_of)].distance;
  return mapValue(map.spec, terms);
}

int mapLight(const std::string& map) {
  const std::size_t colon = map.find(':');
  return colon == std::string::npos ? 0 : std::atoi(map.c_str() + colon + 1);
}

// A claim's region, read once per claim (not per pixel).
struct Region {
  enum class Kind { Model, Lit, Unlit, InsideCone, OutsideCone };
  Kind kind = Kind::Model;
  int light = -1;
};

// `lit_light`: the light of "lit" (the claim's map's).
Region parseRegion(const std::string& region, int lit_light) {
  if (region == "model") return {};
  if (region == "lit") return {Region::Kind::Lit, lit_light};
  const int k = std::atoi(region.c_str() + region.find(':') + 1);
  if (region.rfind("lit:", 0) == 0) return {Region::Kind::Lit, k};
  if (region.rfind("unlit:", 0) == 0) return {Region::Kind::Unlit, k};
  if (region.rfind("inside_cone:", 0) == 0) return {Region::Kind::InsideCone, k};
  return {Region::Kind::OutsideCone, k};
}

// Whether the pixel with these terms is in the region.
bool inRegion(const Region& region, const ShadeTerms& terms) {
  if (region.kind == Region::Kind::Model) return true;
  if (region.light < 0 || region.light >= int(terms.lights.size())) return false;
  const LightTerms& light = terms.lights[std::size_t(region.light)];
  switch (region.kind) {
    case Region::Kind::Lit: {
      const glm::vec3& c = light.contribution;
      return std::max({c.r, c.g, c.b}) >= 0.5f / 255.0f;  // adds half an 8-bit level or more
    }
    case Region::Kind::Unlit:
      return light.n_dot_l <= 0.0f;
    default: {
      const bool in_cone = light.spot && *light.spot > 0.0f;
      return (region.kind == Region::Kind::InsideCone) == in_cone;
    }
  }
}

std::string regionWords(const std::string& region, const std::string& map) {
  if (region == "model") return "on the model";
  if (region == "lit") return "on the part lit by lights[" + std::to_string(mapLight(map)) + "]";
  const std::string k = region.substr(region.find(':') + 1);
  if (region.rfind("lit:", 0) == 0) return "on the part lit by lights[" + k + "]";
  if (region.rfind("unlit:", 0) == 0) return "where N·L <= 0 for lights[" + k + "]";
  return (region.rfind("inside", 0) == 0 ? "inside" : "outside") +
         std::string(" the cone of lights[") + k + "]";
}

std::string quoted(const MeasuredTile& tile) { return "\"" + tile.label + "\""; }

std::string format(const char* pattern, double a, double b = 0, double c = 0, double d = 0) {
  char text[160];
  std::snprintf(text, sizeof text, pattern, a, b, c, d);
  return text;
}

ClaimResult check(const StepClaim& claim, const std::vector<MeasuredTile>& tiles,
                  const std::string& file) {
  ClaimResult result;
  switch (claim.kind) {
    case StepClaim::Kind::Brightest: {
      // One tile's, or every tile's: the dimmest of them must reach the level.
      int dimmest = 256;
      std::size_t which = 0;
      for (std::size_t t = 0; t < tiles.size(); ++t) {
        if (claim.a >= 0 && int(t) != claim.a) continue;
        const int brightest = tileBrightest(tiles[t]);
        if (brightest < dimmest) {
          dimmest = brightest;
          which = t;
        }
      }
      result.holds = dimmest >= claim.threshold;  // no model (-1): nothing shown
      if (claim.a >= 0 || tiles.size() == 1) {
        result.sentence =
            (claim.a >= 0 ? quoted(tiles[std::size_t(claim.a)]) : std::string("the slide")) +
            format(": the model's brightest lit channel is %.0f/255, claimed at least %.0f",
                   std::max(dimmest, 0), claim.threshold);
      } else {
        result.sentence =
            "every tile: the dimmest, " + quoted(tiles[which]) +
            format(", has its brightest lit channel at %.0f/255, claimed at least %.0f",
                   std::max(dimmest, 0), claim.threshold);
      }
      return result;
    }
    case StepClaim::Kind::Dim: {
      const int brightest = tileBrightest(tiles[std::size_t(claim.a)]);
      result.holds = brightest >= 0 && brightest < claim.threshold;
      result.sentence = quoted(tiles[std::size_t(claim.a)]) +
                        format(
                            " is dim by design: its brightest lit channel is %.0f/255, "
                            "claimed under %.0f",
                            std::max(brightest, 0), claim.threshold);
      return result;
    }
    case StepClaim::Kind::Brighter: {
      double mean[2] = {0, 0};
      bool shown[2] = {false, false};
      for (int side = 0; side < 2; ++side) {
        const MeasuredTile& tile = tiles[std::size_t(side == 0 ? claim.a : claim.b)];
        long sum = 0, count = 0;
        for (std::size_t i = 0; i < tile.terms.size(); ++i) {
          if (!tile.terms[i]) continue;
          sum += brightness(tile.frame, i);
          ++count;
        }
        mean[side] = count > 0 ? double(sum) / double(count) : 0.0;
        shown[side] = count > 0;
      }
      // A tile without the model in it is brighter or darker than nothing: the claim fails.
      result.holds = shown[0] && shown[1] && mean[0] > mean[1];
      result.sentence =
          quoted(tiles[std::size_t(claim.a)]) + " is brighter than " +
          quoted(tiles[std::size_t(claim.b)]) +
          format(": %.1f/255 against %.1f/255 on average over the model", mean[0], mean[1]);
      return result;
    }
    case StepClaim::Kind::MapRange: {
      const MeasuredTile& tile = tiles[std::size_t(claim.a)];
      float low = 0, high = 0;
      long count = 0;
      const int light = mapLight(claim.map);
      const ClaimMap map = claimMap(claim.map, tile.scene, file);
      const Region region = parseRegion(claim.region, light);
      for (const std::optional<ShadeTerms>& terms : tile.terms) {
        if (!terms || !inRegion(region, *terms)) continue;
        const std::optional<float> value = claimValue(map, *terms);
        if (!value) continue;
        low = count == 0 ? *value : std::min(low, *value);
        high = count == 0 ? *value : std::max(high, *value);
        ++count;
      }
      const std::string where =
          claim.map + " " + regionWords(claim.region, claim.map) + " of " + quoted(tile);
      if (count == 0) {
        result.sentence =
            where + ": no pixel is there, claimed " + format("%.3g to %.3g", claim.low, claim.high);
        return result;
      }
      // Within the range up to float rounding (1e-4 of the range's size, and at least 1e-5):
      // a value computed at the bound, R·V = 1 at a highlight's peak, is 1.0000001 on some
      // machines and sizes.
      const float slack = std::max(1e-5f, 1e-4f * float(claim.high - claim.low));
      result.holds = low >= claim.low - slack && high <= claim.high + slack;
      result.sentence = where + format(": %.3g to %.3g, claimed within %.3g to %.3g", low, high,
                                       claim.low, claim.high);
      return result;
    }
    case StepClaim::Kind::Differs:
    case StepClaim::Kind::Same: {
      const MeasuredTile& a = tiles[std::size_t(claim.a)];
      const MeasuredTile& b = tiles[std::size_t(claim.b)];
      int largest = 0;
      long count = 0;
      const std::size_t pixels = std::min(a.terms.size(), b.terms.size());
      const Region region = parseRegion(claim.region, -1);
      for (std::size_t i = 0; i < pixels; ++i) {
        // In the region as either frame's terms place it (a cone that moved, a light that
        // differs between the two).
        const bool in_a = a.terms[i] && inRegion(region, *a.terms[i]);
        const bool in_b = b.terms[i] && inRegion(region, *b.terms[i]);
        if (!in_a && !in_b) continue;
        ++count;
        for (int c = 0; c < 3; ++c) {
          largest = std::max(largest, std::abs(int(a.frame.pixels[i * 4 + std::size_t(c)]) -
                                               int(b.frame.pixels[i * 4 + std::size_t(c)])));
        }
      }
      const bool differs = claim.kind == StepClaim::Kind::Differs;
      result.holds =
          count > 0 && (differs ? largest >= claim.threshold : largest <= claim.threshold);
      result.sentence =
          quoted(a) + " and " + quoted(b) + " differ " + regionWords(claim.region, "") +
          (count == 0 ? std::string(": no pixel is there")
                      : format(" by up to %.0f/255, claimed ", largest) +
                            (differs ? "at least " : "at most ") + std::to_string(claim.threshold));
      return result;
    }
  }
  return result;
}

// What a step shows that no claim says, said beside its claims: a tile too dim for a projector
// (under kDimBelow, unless a "dim" claim says its caption means it), and a grid's difference
// tile's figure, the top of its scale, as differenceBetween makes it for the slide and the window
// from these same frames.
std::vector<ClaimResult> stepNotes(const LessonStep& step, const Slide& slide,
                                   const std::vector<MeasuredTile>& tiles) {
  std::vector<ClaimResult> notes;
  for (std::size_t t = 0; t < tiles.size(); ++t) {
    const bool said = std::any_of(step.claims.begin(), step.claims.end(), [&](const StepClaim& c) {
      return c.kind == StepClaim::Kind::Dim && c.a == int(t);
    });
    const int brightest = tileBrightest(tiles[t]);
    if (said || brightest < 0 || brightest >= kDimBelow) continue;
    ClaimResult note;
    note.verdict = ClaimResult::Verdict::Warns;
    note.sentence = quoted(tiles[t]) +
                    format(
                        ": its brightest lit channel is %.0f/255, under %.0f: dark on a "
                        "projector (brighter lights, or a caption that says so and a \"dim\" "
                        "claim)",
                        brightest, kDimBelow);
    notes.push_back(std::move(note));
  }
  if (slide.difference) {
    const auto [a, b] = *slide.difference;
    const DifferenceMap difference =
        differenceBetween(tiles[std::size_t(a)].frame, tiles[std::size_t(b)].frame);
    ClaimResult note;
    note.verdict = ClaimResult::Verdict::Shows;
    note.sentence = "the difference tile \"" +
                    differenceLabel(tiles[std::size_t(a)].label, tiles[std::size_t(b)].label) +
                    "\"" + ": up to " + std::to_string(difference.largest) +
                    "/255 over the whole tile, the top of its scale";
    notes.push_back(std::move(note));
  }
  return notes;
}

}  // namespace

std::vector<ClaimResult> checkLessonClaims(HeadlessRenderer& renderer, const Lesson& lesson,
                                           std::vector<Slide> slides, const RenderJob& job) {
  std::vector<ClaimResult> results;
  for (std::size_t i = 0; i < slides.size(); ++i) {
    const LessonStep& step = lesson.steps[i];
    const Slide slide = lessonSlide(lesson, int(i), std::move(slides[i]), job);
    const std::vector<MeasuredTile> tiles = measureTiles(renderer, slide);
    for (const StepClaim& claim : step.claims) {
      ClaimResult result = check(claim, tiles, lesson.path);
      result.step = int(i);
      results.push_back(std::move(result));
    }
    for (ClaimResult& note : stepNotes(step, slide, tiles)) {
      note.step = int(i);
      results.push_back(std::move(note));
    }
  }
  return results;
}

}  // namespace phong
