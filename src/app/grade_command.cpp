// `phong-demo grade STUDENT.frag`: the student's shade() against the project's, and the known
// mistake its frames match (grade/grade.h): its options, parsed here; grade/ does the rest.
#include <filesystem>
#include <iostream>

#include "app/command_line.h"
#include "app/commands.h"
#include "grade/adequacy.h"
#include "grade/class_run.h"
#include "grade/kit_frames.h"
#include "grade/mistake_matrix.h"
#include "grade/submission.h"
#include "util/error.h"
#include "util/paths.h"

namespace phong {
namespace {

const char kUsage[] =
    "usage: phong-demo grade STUDENT.frag [options]\n"
    "       phong-demo grade DIR [--jobs N] [--csv OUT.csv] [--report DIR] [options]   (a class)\n"
    "       phong-demo grade --mistake-matrix [--cases DIR|LESSON.json]\n"
    "       phong-demo grade --adequacy [--cases DIR|LESSON.json] [--sweep N] [--equivalent]";
const char kDescription[] =
    "Builds STUDENT.frag in place of shaders/phong.frag (same inputs, uniforms and outputs),\n"
    "renders every case with it and with the project's shader, and compares them. For the cases\n"
    "that fail, it names the known mistake (shaders/mistakes.json, or the report's own code)\n"
    "whose frames match (docs/grading.md). --report DIR writes the same as an HTML page, with\n"
    "the failing cases' frames under a slider. Each submission is graded in a child process,\n"
    "bounded by --timeout (the CPU time of its drawing), --diagnosis-timeout and --memory-limit.\n"
    "\n"
    "DIR (a class): every submission of DIR, a .frag each or a folder each holding one, --jobs\n"
    "at a time; one line per student, then the score distribution and the mistakes by how many\n"
    "made them (exit 0 when every student has full marks, else 1).\n"
    "\n"
    "--mistake-matrix: each known mistake against the correct shader and every other over the\n"
    "cases; exit 1 when two cannot be told apart (a name the grader gives would be a guess).\n"
    "\n"
    "--adequacy: every single-edit mutant of the project's shade() graded as a student's shader;\n"
    "killed, equivalent (changes no pixel of --sweep scenes) and surviving per operator; exit 1\n"
    "when one survives (a mistake the cases would give full marks).\n"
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
                 "seconds of CPU time drawing the student's cases may use (default 20; every "
                 "thread's, so a loaded machine does not shorten it; and at most 10 times as "
                 "much wall-clock time); past it the submission is reported as timed out (exit "
                 "3)")
      ->check(numberIn(0.1, 3600))
      ->type_name("S");
  app.add_option("--diagnosis-timeout", limits.diagnosis_timeout_s,
                 "seconds of CPU time the diagnosis after them may use (default 60); past it "
                 "the score stands and the diagnosis says it was cut short")
      ->check(numberIn(0.1, 3600))
      ->type_name("S");
  double memory_mb = 0;
  app.add_option("--memory-limit", memory_mb,
                 "MiB of address space each submission's grading may use (default 4096, or "
                 "less where --jobs of them would pass 3/4 of this machine's memory, never under "
                 "what one needs: 512 MiB and 128 MiB per llvmpipe thread)")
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
  bool draw_mutants = false;
  app.add_flag("--draw-mutants", draw_mutants,
               "draw the mutants' frames of the cases now and keep them (docs/grading.md); grade "
               "does it itself the first time a diagnosis needs them");
  bool adequacy = false, list_equivalent = false;
  int sweep = 240;
  app.add_flag("--adequacy", adequacy,
               "grade every single-edit mutant of the project's shade() and say which the cases "
               "miss (docs/grading.md, \"Mutation adequacy\")");
  app.add_option("--sweep", sweep,
                 "--adequacy: how many generated scenes decide that a mutant no case fails is "
                 "equivalent (default 240)")
      ->check(integerIn(1, 10000))
      ->type_name("N");
  app.add_flag("--equivalent", list_equivalent, "--adequacy: also list the equivalent mutants");
  std::string write_mutants;
  app.add_option("--write-mutants", write_mutants,
                 "--adequacy: also write each mutant the cases kill into DIR as a student's "
                 "file (DIR/<operator>-<line>-<column>-<n>.frag), to grade as a class")
      ->type_name("DIR");
  std::string kit;
  bool no_kit = false;
  app.add_option("--kit", kit,
                 "a self-check: grade against this kit's reference frames, without the solution "
                 "(a file inside a kit is graded so by itself)")
      ->type_name("DIR");
  app.add_flag("--no-kit", no_kit, "grade a file inside a kit against the solution all the same");
  if (!parseCommandLine(app, "grade", args)) return kExitOk;
  if (memory_mb == 0) memory_mb = double(defaultMemoryLimit(jobs) >> 20);
  if (draw_mutants) {
    if (!inputs.empty()) throw UsageError("grade", "--draw-mutants grades no submission");
    limits.memory_bytes = std::uint64_t(memory_mb) << 20;
    return drawMutantFramesSandboxed(job, limits) ? kExitOk : kExitFailure;
  }
  if (adequacy) {
    if (!inputs.empty()) throw UsageError("grade", "--adequacy grades no submission");
    const AdequacyReport report = measureAdequacy(job, sweep, 1);
    std::cout << formatAdequacy(report, list_equivalent);
    if (!write_mutants.empty()) writeKilledMutants(report, write_mutants);
    return report.count(MutantVerdict::Kind::Surviving) == 0 ? kExitOk : kExitFailure;
  }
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
                              {"--timeout", std::to_string(limits.timeout_s), "--diagnosis-timeout",
                               std::to_string(limits.diagnosis_timeout_s), "--memory-limit",
                               std::to_string(long(memory_mb))});
    return gradeClass(options);
  }
  if (jobs != 1 || !csv.empty()) {
    throw UsageError("grade", "--jobs and --csv are for a class: give a folder of submissions");
  }
  job.student = inputs.front();
  job.kit = !kit.empty() ? kit : no_kit ? "" : kitHolding(job.student);
  if (job.kit.empty() && !std::filesystem::is_regular_file(shaderDirectory() + "/phong.frag", ec)) {
    throw Error(shaderDirectory() + "/phong.frag",
                "is not here (the solution stays with the lecturer): grade a file inside the kit "
                "phong-demo handout wrote, or give --kit DIR");
  }
  job.mutants = GradeJob::Mutants::Ask;
  limits.memory_bytes = std::uint64_t(memory_mb) << 20;
  return gradeSubmission(job, {json, junit, gradescope, report_dir}, limits);
}

}  // namespace phong
