// `phong-demo grade STUDENT.frag`: a student's shade() against the project's, case by case, and
// for the cases it fails, which known mistake (shaders/mistakes.json, and the report's code as
// written) its frames match. All in one headless context: one program per shader.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "grade/diagnosis.h"
#include "headless/render_job.h"
#include "image/image.h"
#include "util/error.h"

namespace phong {

struct GradeJob {
  std::string student;  // the student's fragment shader, in place of shaders/phong.frag
  // A folder of scene files (*.json), or a lesson (each step a case); "" : the frame suite's
  // scenes, else assets/scenes.
  std::string cases_dir;
  int width = 160, height = 120;
  int tolerance = 3;             // per channel, out of 255
  double max_bad_percent = 0.1;  // as the frame suite's default
  // Keep the failing cases' frames in CaseGrade, for `--report DIR` (grade_report_html.h); off,
  // grading copies no frame it does not need.
  bool keep_frames = false;
  // Cases drawn with the report's code as written (`lighting_model: report-exact`) show the
  // report's slips: the frame suite keeps them, but a correct shade() need not reproduce them.
  // Graded only when the lecturer asks (--report-exact-cases).
  bool report_exact_cases = false;
  HeadlessOptions headless;
  // Told where grading is ("case spot_only", "mistake blinn_phong") before each draw: the
  // sandbox's progress pipe (grade/sandbox.h), so a timeout can say where it happened.
  std::function<void(const std::string&)> on_progress;
  // Beyond the catalogue, the generated mutants' frames (grade/mutant_frames.h): Off; IfDrawn,
  // used where they are on disk; Ask, and where they are not, the report says so
  // (mutants_missing) and nothing else, for the caller to draw them (outside the sandbox: no
  // student's code runs there) and grade again.
  enum class Mutants { Off, IfDrawn, Ask };
  Mutants mutants = Mutants::IfDrawn;
  // Told once the student's cases are drawn, before the diagnosis: the sandbox's time for the
  // student's shader ends there, the diagnosis's begins (grade/sandbox.h).
  std::function<void()> on_diagnosis;
  // False: the score only, no diagnosis, and `diagnosis_cut_short` says why (a diagnosis that
  // did not finish in its own time: the score stands).
  bool diagnose = true;
  std::string diagnosis_cut_short;
  // A kit (grade/kit_frames.h): its reference frames stand for the solution, which is not drawn,
  // and the diagnosis is the catalogue's mistakes named from their frames in it (the self-check).
  // "": graded against the solution, the full diagnosis.
  std::string kit;
};

struct CaseGrade {
  std::string name;  // the scene file's name without .json
  std::string file;  // the scene file, as listed
  bool passed = false;
  long long bad_pixels = 0;
  int max_difference = 0;
  int box_x0 = 0, box_y0 = 0, box_x1 = -1, box_y1 = -1;  // where it differs (image pixels)
  ImageRGBA8 expected, actual;  // the project's frame and the student's: failing, keep_frames
};

// A generated mutant's edit (grade/mutants.h), where a match is one.
struct MatchedEdit {
  std::string id;        // "drop_normalize@195:12/1"
  std::string op_what;   // what its operator does: "normalize() left out"
  std::string says;      // "normalize(-P) written (-P)"
  std::string function;  // the function of phong.frag it is in
  int line = 0;
  std::string line_before, line_after;  // that line of phong.frag, and as the mutant has it
};

// One known mistake, or two made at once, or a generated mutant, and how many failing cases it
// explains.
struct MistakeMatch {
  std::vector<std::string> names, says;  // one each; two for a pair
  int matched = 0;                       // failing cases whose student frame matches this mistake's
  std::optional<MatchedEdit> edit;       // a generated mutant: names[0] is "edit:" + its id
  std::string name() const;              // "blinn_phong", or "blinn_phong+hard_edged_spot"
};

struct GradeReport {
  std::vector<CaseGrade> cases;
  int passed = 0;
  std::vector<std::string> not_graded;    // report-exact cases left out (GradeJob)
  std::vector<std::string> other_models;  // "name: model": cases of another rung, left out
  // Where no known mistake explains every failing case: which light types and terms differ,
  // found by drawing the failing cases again one light and one term at a time ("" otherwise).
  std::string isolated;
  // Where the student's frames are one flat colour in failing cases (black: a NaN, a discard, a
  // cone tested in radians against degrees), said as such: "your frames are black in 13 of 30
  // cases". No mistake is matched in those cases by virtue of being black too. "" otherwise.
  std::string degenerate;
  // Best first; only those matching at least one case. Where no single mistake explains every
  // failing case, two made at once that do come first.
  std::vector<MistakeMatch> matches;
  int failing = 0;
  int flat = 0;  // failing cases whose student frame is one flat colour (see degenerate)
  // The failing cases a diagnosis can explain: those whose frame shows something.
  int explainable() const { return failing - flat; }
  std::optional<WorstPixel> worst;  // where some case fails
  // GradeJob::Mutants::Ask and no catalogue mistake explains every case, but the mutants'
  // frames of this suite are not on disk: nothing else of the report is to be said.
  bool mutants_missing = false;
  // "the diagnosis did not finish (...): the score stands", where it was left out ("" else).
  std::string diagnosis_cut_short;
  std::string kit;  // the kit whose reference frames it was graded against (GradeJob::kit)
};

// The student's file does not build: the driver's message at its file and line, as the viewer's
// hot reload reports it (exit 2).
class StudentShaderError : public Error {
 public:
  using Error::Error;
};

// Throws StudentShaderError, or phong::Error for anything else (a case that does not load).
GradeReport gradeShader(const GradeJob& job);

// The files grading `job` reads that a command line can name: the student's shader, the cases
// (a lesson, or a folder and its scene files), the project's shaders and the mistake catalogue.
// `grade` checks its outputs against them before any case is drawn.
std::vector<std::string> gradeInputs(const GradeJob& job);

std::string formatGradeReport(const GradeReport& report);
// What a kit's self-check is, said wherever it ran (GradeReport::kit): the text, JSON-less
// formats and the HTML report.
std::string kitModeSentence(const GradeReport& report);
// Where a case differs, "x 40..119, y 30..89" (image pixels, inclusive); "" where nothing does.
std::string changedRegionText(const CaseGrade& grade);
// The diagnosis as sentences, best match first (at most three), as the table's text prints them
// after "diagnosis:" and "also:"; empty when every case passes.
std::vector<std::string> diagnosisSentences(const GradeReport& report);
// "worst pixel: (81, 40) of spot_only, 212/255 apart: yours (...), expected (...)"; "" when
// every case passes.
std::string worstPixelSentence(const GradeReport& report);
// The `phong-demo inspect` command that explains the worst pixel, where its case is a scene
// file ("" otherwise).
std::string worstPixelCommand(const GradeReport& report);
std::string formatGradeReportJson(const GradeReport& report);
// JUnit XML, as CI systems display it: one testcase per case, a failing one carrying the
// diagnosis in its failure message.
std::string formatGradeReportJunit(const GradeReport& report);
// Gradescope's autograder results.json: one test per case (score 1 or 0 of max_score 1), the
// diagnosis as the submission's output, everything visible to the student.
std::string formatGradeReportGradescope(const GradeReport& report);
// The same for a submission that was not graded (does not build, did not finish): score 0, the
// reason as the output. Gradescope needs a results.json whatever happened.
std::string formatGradescopeNotGraded(const std::string& why);

}  // namespace phong
