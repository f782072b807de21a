// A kit's self-check data (docs/grading.md, "The kit"): the solution's frame of each graded case,
// and each known mistake's frame where it differs from the solution's, drawn by `phong-demo
// handout` into the kit's reference/ folder. `phong-demo grade` in a kit compares a student's
// frames with these and names the catalogue's mistakes from them, where the solution is not.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "grade/grade.h"
#include "image/image.h"

namespace phong {

// The kit's folder of frames, and its index file inside it.
constexpr char kKitFramesFolder[] = "reference";
constexpr char kKitIndexFile[] = "reference/kit.json";

struct KitFrames {
  std::string folder;  // the kit
  int width = 0, height = 0, tolerance = 0;
  double max_bad_percent = 0.0;
  std::vector<std::string> cases;     // the graded cases' names, in the suite's order
  std::vector<ImageRGBA8> reference;  // the solution's frame of each
  struct Mistake {
    std::string name, says;                // a catalogue mistake's, or report_exact
    std::map<std::size_t, ImageRGBA8> at;  // its frame of each case it changes, by case index
  };
  std::vector<Mistake> mistakes;
};

// Draws the job's suite with the solution and every mistake (drawMistakeFrames) and writes the
// frames and kit.json under `kit_folder`/reference. Returns the files written, relative to the
// kit. Throws phong::Error.
std::vector<std::string> writeKitFrames(const std::string& kit_folder, const GradeJob& job);

// Reads a kit's frames strictly; throws phong::Error(file, ...) naming what is wrong.
KitFrames readKitFrames(const std::string& kit_folder);

// The kit `student` is in: the first of its folder and the folders above it that holds
// reference/kit.json; "" where none does.
std::string kitHolding(const std::string& student);

}  // namespace phong
