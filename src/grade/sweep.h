// The broad sweep that decides which mutants are equivalent (grade/adequacy.h): a few hundred
// scenes made from a seed, far more varied than any graded suite: every light type with
// specular and attenuation, narrow and wide cones, exponents, several lights, lights off, every
// term switch, emissive, the camera and the model turned. A mutant that changes no pixel of any
// of them is taken to be equivalent to the project's shader.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "gltf/model_data.h"
#include "scene/scene.h"

namespace phong {

// `count` scenes at width × height, the same for the same seed on every machine (the generator
// is the standard's mt19937, its numbers turned into values here, not by <random>'s
// distributions, whose output the standard leaves to each library). Their models (the project's
// cube, sphere and floor) are loaded into `models`. Throws phong::Error.
std::vector<Scene> sweepScenes(int count, unsigned seed, int width, int height,
                               std::map<std::string, ModelData>& models);

}  // namespace phong
