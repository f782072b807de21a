// The mistake catalogue's confusion matrix over the graded suite (docs/grading.md): each known
// mistake drawn as if a student had made it, against the correct shader and against every other
// mistake. A name the grader gives is never a guess only if no row is explained by another.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "grade/grade.h"

namespace phong {

struct MistakeMatrix {
  int cases = 0;
  std::vector<std::string> names;  // the catalogue's mistakes, then report_exact
  // failing[a]: the graded cases where mistake a's frames differ from the correct shader's.
  std::vector<int> failing;
  // explained[a][b]: of a's failing cases, those where b's frames match a's (a student who made
  // a, as the grader scores b for them); explained[a][a] == failing[a].
  std::vector<std::vector<int>> explained;

  // Mistakes no case tells from the correct shader.
  std::vector<std::string> invisible() const;
  // (a, b): every failing case of a is explained by b as well, so the grader could name b for a.
  std::vector<std::pair<std::string, std::string>> confused() const;
};

// Every case of the job's suite drawn with the correct shader and with each mistake.
struct MistakeFrames {
  std::vector<std::string> cases;  // the cases' names
  std::vector<std::string> names;  // the catalogue's mistakes, then report_exact
  // frames[0]: the correct shader's, one per case; frames[a + 1]: mistake a's.
  std::vector<std::vector<ImageRGBA8>> frames;
};
// Throws phong::Error.
MistakeFrames drawMistakeFrames(const GradeJob& job);

// The matrix of those frames (drawMistakeFrames); throws phong::Error.
MistakeMatrix buildMistakeMatrix(const GradeJob& job);

// A row per mistake (its failing cases, the other mistake closest to it), then what cannot be
// told apart, or that everything can.
std::string formatMistakeMatrix(const MistakeMatrix& matrix);

}  // namespace phong
