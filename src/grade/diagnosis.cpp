#include "grade/diagnosis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <glm/glm.hpp>

#include "image/image_diff.h"
#include "shading/phong_reference.h"

namespace phong {
namespace {

std::string listed(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == words.size() ? " and " : ", ") + words[i];
  }
  return out;
}

// Where a spot light's lone draw differs: inside its cone, outside it, or both (bit 1, bit 2),
// as the CPU reference places each differing pixel's surface point.
int whereInCone(CaseDrawer& reference, const Scene& scene, std::size_t light,
                const ImageRGBA8& expected, const ImageRGBA8& actual, int tolerance) {
  const std::vector<std::optional<SurfaceSample>> samples = reference.probe(scene);
  const glm::mat4 view = scene.camera.view();
  const float cos_cutoff = std::cos(glm::radians(scene.lights[light].cutoff_deg));
  int where = 0;
  for (int y = 0; y < expected.height; ++y) {
    for (int x = 0; x < expected.width; ++x) {
      if (maxChannelDifference(expected.pixel(x, y), actual.pixel(x, y)) <= tolerance) continue;
      const std::optional<SurfaceSample>& sample = samples[std::size_t(y * expected.width + x)];
      if (!sample) continue;  // the student drew over the background: no cone to speak of
      const LightTerms terms = explainShade(scene, view, *sample).lights[light];  // a copy
      where |= terms.cos_theta && *terms.cos_theta >= cos_cutoff ? 1 : 2;
    }
  }
  return where;
}

float luminance(const std::uint8_t* p) { return float(p[0]) + float(p[1]) + float(p[2]); }

// How a term's lone draw differs where it is seen: the student's value over the expected one,
// pixel by pixel, and for the specular term its highlight's place, size and peak.
struct TermShape {
  std::vector<float> ratios;  // actual / expected, where the expected term is bright enough
  int highlights = 0;         // specular draws compared, whose expected highlight shows
  double offset = 0, area = 0, peak = 0;  // summed over them: pixels apart, area and peak ratios
  int missing = 0, extra = 0;             // draws where only one of the two has a highlight
};

struct Highlight {
  float peak = 0;
  int x = 0, y = 0;
  int area = 0;  // pixels at half its peak or more
};

Highlight highlightOf(const ImageRGBA8& image) {
  Highlight h;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const float l = luminance(image.pixel(x, y));
      if (l > h.peak) h = {l, x, y, 0};
    }
  }
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) h.area += luminance(image.pixel(x, y)) >= 0.5f * h.peak;
  }
  return h;
}

void measureTerm(const ImageRGBA8& expected, const ImageRGBA8& actual, bool specular,
                 TermShape& shape) {
  constexpr float kSeen = 24.0f;  // of 765: dimmer than this, a ratio is mostly rounding
  for (int y = 0; y < expected.height; ++y) {
    for (int x = 0; x < expected.width; ++x) {
      const float e = luminance(expected.pixel(x, y));
      if (e >= kSeen) shape.ratios.push_back(luminance(actual.pixel(x, y)) / e);
    }
  }
  if (!specular) return;
  const Highlight e = highlightOf(expected), a = highlightOf(actual);
  if (e.peak < kSeen && a.peak < kSeen) return;
  if (a.peak < kSeen) {
    ++shape.missing;
    return;
  }
  if (e.peak < kSeen) {
    ++shape.extra;
    return;
  }
  ++shape.highlights;
  shape.offset += std::hypot(double(a.x - e.x), double(a.y - e.y));
  shape.area += double(a.area) / double(std::max(e.area, 1));
  shape.peak += double(a.peak) / double(e.peak);
}

std::string twoFigures(double v) {
  char text[32];
  std::snprintf(text, sizeof text, v >= 10 ? "%.0f" : "%.2g", v);
  return text;
}

