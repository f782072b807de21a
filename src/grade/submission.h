// `phong-demo grade STUDENT.frag`: one submission graded in its sandbox (grade/sandbox.h), and
// what it says written where asked: the text or JSON on stdout, JUnit, Gradescope's
// results.json, the HTML report.
#pragma once

#include <string>

#include "grade/grade.h"
#include "grade/sandbox.h"

namespace phong {

struct SubmissionOutputs {
  bool json = false;       // stdout: one JSON object, not the text
  std::string junit;       // OUT.xml, or ""
  std::string gradescope;  // results.json, or "": written whatever happens
  std::string report_dir;  // DIR/index.html and the failing cases' frames, or ""
};

// Grades job.student; returns the exit code (kExitOk every case passes, kExitFailure some fail,
// kExitUsage it does not build, kExitUnfinished it timed out, crashed or ran out of memory).
// Throws phong::Error before anything is drawn when an output would replace an input.
// Where the job asks for the mutants (GradeJob::Mutants::Ask) and their frames of the suite are
// not on disk, they are drawn first (drawMutantFramesSandboxed) and the submission graded again.
int gradeSubmission(GradeJob job, const SubmissionOutputs& outputs, const SandboxLimits& limits);

// The mutants' frames of the job's suite drawn and kept on disk (grade/mutant_frames.h), in a
// child of their own bounded by kMutantFramesTimeout and limits' memory; false, with a warning
// on stderr, where they could not be. `grade --draw-mutants`, and a class before its students.
constexpr double kMutantFramesTimeout = 600;
bool drawMutantFramesSandboxed(const GradeJob& job, const SandboxLimits& limits);

}  // namespace phong
