#include "grade/submission.h"

#include <iostream>
#include <new>

#include <nlohmann/json.hpp>

#include "grade/report_html.h"
#include "util/error.h"
#include "util/files.h"

namespace phong {
namespace {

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

int gradeSubmission(GradeJob job, const SubmissionOutputs& outputs, const SandboxLimits& limits) {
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
  const SandboxResult result = runSandboxed(
      [&](const ChildProgress& progress) {
        job.on_progress = progress;
        return gradeInChild(job, outputs);
      },
      limits);
  if (result.outcome == SandboxResult::Outcome::Finished) return result.exit_code;
  const std::string what = describeUnfinished(result, limits);
  if (outputs.json) {
    std::cout << nlohmann::json({{"student", job.student}, {"unfinished", what}}).dump() << "\n";
  }
  if (!outputs.gradescope.empty()) {
    writeText(outputs.gradescope, formatGradescopeNotGraded("did not finish: " + what));
  }
  std::cerr << "phong-demo: error: " << job.student << ": " << what << "; nothing was graded\n";
  return kExitUnfinished;
}

}  // namespace phong
