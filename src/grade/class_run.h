// `phong-demo grade DIR`: a class at once. Every submission of DIR (a .frag each, or a folder
// each holding one) is graded by a `phong-demo grade FILE --json` of its own, up to --jobs at a
// time, each bounded as a single grading is (grade/sandbox.h); then one line per student and
// the class: the score distribution and the mistakes by how many students made them.
#pragma once

#include <string>
#include <vector>

namespace phong {

struct Submission {
  std::string student;  // the file's stem, or the folder's name
  std::string file;     // the .frag to grade
  std::string problem;  // why it cannot be graded ("holds 2 .frag files"); "" when it can
};

// The submissions of `folder`, by student name. Throws phong::Error(folder, ...) when it holds
// none.
std::vector<Submission> findSubmissions(const std::string& folder);

struct ClassOptions {
  std::string folder;
  int jobs = 1;
  std::vector<std::string> grade_args;  // passed to each student's `grade` (--cases, --timeout)
  std::string csv;                      // --csv OUT.csv; "" for none
  std::string report_dir;               // --report DIR: DIR/index.html and DIR/<student>/
};

// Grades the class and prints it; returns 0 when every submission scored full marks, else 1.
int gradeClass(const ClassOptions& options);

}  // namespace phong
