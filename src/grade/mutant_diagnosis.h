// The diagnosis beyond the catalogue (docs/grading.md): where no known mistake explains a
// student's failing cases, the generated mutant whose frames do. The mutants' thumbnails
// (grade/mutant_frames.h) rank them; the best few are drawn again in full and kept only where
// they match the student's frame in every failing case that shows the scene.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "grade/grade.h"
#include "grade/mutant_frames.h"
#include "render/renderer.h"

namespace phong {

struct StudentFailures {
  const std::vector<ImageRGBA8>& frames;  // the student's, every case
  const std::vector<std::size_t>& failing;
  const std::vector<bool>& flat;  // [case]: one flat colour (never matched)
  int explainable = 0;
};

// The mutants that explain every explainable failing case and fail no case the student passes,
// best first (closest thumbnails). `matched` draws a renderer over the failing cases and counts
// those it explains (grade.cpp's FailingCases).
std::vector<MistakeMatch> matchMutants(const MutantFrames& mutants, const StudentFailures& student,
                                       const std::function<int(Renderer&)>& matched);

}  // namespace phong
