// Sequences for slides: how a scene changes from frame to frame (`render --animate SPEC`).
//
//   PATH=A:B          a sweep: the field at PATH (the scene file's path, as --set) goes from A on
//                     the first frame to B on the last, linearly; A and B are numbers or arrays
//                     of numbers: lights[1].attenuation[1]=0:1,
//                     lights[0].position=[0,0,-6]:[0,0,-12]
//   orbit:TARGET[:axis=X,Y,Z][:center=X,Y,Z][:turns=T]
//                     TARGET (camera, or lights[N]) turns about the axis (default 0,1,0) through
//                     the centre (default: the camera's target) by T turns (default 1) over the
//                     sequence; a light's direction turns with it. Frame i of N is at i/N of the
//                     way: the last frame is one step short of the first, so the loop is seamless.
//
// Several specs apply together, sweeps first. Every frame's scene is checked as a scene file is.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace phong {

struct AnimationSpec {
  enum class Kind { Sweep, Orbit };
  Kind kind = Kind::Sweep;
  std::string text;  // as given, for messages
  // Sweep
  std::string path;
  std::string from, to;  // JSON: numbers, or arrays of numbers of one length
  // Orbit
  int light = -1;  // -1: the camera
  glm::vec3 axis{0.0f, 1.0f, 0.0f};
  std::optional<glm::vec3> center;
  float turns = 1.0f;
};

// Throws phong::Error("--animate", ...) saying what is wrong with the spec.
AnimationSpec parseAnimationSpec(const std::string& text);

// A sequence's scenes, frame by frame. The sweeps' two ends are read once, through the scene
// file's own reader and checks (every sweep at its FROM, then at its TO); each frame is then the
// Scene mixed between them (mixScenes) and the orbits turned, directly: no JSON per frame.
class SceneSequence {
 public:
  // Throws phong::Error(file, ...) when a spec names a field or light the scene lacks, or a
  // sweep's end fails the scene file's checks.
  SceneSequence(const Scene& base, std::vector<AnimationSpec> specs, std::string file);
  // The scene of frame `frame` (0-based) of `frames`; throws phong::Error(file, ...) when it
  // fails the scene file's checks.
  Scene at(int frame, int frames) const;
  // What the sequence changes, for a caption's title ("lights[1].attenuation[2] from 0 to 1"),
  // and the values of frame `frame` ("lights[1].attenuation[2] = 0.42; camera turned 90°").
  std::string title() const;
  std::string describe(int frame, int frames) const;

 private:
  std::vector<AnimationSpec> specs_;
  std::string file_;
  Scene from_, to_;  // every sweep at its first value, and at its last
};

}  // namespace phong
