#include "headless/inspect.h"

#include <cmath>
#include <cstdio>
#include <map>

#include <nlohmann/json.hpp>

#include "headless/headless_renderer.h"
#include "image/grid_layout.h"
#include "load/load_input.h"
#include "scene/lesson.h"
#include "slide/lesson_slides.h"

namespace phong {
namespace {

using json = nlohmann::ordered_json;  // the fields in the documented order

json vec(const glm::vec3& v) { return json::array({v.x, v.y, v.z}); }

std::string text(const glm::vec3& v) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "(%.4f, %.4f, %.4f)", v.x, v.y, v.z);
  return buffer;
}

std::string number(float value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", double(value));
  return buffer;
}

// What is inspected: the scene drawn at the pixel, and where the pixel lies in that scene's
// frame (a lesson's grid tile or split side: its own frame).
struct Inspected {
  Scene scene;
  int x = 0, y = 0;  // in the scene's frame
  int slide_width = 0, slide_height = 0;
  std::string tile;  // the tile's label ("" a whole frame)
  std::map<std::string, ModelData> models;
};

void checkInside(const InspectJob& job, int width, int height) {
  if (job.x < 0 || job.y < 0 || job.x >= width || job.y >= height) {
    throw InspectBadUsage("--pixel", std::to_string(job.x) + " " + std::to_string(job.y) +
                                         " is outside the " + std::to_string(width) + "x" +
                                         std::to_string(height) + " image");
  }
}

// A scene file or model as `render` reads it (with the job's overrides).
Inspected inspectedScene(const InspectJob& job) {
  if (job.step > 0)
    throw InspectBadUsage("--step", "is for a lesson; " + job.input + " is not one");
  LoadedInput input = loadInput(job.input, job.load);
  Inspected out;
  out.scene = std::move(input.scene);
  applySceneOverrides(out.scene, job.overrides, job.input);
  if (job.width > 0) out.scene.render.width = job.width;
  if (job.height > 0) out.scene.render.height = job.height;
  if (job.lighting_model) out.scene.lighting_model = *job.lighting_model;
  out.slide_width = out.scene.render.width;
  out.slide_height = out.scene.render.height;
  checkInside(job, out.slide_width, out.slide_height);
  out.x = job.x;
  out.y = job.y;
  out.models.emplace(out.scene.mesh_path, std::move(input.model));
  return out;
}

// A lesson's step N as its slide shows it (docs/lessons.md): the tile of a grid or the side of
// a split under the pixel, at its own pixel.
Inspected inspectedStep(const InspectJob& job) {
  const Lesson lesson = loadLesson(job.input);
  const int steps = int(lesson.steps.size());
  if (job.step < 1 || job.step > steps) {
    throw InspectBadUsage("--step",
                          job.input + " is a lesson: give --step N, 1 to " + std::to_string(steps) +
                              (job.step == 0 ? "" : " (not " + std::to_string(job.step) + ")"));
  }
  Inspected out;
  std::vector<Slide> slides = loadLessonSlides(
      lesson, out.models, job.load, job.code ? StepCodeNeed::Required : StepCodeNeed::Optional);
  RenderJob as_rendered;  // the slide as `render` draws it under the same options
  as_rendered.width = job.width;
  as_rendered.height = job.height;
  as_rendered.lighting_model = job.lighting_model;
  as_rendered.overrides = job.overrides;
  as_rendered.captions = job.captions;  // a grid then lies above the caption's band
  as_rendered.code = job.code;          // and the frame beside the step's code
  const Slide slide =
      lessonSlide(lesson, job.step - 1, std::move(slides[std::size_t(job.step - 1)]), as_rendered);
  out.slide_width = slideWidth(slide);
  out.slide_height = slide.scene.render.height;
  checkInside(job, out.slide_width, out.slide_height);
  if (job.x >= slide.scene.render.width) {
    throw InspectBadUsage("--pixel", std::to_string(job.x) + " " + std::to_string(job.y) +
                                         " lies in the code column of step " +
                                         std::to_string(job.step) + ": nothing to inspect there");
  }
  out.x = job.x;
  out.y = job.y;
  const std::vector<SlideTile> tiles = slideTiles(slide);
  std::vector<TileRect> shown;
  for (const SlideTile& tile : tiles) shown.push_back(tile.shown);
  const int tile = tileAt(shown, job.x, job.y);
  if (tile < 0 || tiles[std::size_t(tile)].difference) {
    const char* where = job.y >= gridHeight(slide) ? " lies in the caption's band"
                        : tile < 0                 ? " lies between the tiles"
                                                   : " lies on the difference map";
    throw InspectBadUsage("--pixel", std::to_string(job.x) + " " + std::to_string(job.y) + where +
                                         " of step " + std::to_string(job.step) +
                                         ": nothing to inspect there");
  }
  const SlideTile& picked = tiles[std::size_t(tile)];
  out.scene = picked.scene;
  out.tile = picked.label;
  out.x = job.x - picked.frame.x;
  out.y = job.y - picked.frame.y;
  return out;
}

}  // namespace

