#include "grade/submission.h"

#include <unistd.h>

#include <iostream>
#include <new>

#include <nlohmann/json.hpp>

#include "grade/mutant_frames.h"
#include "grade/report_html.h"
#include "grade/variant_folder.h"
#include "util/error.h"
#include "util/files.h"
#include "util/interrupt.h"
#include "util/text.h"

namespace phong {
namespace {

// The sandboxed grading's word that the mutants' frames of this suite are not on disk yet
// (GradeJob::Mutants::Ask): never seen outside this file.
constexpr int kExitNeedsMutants = 10;

void writeText(const std::string& path, const std::string& text) {
  writeFileAtomic(path, std::vector<std::uint8_t>(text.begin(), text.end()));
}

// In the sandbox: the grading and its outputs. Returns the child's exit code.
int gradeInChild(GradeJob& job, const SubmissionOutputs& outputs) {
  GradeReport report;
  try {
    report = gradeShader(job);
  } catch (const StudentShaderError& error) {
    // Exit 2, not 1: nothing was graded.
    std::cerr << "phong-demo: error: " << error.what() << "\n";
    if (!outputs.gradescope.empty()) {
      writeText(outputs.gradescope,
                formatGradescopeNotGraded(std::string("does not build: ") + error.what()));
    }
    return int(kExitUsage);
  } catch (const Error& error) {
    // The driver's own word for memory it could not get: the sandbox's limit, said so.
    if (std::string(error.what()).find("GL_OUT_OF_MEMORY") != std::string::npos) {
      throw std::bad_alloc();
    }
    std::cerr << "phong-demo: error: " << error.what() << "\n";
    return int(kExitFailure);
  }
  if (report.mutants_missing) return kExitNeedsMutants;  // nothing written: graded again
  // The outputs' phase (gradingPhases): unbounded, never killed half-way through a file.
  if (job.on_progress) job.on_progress(kNextChildPhase);
  if (!outputs.junit.empty()) writeText(outputs.junit, formatGradeReportJunit(report));
  if (!outputs.report_dir.empty()) writeGradeReport(report, job, outputs.report_dir);
  if (!outputs.gradescope.empty()) {
    writeText(outputs.gradescope, formatGradeReportGradescope(report));
  }
  std::cout << (outputs.json ? formatGradeReportJson(report) : formatGradeReport(report));
  std::cout.flush();
  return report.failing == 0 ? int(kExitOk) : int(kExitFailure);
}

}  // namespace

bool drawMutantFramesSandboxed(const GradeJob& job, const SandboxLimits& limits) {
  const std::vector<ChildPhase> drawing = {
      {kMutantFramesTimeout, kWallPerCpuSecond * kMutantFramesTimeout}};
  if (::isatty(STDERR_FILENO) == 1) {
    std::cerr << "phong-demo: drawing the mutants' frames of this suite, once (kept in "
              << mutantCacheFolder() << ")\n";
  }
  const GradeTempRoot temp;  // the mutants' shaders, as files
  const VariantRootScope variants(temp.path());
  const SandboxResult result = runSandboxed(
      [&](const ChildProgress& progress) {
        GradeJob drawn = job;
        drawn.on_progress = progress;
        try {
          buildMutantFrames(drawn);
        } catch (const Error& error) {
          std::cerr << "phong-demo: warning: " << error.what()
                    << "; the diagnosis goes on without the mutants\n";
          return int(kExitFailure);
        }
        return int(kExitOk);
      },
      drawing, limits.memory_bytes, temp.path());
  if (result.outcome == SandboxResult::Outcome::Finished) return result.exit_code == kExitOk;
  std::cerr << "phong-demo: warning: drawing the mutants' frames "
            << describeUnfinished(result, drawing, limits.memory_bytes)
            << "; the diagnosis goes on without the mutants\n";
  return false;
}

int gradeSubmission(GradeJob job, const SubmissionOutputs& outputs, const SandboxLimits& limits) {
  // Ctrl+C, SIGTERM or SIGHUP from here on: recorded, the child ended, the temporary folder
  // removed, and said; never a process ended between its children with its folder left.
  const InterruptWatch interrupts;
  job.keep_frames = !outputs.report_dir.empty();  // only the report shows frames
  // Before any case is drawn: no output may replace an input (the writer checks again).
  for (const std::string& output : {outputs.junit, outputs.gradescope}) {
    if (!output.empty()) refuseOverwritingInputs(output, gradeInputs(job));
  }
  if (!outputs.report_dir.empty()) {
    refuseOverwritingInputs(outputs.report_dir + "/index.html", gradeInputs(job));
  }
  // The whole grading of the submission runs in a child process of its own, bounded in time
  // and memory: a shader that never ends, crashes the driver or exhausts memory ends the child,
  // and says so (exit 3), never hangs or kills the grader.
  // The child's temporary files go in a folder this process removes, however the child ends
  // (and its watchdog, should this process be killed first).
  const GradeTempRoot temp;
  const VariantRootScope variants(temp.path());
  const std::vector<ChildPhase> phases = gradingPhases(limits);
  const auto grade = [&] {
    return runSandboxed(
        [&](const ChildProgress& progress) {
          job.on_progress = progress;
          job.on_diagnosis = [&progress] { progress(kNextChildPhase); };
          return gradeInChild(job, outputs);
        },
        phases, limits.memory_bytes, temp.path());
  };
  SandboxResult result = grade();
  if (result.outcome == SandboxResult::Outcome::Finished && result.exit_code == kExitNeedsMutants) {
    // No student's code runs while the mutants are drawn: a sandbox of their own, its own time.
    drawMutantFramesSandboxed(job, limits);
    job.mutants = GradeJob::Mutants::IfDrawn;
    result = grade();
  }
  if (result.outcome != SandboxResult::Outcome::Finished && result.phase == 1) {
    // The student's cases were drawn in their time; the diagnosis did not finish in its own.
    // The score stands: graded again without the diagnosis, which says why it is missing.
    job.diagnose = false;
    job.diagnosis_cut_short = "the diagnosis was cut short: it " +
                              describeUnfinished(result, phases, limits.memory_bytes) +
                              "; the score stands";
    result = grade();
  }
  if (result.outcome == SandboxResult::Outcome::Finished) return result.exit_code;
  const std::string what = describeUnfinished(result, phases, limits.memory_bytes);
  if (outputs.json) {
    // The name's bytes as UTF-8 (a Latin-1 file name too): JSON holds nothing else.
    std::cout
        << nlohmann::json({{"student", utf8Repaired(job.student)}, {"unfinished", what}}).dump()
        << "\n";
  }
  if (!outputs.gradescope.empty()) {
    writeText(outputs.gradescope, formatGradescopeNotGraded("did not finish: " + what));
  }
  std::cerr << "phong-demo: error: " << terminalSafe(job.student) << ": " << what
            << "; nothing was graded\n";
  return kExitUnfinished;
}

}  // namespace phong
