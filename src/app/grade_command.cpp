// `phong-demo grade STUDENT.frag`: the student's shade() against the project's, and the known
// mistake its frames match (headless/grade.h).
#include <filesystem>
#include <iostream>
#include <new>

#include <nlohmann/json.hpp>

#include "app/command_line.h"
#include "app/commands.h"
#include "app/grade_class.h"
#include "headless/grade.h"
#include "headless/grade_report_html.h"
#include "headless/mistake_matrix.h"
#include "headless/sandbox.h"
#include "util/files.h"

namespace phong {
namespace {

void writeText(const std::string& path, const std::string& text) {
  writeFileAtomic(path, std::vector<std::uint8_t>(text.begin(), text.end()));
}

const char kUsage[] =
    "usage: phong-demo grade STUDENT.frag [options]\n"
    "       phong-demo grade DIR [--jobs N] [--csv OUT.csv] [--report DIR] [options]   (a class)\n"
    "       phong-demo grade --mistake-matrix [--cases DIR|LESSON.json]";
const char kDescription[] =
    "Builds STUDENT.frag in place of shaders/phong.frag (same inputs, uniforms and outputs),\n"
    "renders every case with it and with the project's shader, and compares them. For the cases\n"
    "that fail, it names the known mistake (shaders/mistakes.json, or the report's own code)\n"
    "whose frames match (docs/grading.md). --report DIR writes the same as an HTML page, with\n"
    "the failing cases' frames under a slider. Each submission is graded in a child process,\n"
    "bounded by --timeout and --memory-limit.\n"
    "\n"
    "DIR (a class): every submission of DIR, a .frag each or a folder each holding one, --jobs\n"
    "at a time; one line per student, then the score distribution and the mistakes by how many\n"
    "made them (exit 0 when every student has full marks, else 1).\n"
    "\n"
    "--mistake-matrix: each known mistake against the correct shader and every other over the\n"
    "cases; exit 1 when two cannot be told apart (a name the grader gives would be a guess).\n"
    "\n"
    "exit codes: 0 every case passes, 1 some fail, 2 the shader does not build or bad usage,\n"
    "3 the submission did not finish (timed out, crashed, out of memory: --timeout, "
    "--memory-limit)";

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
  SandboxLimits limits;
  app.add_option("--timeout", limits.timeout_s,
                 "seconds the whole grading of a submission may take (default 20); past it the "
                 "shader is stopped and the submission reported as timed out (exit 3)")
      ->check(numberIn(0.1, 3600))
      ->type_name("S");
  double memory_mb = double(limits.memory_bytes >> 20);
  app.add_option("--memory-limit", memory_mb,
                 "MiB of address space a submission's grading may use (default 4096)")
      ->check(numberIn(256, 1 << 20))
      ->type_name("MB");
  std::string gradescope;
  app.add_option("--gradescope", gradescope,
                 "also write Gradescope's autograder results.json (a test per case, the "
                 "diagnosis as output), whatever happens: 0 points when it does not build or "
                 "finish")
      ->type_name("results.json");
  std::string report_dir;
  app.add_option("--report", report_dir,
                 "also write an HTML report into DIR: DIR/index.html (the summary table, the "
                 "diagnosis, each failing case's frames under a slider) and DIR/<case>/*.png")
      ->type_name("DIR");
  int jobs = 1;
  app.add_option("--jobs", jobs, "a class (DIR): grade this many submissions at once (default 1)")
      ->check(integerIn(1, 64))
      ->type_name("N");
  std::string csv;
  app.add_option("--csv", csv, "a class (DIR): also write one row per student")
      ->type_name("OUT.csv");
  bool mistake_matrix = false;
  app.add_flag("--mistake-matrix", mistake_matrix,
               "draw each known mistake over the cases and say whether the grader can tell each "
               "from the correct shader and from every other (docs/grading.md)");
  if (!parseCommandLine(app, "grade", args)) return kExitOk;
  if (mistake_matrix) {
    if (!inputs.empty()) throw UsageError("grade", "--mistake-matrix grades no submission");
    const MistakeMatrix matrix = buildMistakeMatrix(job);
    std::cout << formatMistakeMatrix(matrix);
    return matrix.invisible().empty() && matrix.confused().empty() ? kExitOk : kExitFailure;
  }
  if (inputs.size() != 1) throw UsageError("grade", "needs one STUDENT.frag, or a folder of them");
  std::error_code ec;
  if (std::filesystem::is_directory(inputs.front(), ec)) {
    if (!junit.empty() || json || !gradescope.empty()) {
      throw UsageError(
          "grade", "--junit, --json and --gradescope grade one submission; a class takes --csv");
    }
    ClassOptions options;
    options.folder = inputs.front();
    options.jobs = jobs;
    options.csv = csv;
    options.report_dir = report_dir;
    // What each student's own `grade` takes, as given here.
    if (!job.cases_dir.empty())
      options.grade_args.insert(options.grade_args.end(), {"--cases", job.cases_dir});
    if (job.report_exact_cases) options.grade_args.push_back("--report-exact-cases");
    options.grade_args.insert(options.grade_args.end(),
                              {"--timeout", std::to_string(limits.timeout_s), "--memory-limit",
                               std::to_string(long(memory_mb))});
    return gradeClass(options);
  }
  if (jobs != 1 || !csv.empty()) {
    throw UsageError("grade", "--jobs and --csv are for a class: give a folder of submissions");
  }
  job.student = inputs.front();
  limits.memory_bytes = std::uint64_t(memory_mb) << 20;
  job.keep_frames = !report_dir.empty();  // only the report shows frames
  // Before any case is drawn: no output may replace an input (the writer checks again).
  if (!junit.empty()) refuseOverwritingInputs(junit, gradeInputs(job));
  if (!gradescope.empty()) refuseOverwritingInputs(gradescope, gradeInputs(job));
  if (!report_dir.empty()) refuseOverwritingInputs(report_dir + "/index.html", gradeInputs(job));
  // The whole grading of the submission runs in a child process of its own, bounded in time
  // and memory: a shader that never ends, crashes the driver or exhausts memory ends the child,
  // and says so (exit 3), never hangs or kills the grader.
  const SandboxResult result = runSandboxed(
      [&](const SandboxProgress& progress) {
        job.on_progress = progress;
        GradeReport report;
        try {
          report = gradeShader(job);
        } catch (const StudentShaderError& error) {
          // Exit 2, not 1: nothing was graded.
          std::cerr << "phong-demo: error: " << error.what() << "\n";
          if (!gradescope.empty()) {
            writeText(gradescope,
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
        if (!junit.empty()) {
          const std::string xml = formatGradeReportJunit(report);
          writeFileAtomic(junit, std::vector<std::uint8_t>(xml.begin(), xml.end()));
        }
        if (!report_dir.empty()) writeGradeReport(report, job, report_dir);
        if (!gradescope.empty()) writeText(gradescope, formatGradeReportGradescope(report));
        std::cout << (json ? formatGradeReportJson(report) : formatGradeReport(report));
        std::cout.flush();
        return report.failing == 0 ? int(kExitOk) : int(kExitFailure);
      },
      limits);
  if (result.outcome == SandboxResult::Outcome::Finished) return result.exit_code;
  const std::string what = describeUnfinished(result, limits);
  if (json) {
    std::cout << nlohmann::json({{"student", job.student}, {"unfinished", what}}).dump() << "\n";
  }
  if (!gradescope.empty()) {
    writeText(gradescope, formatGradescopeNotGraded("did not finish: " + what));
  }
  std::cerr << "phong-demo: error: " << job.student << ": " << what << "; nothing was graded\n";
  return kExitUnfinished;
}

}  // namespace phong