// "the spot lights' specular term is about 2.9 times the expected throughout" where every seen
// pixel's ratio is about the same (a factor too many or too few); and the highlight's place, size
// and peak.
std::string describeShape(const std::string& whose, const char* term, TermShape& shape) {
  std::vector<std::string> said;
  if (shape.ratios.size() >= 20) {
    std::sort(shape.ratios.begin(), shape.ratios.end());
    const float q1 = shape.ratios[shape.ratios.size() / 4];
    const float median = shape.ratios[shape.ratios.size() / 2];
    const float q3 = shape.ratios[shape.ratios.size() * 3 / 4];
    if (median > 0.02f && (q3 - q1) / median < 0.25f && std::abs(median - 1.0f) > 0.08f) {
      said.push_back(whose + term + " term is about " + twoFigures(median) +
                     " times the expected throughout (a factor too many or too few)");
    }
  }
  if (shape.missing > 0 && shape.highlights == 0) {
    said.push_back(whose + "highlight is missing");
  } else if (shape.extra > 0 && shape.highlights == 0) {
    said.push_back("there is a highlight where " + whose + "term has none");
  } else if (shape.highlights > 0) {
    const double n = shape.highlights, offset = shape.offset / n, area = shape.area / n,
                 peak = shape.peak / n;
    std::string h = whose + "highlight";
    std::vector<std::string> how;
    if (offset > 2.0) how.push_back("sits " + twoFigures(offset) + " px from where it should");
    if (area < 0.8)
      how.push_back("is narrower (" + twoFigures(area) + " of its area: a larger α?)");
    if (area > 1.25)
      how.push_back("is wider (" + twoFigures(area) + " times its area: a smaller α?)");
    if (peak < 0.85) how.push_back("is dimmer at its peak (" + twoFigures(peak) + " of it)");
    if (peak > 1.15) how.push_back("is brighter at its peak (" + twoFigures(peak) + " times it)");
    for (std::size_t i = 0; i < how.size(); ++i) h += (i == 0 ? " " : ", ") + how[i];
    if (!how.empty()) said.push_back(h);
  }
  return listed(said);
}

}  // namespace

void explainWorstPixel(CaseDrawer& reference, const Scene& scene, WorstPixel& worst) {
  PixelReport& r = worst.breakdown;
  r.x = worst.x;
  r.y = worst.y;
  r.scene = scene;
  r.slide_width = scene.render.width;  // the case's frame is the whole image graded
  r.slide_height = scene.render.height;
  r.rendered_8bit = worst.expected;
  const std::optional<SurfaceSample> sample =
      reference.probe(scene)[std::size_t(worst.y * scene.render.width + worst.x)];
  if (!sample) return;
  r.surface = true;
  const glm::mat4 view = scene.camera.view();
  r.terms = explainShade(scene, view, *sample);
  r.position_world = glm::vec3(glm::inverse(view) * glm::vec4(sample->position_eye, 1.0f));
  r.reference_8bit = eightBitColour(r.terms.encoded);
}

void drawWorstPixelTerms(CaseDrawer& reference, CaseDrawer& student, const Scene& scene,
                         WorstPixel& worst) {
  const auto add = [&](const std::string& what, const Scene& alone) {
    const ImageRGBA8 expected = reference.draw(alone), yours = student.draw(alone);
    TermAtPixel t;
    t.what = what;
    for (int c = 0; c < 3; ++c) {
      t.expected[std::size_t(c)] = expected.pixel(worst.x, worst.y)[c];
      t.yours[std::size_t(c)] = yours.pixel(worst.x, worst.y)[c];
    }
    worst.terms.push_back(t);
  };
  if (scene.terms.ambient || scene.terms.emissive) {
    Scene unlit = scene;
    for (Light& light : unlit.lights) light.enabled = false;
    for (const bool ambient : {true, false}) {
      if (!(ambient ? scene.terms.ambient : scene.terms.emissive)) continue;
      unlit.terms = Terms{ambient, false, false, !ambient};
      add(ambient ? "ambient" : "emissive", unlit);
    }
  }
  for (std::size_t k = 0; k < scene.lights.size(); ++k) {
    if (!scene.lights[k].enabled) continue;
    Scene one = scene;
    for (std::size_t j = 0; j < one.lights.size(); ++j) one.lights[j].enabled = j == k;
    const std::string light =
        "lights[" + std::to_string(k) + "] " + toString(scene.lights[k].type) +
        (scene.lights[k].name.empty() ? "" : " \"" + scene.lights[k].name + "\"");
    for (const bool diffuse : {true, false}) {
      if (!(diffuse ? scene.terms.diffuse : scene.terms.specular)) continue;
      one.terms = Terms{false, diffuse, !diffuse, false};
      add(light + (diffuse ? " diffuse" : " specular"), one);
    }
  }
}

