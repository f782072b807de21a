// `phong-demo grade STUDENT.frag`: the student's shade() against the project's, and the known
// mistake its frames match (headless/grade.h).
#include <iostream>

#include "app/command_line.h"
#include "app/commands.h"
#include "headless/grade.h"
#include "headless/grade_report_html.h"
#include "util/files.h"

namespace phong {
namespace {

const char kUsage[] = "usage: phong-demo grade STUDENT.frag [options]";
const char kDescription[] =
    "Builds STUDENT.frag in place of shaders/phong.frag (same inputs, uniforms and outputs),\n"
    "renders every case with it and with the project's shader, and compares them. For the cases\n"
    "that fail, it names the known mistake (shaders/mistakes.json, or the report's own code)\n"
    "whose frames match (docs/grading.md). --report DIR writes the same as an HTML page, with\n"
    "the failing cases' frames under a slider.\n"
    "\n"
    "exit codes: 0 every case passes, 1 some fail, 2 the shader does not build or bad usage";

}  // namespace

int runGradeCommand(const std::vector<std::string>& args) {
  GradeJob job;
  std::vector<std::string> inputs;
  bool json = false;
  CLI::App app;
  setUpCommand(app, kUsage, kDescription);
  app.add_option("student", inputs, "the student's fragment shader")->type_name("STUDENT.frag");
  app.add_option("--cases", job.cases_dir,
                 "a folder of scene files to grade on, or a lesson whose steps are the cases "
                 "(default: the frame suite's scenes, else assets/scenes)")
      ->type_name("DIR|LESSON.json");
  app.add_flag("--report-exact-cases", job.report_exact_cases,
               "also grade the cases drawn with the report's code as written (lighting_model "
               "report-exact): a student's shade() then needs the project's REPORT_EXACT branch");
  app.add_flag("--json", json, "print one JSON object");
  std::string junit;
  app.add_option("--junit", junit, "also write JUnit XML (one testcase per case) for CI")
      ->type_name("OUT.xml");
  std::string report_dir;
  app.add_option("--report", report_dir,
                 "also write an HTML report into DIR: DIR/index.html (the summary table, the "
                 "diagnosis, each failing case's frames under a slider) and DIR/<case>/*.png")
      ->type_name("DIR");
  if (!parseCommandLine(app, "grade", args)) return kExitOk;
  if (inputs.size() != 1) throw UsageError("grade", "needs one STUDENT.frag");
  job.student = inputs.front();
  job.keep_frames = !report_dir.empty();  // only the report shows frames
  // Before any case is drawn: no output may replace an input (the writer checks again).
  if (!junit.empty()) refuseOverwritingInputs(junit, gradeInputs(job));
  if (!report_dir.empty()) refuseOverwritingInputs(report_dir + "/index.html", gradeInputs(job));
  GradeReport report;
  try {
    report = gradeShader(job);
  } catch (const StudentShaderError& error) {
    // Exit 2, not 1: nothing was graded.
    std::cerr << "phong-demo: error: " << error.what() << "\n";
    return kExitUsage;
  }
  if (!junit.empty()) {
    const std::string xml = formatGradeReportJunit(report);
    writeFileAtomic(junit, std::vector<std::uint8_t>(xml.begin(), xml.end()));
  }
  if (!report_dir.empty()) writeGradeReport(report, job, report_dir);
  std::cout << (json ? formatGradeReportJson(report) : formatGradeReport(report));
  return report.failing == 0 ? kExitOk : kExitFailure;
}

}  // namespace phong