PixelReport inspectPixel(const InspectJob& job) {
  PixelReport report;
  report.x = job.x;
  report.y = job.y;
  Inspected inspected = isLessonFile(job.input) ? inspectedStep(job) : inspectedScene(job);
  Scene& scene = inspected.scene;
  if (job.map) checkMapSpec(*job.map, scene, job.input);
  report.slide_width = inspected.slide_width;
  report.slide_height = inspected.slide_height;
  report.tile = inspected.tile;
  report.tile_x = inspected.x;
  report.tile_y = inspected.y;
  HeadlessRenderer renderer(scene.render.width, scene.render.height, job.headless);
  for (auto& [path, model] : inspected.models) renderer.adoptModel(path, std::move(model));
  const ImageRGBA8 frame = renderer.render(scene);
  const std::uint8_t* pixel = frame.pixel(inspected.x, inspected.y);
  report.rendered_8bit = {pixel[0], pixel[1], pixel[2]};
  const std::optional<SurfaceSample> sample =
      renderer.probeSurface(scene, inspected.x, inspected.y);
  report.scene = scene;
  if (!sample) return report;
  report.surface = true;
  const glm::mat4 view = scene.camera.view();
  report.terms = explainShade(scene, view, *sample);
  report.position_world = glm::vec3(glm::inverse(view) * glm::vec4(sample->position_eye, 1.0f));
  report.reference_8bit = eightBitColour(report.terms.encoded);
  if (job.map) {
    report.map = job.map;
    report.map_value = mapValue(*job.map, report.terms);
    report.map_8bit = eightBitColour(mapColour(*job.map, report.terms));
  }
  return report;
}

