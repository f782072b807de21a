// The code a lesson step is about (docs/lessons.md, "code"): a function of shaders/phong.frag,
// or a part of the report's code as written (assets/report/report_code.glsl), with the lines
// the step is about highlighted. Slides (`render --code`) and the viewer show it beside the
// caption. The excerpt is cut from the file when the lesson is read, so that it is the code as
// it is, and a step whose function or highlighted text is no longer there is refused.
#pragma once

#include <string>
#include <vector>

namespace phong {

// A step's "code" entry as written.
struct StepCode {
  std::string file;     // resolved against the lesson's folder
  std::string written;  // the path as the lesson gives it, for messages
  std::string part;     // a function's name, or a `// part: NAME` section's
  std::string label;    // what the excerpt's title calls the file; "": the file's name
  // "": the file as it is; "report_exact" or "blinn_phong": the file as that model draws it,
  // with the edits of the mistake catalogue beside it (shaders/mistakes.json, "models").
  std::string model;
  std::vector<std::string> highlight;  // each marks the lines of the part that hold it
};

struct CodeExcerpt {
  std::string title;   // "phong.frag: attenuation()", "the report's code as written: attenuation"
  int first_line = 1;  // the file's line number of lines[0]
  std::vector<std::string> lines;
  std::vector<bool> highlighted;  // one per line
};

// The part of `text` (the file `code.file`) that `code` names: a `// part: NAME` line up to
// the next such line or the end (blank lines at its end left out), or else the function NAME,
// from the `//` comment lines just above its signature to its closing brace. Throws
// phong::Error(code.written, ...) when there is no such part, or a highlight is in none of its
// lines.
CodeExcerpt cutCodeExcerpt(const std::string& text, const StepCode& code);

}  // namespace phong
