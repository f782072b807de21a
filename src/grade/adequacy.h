// Mutation adequacy of a graded suite (docs/grading.md, "Mutation adequacy"): each single-edit
// mutant of the project's shade() (grade/mutants.h) graded as a student's shader. A mutant some
// case fails is killed; one no case fails is drawn over the broad sweep (grade/sweep.h): if no
// pixel there differs by more than the tolerance it is equivalent (listed, with why), else it
// survives: a mistake the suite would give full marks.
#pragma once

#include <string>
#include <vector>

#include "grade/grade.h"
#include "grade/mutants.h"
#include "scene/scene.h"

namespace phong {

struct MutantVerdict {
  enum class Kind { Stillborn, Killed, Equivalent, Surviving };
  Kind kind = Kind::Killed;
  std::string killed_by;     // Killed: the first graded case that fails
  int sweep_scene = -1;      // Surviving: the sweep scene that shows it
  int max_difference = 0;    // Equivalent, Surviving: the largest over the sweep, out of 255
  long long bad_pixels = 0;  // Surviving: pixels over the tolerance in that scene
};

struct AdequacyReport {
  std::vector<Mutant> mutants;
  std::vector<MutantVerdict> verdicts;
  int cases = 0;  // graded cases
  std::vector<Scene> sweep;
  int tolerance = 0;
  int count(MutantVerdict::Kind kind) const;
};

// Throws phong::Error (a case that does not load, the project's shader that does not build).
AdequacyReport measureAdequacy(const GradeJob& job, int sweep_count, unsigned seed);

// A row per operator (killed / equivalent / surviving / not building), then every surviving
// mutant with the sweep scene that shows it, then (all) the equivalent ones with why.
std::string formatAdequacy(const AdequacyReport& report, bool list_equivalent);

// Each killed mutant written into `folder` (made if missing) as a student's file,
// <operator>-<line>-<column>-<n>.frag, its edit said in a first comment line. Throws
// phong::Error.
void writeKilledMutants(const AdequacyReport& report, const std::string& folder);

}  // namespace phong
