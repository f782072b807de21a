#include "grade/diagnosis.h"

#include <algorithm>
#include <cmath>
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

std::string isolateDifference(CaseDrawer& reference, CaseDrawer& student,
                              const std::vector<Scene>& scenes,
                              const std::vector<std::size_t>& failing, int tolerance,
                              double max_bad_percent) {
  // [type][term]: 0 not seen, 1 matches, 2 differs. Terms: diffuse, specular; and the two that
  // need no light (ambient, emissive) under "no light".
  enum Term { kDiffuse, kSpecular, kAmbient, kEmissive, kTerms };
  int seen[3][kTerms] = {};
  bool unlit_seen[kTerms] = {}, unlit_differs[kTerms] = {};
  int spot_where = 0;  // whereInCone's bits, over every spot draw that differs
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
  return out;
}

}  // namespace phong