std::string isolateDifference(CaseDrawer& reference, CaseDrawer& student,
                              const std::vector<Scene>& scenes,
                              const std::vector<std::size_t>& failing, int tolerance,
                              double max_bad_percent) {
  // [type][term]: 0 not seen, 1 matches, 2 differs. Terms: diffuse, specular; and the two that
  // need no light (ambient, emissive) under "no light".
  enum Term { kDiffuse, kSpecular, kAmbient, kEmissive, kTerms };
  int seen[3][kTerms] = {};
  bool unlit_seen[kTerms] = {}, unlit_differs[kTerms] = {};
  int spot_where = 0;      // whereInCone's bits, over every spot draw that differs
  TermShape shapes[3][2];  // [type][diffuse, specular]: how the draws that differ differ
  for (std::size_t i : failing) {
    const Scene& base = scenes[i];
    for (int term : {kAmbient, kEmissive}) {
      if (!(term == kAmbient ? base.terms.ambient : base.terms.emissive)) continue;
      Scene scene = base;
      for (Light& light : scene.lights) light.enabled = false;
      scene.terms = Terms{term == kAmbient, false, false, term == kEmissive};
      const ImageRGBA8 expected = reference.draw(scene), actual = student.draw(scene);
      unlit_seen[term] = true;
      unlit_differs[term] = unlit_differs[term] ||
                            !compareImages(expected, actual, tolerance).passes(max_bad_percent);
    }
    for (std::size_t k = 0; k < base.lights.size(); ++k) {
      if (!base.lights[k].enabled) continue;
      for (int term : {kDiffuse, kSpecular}) {
        if (!(term == kDiffuse ? base.terms.diffuse : base.terms.specular)) continue;
        Scene scene = base;
        for (std::size_t j = 0; j < scene.lights.size(); ++j) scene.lights[j].enabled = j == k;
        scene.terms = Terms{false, term == kDiffuse, term == kSpecular, false};
        const ImageRGBA8 expected = reference.draw(scene), actual = student.draw(scene);
        const bool differs = !compareImages(expected, actual, tolerance).passes(max_bad_percent);
        int& cell = seen[int(base.lights[k].type)][term];
        cell = std::max(cell, differs ? 2 : 1);
        if (differs && base.lights[k].type == LightType::Spot) {
          spot_where |= whereInCone(reference, scene, k, expected, actual, tolerance);
        }
        if (differs) {
          measureTerm(expected, actual, term == kSpecular, shapes[int(base.lights[k].type)][term]);
        }
      }
    }
  }
  const char* type_names[] = {"point", "directional", "spot"};
  const char* term_names[] = {"diffuse", "specular", "ambient", "emissive"};
  std::vector<std::string> differing_types, matching_types, differing_terms, matching_terms;
  for (int type = 0; type < 3; ++type) {
    bool any = false, bad = false;
    for (int term : {kDiffuse, kSpecular}) {
      any = any || seen[type][term] != 0;
      bad = bad || seen[type][term] == 2;
    }
    if (any) (bad ? differing_types : matching_types).push_back(type_names[type]);
  }
  for (int term : {kDiffuse, kSpecular}) {
    bool any = false, bad = false;
    for (int type = 0; type < 3; ++type) {
      any = any || seen[type][term] != 0;
      bad = bad || seen[type][term] == 2;
    }
    if (any) (bad ? differing_terms : matching_terms).push_back(term_names[term]);
  }
  for (int term : {kAmbient, kEmissive}) {
    if (unlit_seen[term]) {
      (unlit_differs[term] ? differing_terms : matching_terms).push_back(term_names[term]);
    }
  }
  if (differing_types.empty() && differing_terms.empty()) {
    return "each light and each term alone matches: the difference is in how they add up";
  }
  const char* cone = spot_where == 1   ? "inside the cone"
                     : spot_where == 2 ? "outside the cone"
                                       : "inside and outside the cone";
  const bool only_spots = differing_types.size() == 1 && differing_types[0] == "spot";
  std::string out;
  if (!differing_types.empty()) {
    out += (matching_types.empty() ? "" : "only ") + listed(differing_types) + " lights differ";
    if (spot_where != 0 && !only_spots) out += std::string(" (the spots ") + cone + ")";
  }
  if (!differing_terms.empty()) {
    out += std::string(out.empty() ? "the " : ", in the ") + listed(differing_terms) +
           (differing_terms.size() == 1 ? " term" : " terms") + (out.empty() ? " differs" : "");
  }
  if (spot_where != 0 && only_spots) out += std::string(", ") + cone;
  std::vector<std::string> matching;
  if (!matching_types.empty()) matching.push_back(listed(matching_types) + " lights");
  if (!matching_terms.empty()) {
    matching.push_back("the " + listed(matching_terms) +
                       (matching_terms.size() == 1 ? " term" : " terms"));
  }
  if (!matching.empty()) out += "; " + listed(matching) + " match";
  // How each term differs, over every light type that differs in it (named where one does).
  for (int term : {kDiffuse, kSpecular}) {
    TermShape pooled;
    std::vector<std::string> types;
    for (int type = 0; type < 3; ++type) {
      const TermShape& t = shapes[type][term];
      if (t.ratios.empty() && t.highlights + t.missing + t.extra == 0) continue;
      types.push_back(type_names[type]);
      pooled.ratios.insert(pooled.ratios.end(), t.ratios.begin(), t.ratios.end());
      pooled.highlights += t.highlights;
      pooled.offset += t.offset;
      pooled.area += t.area;
      pooled.peak += t.peak;
      pooled.missing += t.missing;
      pooled.extra += t.extra;
    }
    const std::string whose = types.size() == 1 ? "the " + types[0] + " lights' " : "the ";
    const std::string shape = describeShape(whose, term_names[term], pooled);
    if (!shape.empty()) out += "; " + shape;
  }
  return out;
}

}  // namespace phong