std::string formatPixelReport(const PixelReport& r) {
  std::string out = "pixel (" + std::to_string(r.x) + ", " + std::to_string(r.y) + ") of " +
                    std::to_string(r.slide_width) + "x" + std::to_string(r.slide_height) + ", ";
  if (!r.tile.empty()) {
    // A tile or a split's side: which one, and the pixel in its own frame.
    out += "tile \"" + r.tile + "\" (its pixel (" + std::to_string(r.tile_x) + ", " +
           std::to_string(r.tile_y) + ") of " + std::to_string(r.scene.render.width) + "x" +
           std::to_string(r.scene.render.height) + "), ";
  }
  out += std::string(toString(r.scene.lighting_model)) + " model\n";
  const auto rgb8 = [](const std::array<int, 3>& c) {
    return "(" + std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " + std::to_string(c[2]) +
           ")";
  };
  if (!r.surface) {
    return out + "background: no surface here; rendered " + rgb8(r.rendered_8bit) + "\n";
  }
  const ShadeTerms& t = r.terms;
  out += "  P world      " + text(r.position_world) + "\n";
  out += "  P eye        " + text(t.p_eye) + "\n";
  out += "  N eye        " + text(t.n_eye) + "\n";
  out += "  V eye        " + text(t.v_eye) + "\n";
  for (const LightTerms& l : t.lights) {
    const Light& light = r.scene.lights[std::size_t(l.index)];
    out += "lights[" + std::to_string(l.index) + "] " + toString(l.type) +
           (light.name.empty() ? "" : " \"" + light.name + "\"") + (l.enabled ? "" : " (off)") +
           "\n";
    out += "  L eye        " + text(l.l_eye) + "\n";
    if (l.distance) {
      out += "  d            " + number(*l.distance) + "\n";
      out += "  f_att        " + number(l.attenuation) + " = 1/(" + number(l.attenuation_c.x) +
             " + " + number(l.attenuation_c.y) + "·d + " + number(l.attenuation_c.z) + "·d²)\n";
    }
    if (l.spot) {
      out += "  s            " + number(*l.spot) + " (ε = " + number(light.cutoff_deg) +
             "°, n = " + number(light.exponent) + ")\n";
    }
    const char* n_dot_l_note = !l.lambert          ? " (not used: the report's spot adds Il·Kd)"
                               : !l.clamps_n_dot_l ? " (not clamped: the report's code)"
                               : l.n_dot_l < 0     ? " (clamped to 0)"
                                                   : "";
    out += "  N·L          " + number(l.n_dot_l) + n_dot_l_note + "\n";
    if (l.blinn) {
      out += "  H eye        " + text(l.h_eye) + "  normalize(L + V)\n";
      out += "  N·H          " + number(l.n_dot_h) + ", (N·H)^α = " + number(l.specular_power) +
             " (Blinn-Phong)\n";
    } else {
      out += "  R eye        " + text(l.r_eye) + "\n";
      out +=
          "  R·V          " + number(l.r_dot_v) + ", (R·V)^α = " + number(l.specular_power) + "\n";
    }
    out += "  diffuse      " + text(l.diffuse) +
           (!l.lambert         ? "  Il·Kd\n"
            : l.clamps_n_dot_l ? "  Il·Kd·max(N·L, 0)\n"
                               : "  Il·Kd·N·L\n");
    out += "  specular     " + text(l.specular) + "  Is·Ks·(R·V)^α\n";
    out += "  contribution " + text(l.contribution) + "  f_att·s·(diffuse + specular)\n";
  }
  out += "ambient        " + text(t.ambient) + "  Ia·Ka\n";
  out += "emissive       " + text(t.emissive) + "  Ke\n";
  if (t.gouraud) {
    // The lights above are Phong's at P; Gouraud's sum is made at the triangle's corners.
    out += t.gouraud->from_triangle
               ? "gouraud: the sum at the triangle's vertices, weighted by P's place in it (the\n"
                 "  lines above are Phong's at P, for comparison)\n"
               : "gouraud: no triangle known here: P stands for its three vertices\n";
    for (std::size_t k = 0; k < 3; ++k) {
      const GouraudVertex& v = t.gouraud->vertices[k];
      out += "  vertex " + std::to_string(k) + "     P eye " + text(v.vertex.position_eye) +
             ", weight " + number(t.gouraud->barycentric[int(k)]) + "\n";
      out += "    light      " + text(v.diffuse_light) + "  Ia + Σ f_att·s·Il·max(N·L, 0)\n";
      out += "    specular   " + text(v.specular_light) + "  Σ f_att·s·Is·Ks·(R·V)^α\n";
    }
    out += "  light at P   " + text(t.gouraud->diffuse_light) + "  Σ weight · light\n";
    out += "  specular at P " + text(t.gouraud->specular_light) + "\n";
    out += "sum            " + text(t.sum) + "  Ke + Kd·(light at P) + (specular at P)\n";
  } else {
    out += "sum            " + text(t.sum) + "\n";
  }
  out += "clamped        " + text(t.clamped) + "\n";
  out += "reference 8-bit " + rgb8(r.reference_8bit) + "\n";
  out += "rendered 8-bit  " + rgb8(r.rendered_8bit) + " (the GPU's pixel)\n";
  int most = 0;
  for (int c = 0; c < 3; ++c)
    most = std::max(most, std::abs(r.rendered_8bit[c] - r.reference_8bit[c]));
  out += "difference      " + std::to_string(most) + "/255 at most\n";
  if (r.map) {
    out += "map " + r.map->text + "  ";
    if (r.map_value) {
      const auto range = mapRange(*r.map);
      out += number(*r.map_value) + " in [" + number(range->first) + ", " + number(range->second) +
             "] -> ";
    }
    out += rgb8(r.map_8bit) + "\n";
  }
  return out;
}

