// `phong-demo grade --report DIR`: the grade as one HTML page, DIR/index.html, with the failing
// cases' frames beside it (DIR/<case>/expected.png, actual.png, diff.png). The page holds the
// summary table first, then the diagnosis, then each failing case with its frames under a slider
// and a flicker button. Its style and script are assets/report/report.css and compare.js, the
// frame suite's report's too (tests/frames/frames_report.py), inlined: the page needs no other
// file but its PNGs.
#pragma once

#include <string>

#include "grade/grade.h"

namespace phong {

// assets/report/<name> (report.css, compare.js), to be inlined before `closing_tag`
// ("</style", "</script"), which it must not hold. Throws phong::Error naming the file.
std::string readReportAsset(const std::string& name, const std::string& closing_tag);

// The page. `css` and `js` are inlined as they are; PNGs are linked as <case>/<role>.png.
std::string formatGradeReportHtml(const GradeReport& report, const GradeJob& job,
                                  const std::string& css, const std::string& js);

// Writes the page and the PNGs (the report from a job with keep_frames), all or nothing: every
// byte is made before the first is written, the files go through StagedFiles, and a failure on
// the way removes the folders it made. Refuses a DIR where a file would overwrite the student's
// shader or a case. Throws phong::Error naming the file.
void writeGradeReport(const GradeReport& report, const GradeJob& job, const std::string& dir);

}  // namespace phong
