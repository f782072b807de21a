// False-colour maps (`render --show MAP`): what one quantity of the equations looks like over
// the whole surface. Every value comes from the CPU reference at each pixel's probed surface
// point (shading/phong_reference.h), the numbers `inspect` prints there.
//
//   n_dot_l[:K]    N·L of light K (default 0), −1 .. 1        through viridis
//   attenuation[:K] f_att of light K, 0 .. 1                   through viridis
//   spot[:K]       s of spot light K, 0 .. 1                   through viridis
//   r_dot_v[:K]    max(R·V, 0) of light K, 0 .. 1              through viridis
//   light:K        light K's contribution, as its colour (clamped to [0, 1])
//   term:T         one term of the sum alone (ambient, diffuse, specular, emissive), as its colour
//   normals        N in eye space as a colour, (N + 1) / 2
// The background keeps the scene's background colour. Pure: the headless maps
// (headless/cpu_map.h) evaluate it per pixel, the GPU maps (render/) take their ranges and
// colour table from it.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"
#include "shading/phong_reference.h"

namespace phong {

struct MapSpec {
  enum class Kind { NdotL, Attenuation, Spot, RdotV, Light, Term, Normals };
  Kind kind = Kind::NdotL;
  int light = 0;
  std::string term;  // Term: ambient, diffuse, specular, emissive
  std::string text;  // as given
};

// Throws phong::Error("false-colour map X", ...) naming what is wrong; the command that took
// the map says which option it came from.
MapSpec parseMapSpec(const std::string& text);

// Throws phong::Error(file, ...) when the map asks for a light the scene lacks, or a spot
// factor of a light that is not a spot.
void checkMapSpec(const MapSpec& spec, const Scene& scene, const std::string& file);

// The scalar the map shows at a point, and the range its colours span; nullopt for the maps
// shown as colours (light:K, term:T, normals).
std::optional<float> mapValue(const MapSpec& spec, const ShadeTerms& terms);
std::optional<std::pair<float, float>> mapRange(const MapSpec& spec);

// The map's colour at a point, 0..1.
glm::vec3 mapColour(const MapSpec& spec, const ShadeTerms& terms);

// Viridis (matplotlib's perceptual map, as a polynomial fit), t in [0, 1].
glm::vec3 viridis(float t);

// Viridis in `steps` equal steps from 0 to 1: a colour bar.
std::vector<glm::vec3> viridisSteps(int steps);

// "N·L of light 2, -1 .. 1": what the map shows, for its legend and the status line.
std::string mapTitle(const MapSpec& spec);

// What a map's legend says, the one description the viewer's (ImGui) and the headless one
// (render --show, burnt into the PNG) both draw: the title, and for the maps with a range the
// colour bar from its low end to its high end with the two values.
struct MapLegend {
  std::string title;
  std::vector<glm::vec3> bar;  // empty: a map shown as colours, no bar
  std::string low, high;
};
MapLegend mapLegend(const MapSpec& spec);

}  // namespace phong
