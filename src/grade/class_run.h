// `phong-demo grade DIR`: a class at once. Every submission of DIR (a .frag each, or a folder
// each holding one) is graded by a `phong-demo grade FILE --json` of its own, up to --jobs at a
// time, each bounded as a single grading is (grade/sandbox.h); then one line per student and
// the class: the score distribution and the mistakes by how many students made them.
#pragma once

#include <string>
#include <vector>

namespace phong {

struct Submission {
  std::string student;  // the file's stem, or the folder's name; the entry where two collide
  std::string file;     // the .frag to grade
  std::string problem;  // why it cannot be graded ("holds 2 .frag files"); "" when it can
  std::string entry;    // the class folder's entry: "ana.frag", "ben/"
  std::string slug;     // its report page's folder: ASCII, unique in the class ("ana", "dup-2")
};

// A class report's folder holds this one: the next run does not take it for a student.
constexpr char kClassReportMark[] = ".phong-demo-class-report";

// The submissions of `folder`, by student name: each .frag (its extension in any case), each
// folder holding one. Every other entry is said in `not_submissions` with why ("notes.txt: not a
// shader", "__MACOSX: a macOS zip's resource folder, skipped", "BOB.FRAG: taken as a
// submission"). Throws phong::Error(folder, ...) when it holds none.
std::vector<Submission> findSubmissions(const std::string& folder,
                                        std::vector<std::string>* not_submissions = nullptr);

struct ClassOptions {
  std::string folder;
  int jobs = 1;
  std::vector<std::string> grade_args;  // passed to each student's `grade` (--cases, --timeout)
  std::string csv;                      // --csv OUT.csv; "" for none
  std::string report_dir;               // --report DIR: DIR/index.html and DIR/<student>/
};

// Grades the class and prints it; returns 0 when every submission scored full marks, 1 when
// some did not, kExitOutputs when an output could not be written (each said on stderr; the
// others are).
constexpr int kExitOutputs = 4;
int gradeClass(const ClassOptions& options);

}  // namespace phong
