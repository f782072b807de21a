// `phong-demo handout DIR`: the exercise's kit for students (grade/handout.h).
#include <iostream>

#include "app/command_line.h"
#include "app/commands.h"
#include "grade/handout.h"

namespace phong {
namespace {

const char kUsage[] = "usage: phong-demo handout DIR";
const char kDescription[] =
    "Writes what a lecturer hands out for the exercise into DIR (a new or empty folder): the\n"
    "starter phong.frag (shade() returns the ambient term alone, a TODO for each part of the\n"
    "sum), contract.glsl (what shade() is given) and a README for students. No solution: the\n"
    "project's shaders/phong.frag stays with the lecturer (docs/grading.md, \"The kit\").";

}  // namespace

int runHandoutCommand(const std::vector<std::string>& args) {
  std::vector<std::string> inputs;
  CLI::App app;
  setUpCommand(app, kUsage, kDescription);
  app.add_option("dir", inputs, "the kit's folder")->type_name("DIR");
  if (!parseCommandLine(app, "handout", args)) return kExitOk;
  if (inputs.size() != 1) throw UsageError("handout", "needs one folder to write the kit into");
  for (const std::string& file : writeHandout(inputs.front())) {
    std::cout << inputs.front() << "/" << file << "\n";
  }
  return kExitOk;
}

}  // namespace phong
