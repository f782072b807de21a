// The grader's diagnosis where no known mistake explains a student's frames: which light types
// and terms differ (the failing cases drawn again, one light and one term at a time), and the
// worst pixel with the expected colour's breakdown there, as `phong-demo inspect` gives it.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "grade/cases.h"
#include "headless/inspect.h"
#include "image/image.h"
#include "image/image_diff.h"

namespace phong {

// One term of one light (or the ambient or emissive term) at the worst pixel: drawn alone by
// the student's shader and by the project's.
struct TermAtPixel {
  std::string what;  // "ambient", "emissive", "lights[0] spot \"name\" diffuse"
  std::array<int, 3> yours{}, expected{};
};

// The one pixel where a student's frames are furthest from the project's.
struct WorstPixel {
  std::string case_name;
  std::string scene_file;  // the case's scene file, for `inspect`; "" for a lesson's step
  int x = 0, y = 0;        // from the image's top-left corner, as `inspect --pixel` takes them
  int difference = 0;      // the largest channel difference there, out of 255
  std::array<int, 3> expected{}, actual{};  // the project's pixel and the student's
  PixelReport breakdown;           // the expected colour explained (surface false: the background)
  std::vector<TermAtPixel> terms;  // the student's values beside the expected, term by term
};

// Fills `worst.breakdown` from the project's renderer (its model uploaded as `reference` does)
// and the CPU reference at worst.x, worst.y of `scene`.
void explainWorstPixel(CaseDrawer& reference, const Scene& scene, WorstPixel& worst);

// Fills `worst.terms`: the case drawn again by both shaders with one term alone (ambient,
// emissive) and one light and one term alone (each light's diffuse and specular), read at the
// worst pixel. Terms the scene turns off, and lights that are off, are left out.
void drawWorstPixelTerms(CaseDrawer& reference, CaseDrawer& student, const Scene& scene,
                         WorstPixel& worst);

// The failing cases drawn again by both shaders with one light alone and one term alone, in one
// sentence: "only spot lights differ, in the diffuse term, inside the cone; point and directional
// lights, and the specular term, match". A pixel of a spot light's draw that differs is inside
// the cone where the CPU reference puts it there (cos θ ≥ cos ε).
std::string isolateDifference(CaseDrawer& reference, CaseDrawer& student,
                              const std::vector<Scene>& scenes,
                              const std::vector<std::size_t>& failing, int tolerance,
                              double max_bad_percent);

}  // namespace phong
