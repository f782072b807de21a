#include "headless/inspect.h"

#include <cmath>
#include <cstdio>
#include <map>

#include <nlohmann/json.hpp>

#include "headless/headless_renderer.h"
#include "load/lesson_input.h"
#include "load/load_input.h"
#include "scene/lesson.h"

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

// The scene inspected: a scene file or model as `render` reads it, or a lesson's step N as its
// slide shows it (docs/lessons.md).
LoadedInput loadInspected(const InspectJob& job) {
  if (!isLessonFile(job.input)) {
    if (job.step > 0)
      throw InspectBadUsage("--step", "is for a lesson; " + job.input + " is not one");
    return loadInput(job.input, job.load);
  }
  const Lesson lesson = loadLesson(job.input);
  const int steps = int(lesson.steps.size());
  if (job.step < 1 || job.step > steps) {
    throw InspectBadUsage("--step",
                          job.input + " is a lesson: give --step N, 1 to " + std::to_string(steps) +
                              (job.step == 0 ? "" : " (not " + std::to_string(job.step) + ")"));
  }
  std::map<std::string, ModelData> models;
  std::vector<LessonSlide> slides = loadLessonSlides(lesson, models, job.load);
  LoadedInput out;
  out.scene = std::move(slides[std::size_t(job.step - 1)].scene);
  out.model = std::move(models.at(out.scene.mesh_path));
  return out;
}

}  // namespace

PixelReport inspectPixel(const InspectJob& job) {
  PixelReport report;
  report.x = job.x;
  report.y = job.y;
  LoadedInput input = loadInspected(job);
  Scene& scene = input.scene;
  applySceneOverrides(scene, job.overrides, job.input);
  if (job.width > 0) scene.render.width = job.width;
  if (job.height > 0) scene.render.height = job.height;
  if (job.lighting_model) scene.lighting_model = *job.lighting_model;
  if (job.map) checkMapSpec(*job.map, scene, job.input);
  if (job.x < 0 || job.y < 0 || job.x >= scene.render.width || job.y >= scene.render.height) {
    throw InspectBadUsage("--pixel", std::to_string(job.x) + " " + std::to_string(job.y) +
                                         " is outside the " + std::to_string(scene.render.width) +
                                         "x" + std::to_string(scene.render.height) + " image");
  }
  HeadlessRenderer renderer(scene.render.width, scene.render.height, job.headless);
  renderer.adoptModel(scene.mesh_path, std::move(input.model));
  const ImageRGBA8 frame = renderer.render(scene);
  const std::uint8_t* pixel = frame.pixel(job.x, job.y);
  report.rendered_8bit = {pixel[0], pixel[1], pixel[2]};
  const std::optional<SurfaceSample> sample = renderer.probeSurface(scene, job.x, job.y);
  report.scene = scene;
  if (!sample) return report;
  report.surface = true;
  const glm::mat4 view = scene.camera.view();
  report.terms = explainShade(scene, view, *sample);
  report.position_world = glm::vec3(glm::inverse(view) * glm::vec4(sample->position_eye, 1.0f));
  report.reference_8bit = eightBitColour(report.terms.clamped);
  if (job.map) {
    report.map = job.map;
    report.map_value = mapValue(*job.map, report.terms);
    report.map_8bit = eightBitColour(mapColour(*job.map, report.terms));
  }
  return report;
}

std::string formatPixelReport(const PixelReport& r) {
  std::string out = "pixel (" + std::to_string(r.x) + ", " + std::to_string(r.y) + ") of " +
                    std::to_string(r.scene.render.width) + "x" +
                    std::to_string(r.scene.render.height) + ", " +
                    toString(r.scene.lighting_model) + " model\n";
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
    out += "  R eye        " + text(l.r_eye) + "\n";
    out += "  R·V          " + number(l.r_dot_v) + ", (R·V)^α = " + number(l.specular_power) + "\n";
    out += "  diffuse      " + text(l.diffuse) +
           (!l.lambert         ? "  Il·Kd\n"
            : l.clamps_n_dot_l ? "  Il·Kd·max(N·L, 0)\n"
                               : "  Il·Kd·N·L\n");
    out += "  specular     " + text(l.specular) + "  Is·Ks·(R·V)^α\n";
    out += "  contribution " + text(l.contribution) + "  f_att·s·(diffuse + specular)\n";
  }
  out += "ambient        " + text(t.ambient) + "  Ia·Ka\n";
  out += "emissive       " + text(t.emissive) + "  Ke\n";
  out += "sum            " + text(t.sum) + "\n";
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
                        {"specular_power", l.specular_power},
                        {"diffuse", vec(l.diffuse)},
                        {"specular", vec(l.specular)},
                        {"contribution", vec(l.contribution)}});
    }
    out["lights"] = lights;
    out["ambient"] = vec(t.ambient);
    out["emissive"] = vec(t.emissive);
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
