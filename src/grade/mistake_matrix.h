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

// Draws every case of the job's suite with the correct shader and with each mistake; throws
// phong::Error.
MistakeMatrix buildMistakeMatrix(const GradeJob& job);

// A row per mistake (its failing cases, the other mistake closest to it), then what cannot be
// told apart, or that everything can.
std::string formatMistakeMatrix(const MistakeMatrix& matrix);

}  // namespace phong
