#include "shading/false_colour.h"

#include <cstdio>

#include <algorithm>
#include <cmath>

#include "util/error.h"
#include "util/text.h"

namespace phong {
namespace {

const LightTerms& lightOf(const MapSpec& spec, const ShadeTerms& terms) {
  return terms.lights.at(std::size_t(spec.light));
}

}  // namespace

MapSpec parseMapSpec(const std::string& text) {
  MapSpec spec;
  spec.text = text;
  const std::size_t colon = text.find(':');
  const std::string name = text.substr(0, colon);
  const std::string argument = colon == std::string::npos ? "" : text.substr(colon + 1);
  const auto lightIndex = [&](bool required) {
    if (argument.empty()) {
      if (required)
        throw Error("false-colour map " + printable(text), "needs a light, as " + name + ":K");
      return 0;
    }
    if (argument.size() > 3 || argument.find_first_not_of("0123456789") != std::string::npos) {
      throw Error("false-colour map " + printable(text), "the light must be a number");
    }
    return std::stoi(argument);
  };
  if (name == "n_dot_l") {
    spec.kind = MapSpec::Kind::NdotL;
    spec.light = lightIndex(false);
  } else if (name == "attenuation") {
    spec.kind = MapSpec::Kind::Attenuation;
    spec.light = lightIndex(false);
  } else if (name == "spot") {
    spec.kind = MapSpec::Kind::Spot;
    spec.light = lightIndex(false);
  } else if (name == "r_dot_v") {
    spec.kind = MapSpec::Kind::RdotV;
    spec.light = lightIndex(false);
  } else if (name == "light") {
    spec.kind = MapSpec::Kind::Light;
    spec.light = lightIndex(true);
  } else if (name == "term") {
    spec.kind = MapSpec::Kind::Term;
    spec.term = argument;
    if (argument != "ambient" && argument != "diffuse" && argument != "specular" &&
        argument != "emissive") {
      throw Error("false-colour map " + printable(text),
                  "the term is ambient, diffuse, specular or emissive");
    }
  } else if (name == "normals" && argument.empty()) {
    spec.kind = MapSpec::Kind::Normals;
  } else {
    throw Error("false-colour map " + printable(text),
                "must be n_dot_l, attenuation, spot, r_dot_v (each [:K]), light:K, term:T or "
                "normals");
  }
  return spec;
}

void checkMapSpec(const MapSpec& spec, const Scene& scene, const std::string& file) {
  if (spec.kind == MapSpec::Kind::Normals || spec.kind == MapSpec::Kind::Term) return;
  if (spec.light >= int(scene.lights.size())) {
    throw Error(file, "false-colour map " + spec.text + ": the scene has " +
                          std::to_string(scene.lights.size()) + " lights");
  }
  if (spec.kind == MapSpec::Kind::Spot &&
      scene.lights[std::size_t(spec.light)].type != LightType::Spot) {
    throw Error(file, "false-colour map " + spec.text + ": lights[" + std::to_string(spec.light) +
                          "] is a " + toString(scene.lights[std::size_t(spec.light)].type) +
                          " light, which has no spot factor");
  }
}

std::optional<float> mapValue(const MapSpec& spec, const ShadeTerms& terms) {
  switch (spec.kind) {
    case MapSpec::Kind::NdotL:
      return lightOf(spec, terms).n_dot_l;
    case MapSpec::Kind::Attenuation:
      return lightOf(spec, terms).attenuation;
    case MapSpec::Kind::Spot:
      return lightOf(spec, terms).spot.value_or(1.0f);
    case MapSpec::Kind::RdotV:
      return lightOf(spec, terms).r_dot_v;
    default:
      return std::nullopt;
  }
}

std::optional<std::pair<float, float>> mapRange(const MapSpec& spec) {
  switch (spec.kind) {
    case MapSpec::Kind::NdotL:
      return std::make_pair(-1.0f, 1.0f);
    case MapSpec::Kind::Attenuation:
    case MapSpec::Kind::Spot:
    case MapSpec::Kind::RdotV:
      return std::make_pair(0.0f, 1.0f);
    default:
      return std::nullopt;
  }
}

glm::vec3 viridis(float t) {
  // A 6th-degree polynomial fit of matplotlib's viridis (public domain, by mattz on Shadertoy).
  t = std::clamp(t, 0.0f, 1.0f);
  const glm::vec3 c0(0.2777273272234177f, 0.005407344544966578f, 0.3340998053353061f);
  const glm::vec3 c1(0.1050930431085774f, 1.404613529898575f, 1.384590162594685f);
  const glm::vec3 c2(-0.3308618287255563f, 0.214847559468213f, 0.09509516302823659f);
  const glm::vec3 c3(-4.634230498983486f, -5.799100973351585f, -19.33244095627987f);
  const glm::vec3 c4(6.228269936347081f, 14.17993336680509f, 56.69055260068105f);
  const glm::vec3 c5(4.776384997670288f, -13.74514537774601f, -65.35303263337234f);
  const glm::vec3 c6(-5.435455855934631f, 4.645852612178535f, 26.3124352495832f);
  return glm::clamp(c0 + t * (c1 + t * (c2 + t * (c3 + t * (c4 + t * (c5 + t * c6))))), 0.0f, 1.0f);
}

glm::vec3 mapColour(const MapSpec& spec, const ShadeTerms& terms) {
  if (const auto value = mapValue(spec, terms)) {
    const auto [lo, hi] = *mapRange(spec);
    return viridis((*value - lo) / (hi - lo));
  }
  const auto summed = [&](bool diffuse) {
    glm::vec3 sum(0.0f);
    for (const LightTerms& light : terms.lights) {
      if (!light.enabled) continue;
      sum += light.attenuation * light.spot.value_or(1.0f) *
             (diffuse ? light.diffuse : light.specular);
    }
    return sum;
  };
  switch (spec.kind) {
    case MapSpec::Kind::Light:
      return glm::clamp(lightOf(spec, terms).contribution, 0.0f, 1.0f);
    case MapSpec::Kind::Term:
      if (spec.term == "ambient") return glm::clamp(terms.ambient, 0.0f, 1.0f);
      if (spec.term == "emissive") return glm::clamp(terms.emissive, 0.0f, 1.0f);
      return glm::clamp(summed(spec.term == "diffuse"), 0.0f, 1.0f);
    default:  // normals
      return 0.5f * (terms.n_eye + glm::vec3(1.0f));
  }
}

std::string mapTitle(const MapSpec& spec) {
  const std::string light = "light " + std::to_string(spec.light + 1);
  std::string range;
  if (const auto r = mapRange(spec)) {
    char text[48];
    std::snprintf(text, sizeof text, ", %g .. %g", double(r->first), double(r->second));
    range = text;
  }
  switch (spec.kind) {
    case MapSpec::Kind::NdotL:
      return "N·L of " + light + range;
    case MapSpec::Kind::Attenuation:
      return "f_att of " + light + range;
    case MapSpec::Kind::Spot:
      return "s of " + light + range;
    case MapSpec::Kind::RdotV:
      return "max(R·V, 0) of " + light + range;
    case MapSpec::Kind::Light:
      return "the contribution of " + light;
    case MapSpec::Kind::Term:
      return "the " + spec.term + " term alone";
    default:
      return "the normals, (N + 1) / 2";
  }
}

std::vector<glm::vec3> viridisSteps(int steps) {
  std::vector<glm::vec3> out;
  for (int i = 0; i < steps; ++i) out.push_back(viridis(float(i) / float(std::max(steps - 1, 1))));
  return out;
}

MapLegend mapLegend(const MapSpec& spec) {
  MapLegend legend;
  legend.title = mapTitle(spec);
  const std::optional<std::pair<float, float>> range = mapRange(spec);
  if (!range) return legend;
  legend.bar = viridisSteps(64);
  char text[32];
  std::snprintf(text, sizeof text, "%g", double(range->first));
  legend.low = text;
  std::snprintf(text, sizeof text, "%g", double(range->second));
  legend.high = text;
  return legend;
}

}  // namespace phong