std::string formatPixelReportJson(const PixelReport& r) {
  json out = {{"pixel", {r.x, r.y}},
              {"surface", r.surface},
              {"lighting_model", toString(r.scene.lighting_model)}};
  if (!r.tile.empty()) {
    out["tile"] = {{"label", r.tile},
                   {"pixel", {r.tile_x, r.tile_y}},
                   {"size", {r.scene.render.width, r.scene.render.height}}};
  }
  if (r.surface) {
    const ShadeTerms& t = r.terms;
    out["position_world"] = vec(r.position_world);
    out["position_eye"] = vec(t.p_eye);
    out["normal_eye"] = vec(t.n_eye);
    out["view_eye"] = vec(t.v_eye);
    json lights = json::array();
    for (const LightTerms& l : t.lights) {
      lights.push_back({{"index", l.index},
                        {"type", toString(l.type)},
                        {"enabled", l.enabled},
                        {"L_eye", vec(l.l_eye)},
                        {"distance", l.distance ? json(*l.distance) : json(nullptr)},
                        {"attenuation_c", vec(l.attenuation_c)},
                        {"attenuation", l.attenuation},
                        {"spot", l.spot ? json(*l.spot) : json(nullptr)},
                        {"cos_theta", l.cos_theta ? json(*l.cos_theta) : json(nullptr)},
                        {"n_dot_l", l.n_dot_l},
                        {"n_dot_l_clamped", l.clamps_n_dot_l},
                        {"lambert", l.lambert},
                        {"R_eye", vec(l.r_eye)},
                        {"r_dot_v", l.r_dot_v},
                        {"H_eye", vec(l.h_eye)},
                        {"n_dot_h", l.n_dot_h},
                        {"blinn", l.blinn},
                        {"specular_power", l.specular_power},
                        {"diffuse", vec(l.diffuse)},
                        {"specular", vec(l.specular)},
                        {"contribution", vec(l.contribution)}});
    }
    out["lights"] = lights;
    out["ambient"] = vec(t.ambient);
    out["emissive"] = vec(t.emissive);
    if (t.gouraud) {
      json vertices = json::array();
      for (std::size_t k = 0; k < 3; ++k) {
        const GouraudVertex& v = t.gouraud->vertices[k];
        vertices.push_back({{"position_eye", vec(v.vertex.position_eye)},
                            {"normal_eye", vec(v.vertex.normal_eye)},
                            {"weight", t.gouraud->barycentric[int(k)]},
                            {"diffuse_light", vec(v.diffuse_light)},
                            {"specular_light", vec(v.specular_light)}});
      }
      out["gouraud"] = {{"vertices", vertices},
                        {"diffuse_light", vec(t.gouraud->diffuse_light)},
                        {"specular_light", vec(t.gouraud->specular_light)}};
    }
    out["sum"] = vec(t.sum);
    out["clamped"] = vec(t.clamped);
    out["reference_8bit"] = r.reference_8bit;
    if (r.map) {
      const auto range = mapRange(*r.map);
      out["map"] = {{"name", r.map->text},
                    {"value", r.map_value ? json(*r.map_value) : json(nullptr)},
                    {"range", range ? json::array({range->first, range->second}) : json(nullptr)},
                    {"colour_8bit", r.map_8bit}};
    }
  }
  out["rendered_8bit"] = r.rendered_8bit;
  return out.dump() + "\n";
}

}  // namespace phong
