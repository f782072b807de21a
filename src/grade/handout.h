// `phong-demo handout DIR`: what a lecturer hands out for the exercise. The starter
// (assets/kit/phong.frag: shade() returns the ambient term alone, a TODO per part of the sum),
// the contract it is given (shaders/contract.glsl), the students' README (assets/kit), and the
// self-check's frames (grade/kit_frames.h: drawn here, where the solution is). No solution: the
// project's shaders/phong.frag stays with the lecturer.
#pragma once

#include <string>
#include <vector>

namespace phong {

// Writes the kit into `folder`, which must not exist or be empty; all of it or nothing (it is
// made beside and renamed into place). Returns the files written, relative to `folder`. Throws
// phong::Error naming the folder and what is wrong.
std::vector<std::string> writeHandout(const std::string& folder);

}  // namespace phong
