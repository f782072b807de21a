// The grade report's forms: the table a student reads, JSON, JUnit XML and Gradescope's
// results.json (grade/grade.h).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "grade/grade.h"
#include "util/text.h"

namespace phong {
namespace {

using json = nlohmann::ordered_json;

// "a, b, c": the names of a not-graded line.
std::string commaList(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i > 0 ? ", " : "") + items[i];
  return out;
}

std::string rgb(const std::array<int, 3>& c) {
  return "(" + std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " + std::to_string(c[2]) +
         ")";
}

}  // namespace

// What a kit's self-check is, said where it ran (GradeReport::kit).
std::string kitModeSentence(const GradeReport& r) {
  return "a self-check against the kit's reference frames (" + r.kit +
         "/reference): the score is the one the solution gives; the diagnosis names only the "
         "known mistakes, from their frames in the kit. The full diagnosis (each term drawn alone "
         "at the worst pixel, two mistakes at once, single edits) runs where the solution is.";
}

std::string changedRegionText(const CaseGrade& c) {
  if (c.box_x1 < 0) return "";
  return "x " + std::to_string(c.box_x0) + ".." + std::to_string(c.box_x1) + ", y " +
         std::to_string(c.box_y0) + ".." + std::to_string(c.box_y1);
}

std::string formatGradeReport(const GradeReport& r) {
  std::string out;
  char line[512];
  int name_width = 28;  // the frame suite's names fit; a lesson's step names may be longer
  for (const CaseGrade& c : r.cases) name_width = std::max(name_width, int(c.name.size()));
  name_width = std::min(name_width, 200);
  std::snprintf(line, sizeof line, "%-*s %-6s %12s %9s  %s\n", name_width, "case", "result",
                "over tol.", "max diff", "where");
  out += line;
  for (const CaseGrade& c : r.cases) {
    const std::string where = changedRegionText(c);
    std::snprintf(line, sizeof line, "%-*s %-6s %12lld %5d/255  %s\n", name_width, c.name.c_str(),
                  c.passed ? "pass" : "FAIL", c.bad_pixels, c.max_difference, where.c_str());
    out += line;
  }
  out += "score: " + std::to_string(r.passed) + "/" + std::to_string(r.cases.size()) + "\n";
  if (!r.kit.empty()) out += "mode: " + kitModeSentence(r) + "\n";
  if (!r.not_graded.empty()) {
    out += "not graded: " + std::to_string(r.not_graded.size()) +
           " case(s) drawn with the report's code as written (" + commaList(r.not_graded) +
           "); --report-exact-cases grades them\n";
  }
  if (!r.other_models.empty()) {
    out += "not graded: " + std::to_string(r.other_models.size()) +
           " case(s) of another lighting model or encoding (" + commaList(r.other_models) +
           "): the exercise is Phong's sum, written linear\n";
  }
  const std::vector<std::string> sentences = diagnosisSentences(r);
  for (std::size_t i = 0; i < sentences.size(); ++i) {
    out += std::string(i == 0 ? "diagnosis: " : "     also: ") + sentences[i] + "\n";
  }
  if (!r.worst) return out;
  out += worstPixelSentence(r) + "\n";
  if (!r.worst->terms.empty()) {
    // The student's own values there, term by term: where a term alone differs, it is marked.
    out += "the worst pixel term by term, each drawn alone:\n";
    std::size_t width = 0;
    for (const TermAtPixel& t : r.worst->terms) width = std::max(width, t.what.size());
    for (const TermAtPixel& t : r.worst->terms) {
      int apart = 0;
      for (std::size_t c = 0; c < 3; ++c)
        apart = std::max(apart, std::abs(t.yours[c] - t.expected[c]));
      out += "    " + t.what + std::string(width - t.what.size(), ' ') + "  yours " + rgb(t.yours) +
             ", expected " + rgb(t.expected) +
             (apart > 3 ? "  <- " + std::to_string(apart) + "/255 apart" : "") + "\n";
    }
  }
  // Where no known mistake explains it (a generated edit says where, not what the equations
  // give), the student needs the equations at that pixel.
  if (r.matches.empty() || r.matches.front().matched < r.explainable() || r.matches.front().edit) {
    const std::string command = worstPixelCommand(r);
    out += "the expected colour there" +
           (command.empty() ? std::string(":") : ", as `" + command + "` explains it:") + "\n";
    std::string table = formatPixelReport(r.worst->breakdown);
    for (std::size_t at = 0; at < table.size();) {
      const std::size_t end = table.find('\n', at);
      out += "    " + table.substr(at, end - at) + "\n";
      at = end == std::string::npos ? table.size() : end + 1;
    }
  }
  return out;
}

std::string matchSentence(const MistakeMatch& m, int failing) {
  if (m.edit) {
    // A generated mutant: the edit in words and in code, where the project's shader has it.
    const MatchedEdit& e = *m.edit;
    return "your frames match the project's shade() with " + e.says + " (" + e.op_what + "), in " +
           std::to_string(m.matched) + " of " + std::to_string(failing) +
           " failing cases: phong.frag line " + std::to_string(e.line) + ", in " + e.function +
           "(): `" + e.line_before + "` as `" + e.line_after + "`";
  }
  std::string what;
  if (m.names.size() == 1) {
    what = m.names[0] + " (" + m.says[0] + ")";
  } else {
    what = "two mistakes at once, ";
    for (std::size_t i = 0; i < m.names.size(); ++i) {
      what += (i == 0 ? "" : " and ") + m.names[i] + " (" + m.says[i] + ")";
    }
    what += ",";
  }
  return "your frames match " + what + " in " + std::to_string(m.matched) + " of " +
         std::to_string(failing) + " failing cases";
}

namespace {

// The best matches, at most three sentences. Where more than one explains as many cases, the
// cases cannot tell them apart, and the grader says so rather than guess (grade
// --mistake-matrix and --adequacy show which suites can).
std::string shortName(const MistakeMatch& m) {
  return m.edit ? "with " + m.edit->says + " (line " + std::to_string(m.edit->line) + ")"
                : m.name();
}

void addMatchSentences(const GradeReport& r, std::vector<std::string>& out) {
  std::size_t tied = 1;
  while (tied < r.matches.size() && r.matches[tied].matched == r.matches[0].matched) ++tied;
  std::size_t i = 0;
  if (tied > 1) {
    std::string others;
    const std::size_t named = std::min<std::size_t>(tied, 4);
    for (std::size_t k = 1; k < named; ++k) {
      others += (k == 1                            ? ""
                 : k + 1 == named && tied == named ? " and "
                                                   : ", ") +
                shortName(r.matches[k]);
    }
    if (tied > named) others += " and " + std::to_string(tied - named) + " more";
    out.push_back(matchSentence(r.matches[0], r.explainable()) + ", and equally " + others +
                  (tied == 2 ? ": these cases cannot tell the two apart"
                             : ": these cases cannot tell them apart"));
    i = tied;
  }
  for (std::size_t said = 0; i < r.matches.size() && said < 3; ++i, ++said) {
    out.push_back(matchSentence(r.matches[i], r.explainable()));
  }
}

}  // namespace

std::vector<std::string> diagnosisSentences(const GradeReport& r) {
  if (r.failing == 0) return {};
  std::vector<std::string> out;
  if (!r.diagnosis_cut_short.empty()) {
    if (!r.degenerate.empty()) out.push_back(r.degenerate);
    out.push_back(r.diagnosis_cut_short);
    return out;
  }
  const std::string isolated =
      r.isolated.empty() ? "" : "drawn one light and one term at a time: " + r.isolated;
  // What explains every failing case that shows the scene comes first: a known mistake (or
  // two), then the cases whose frames show nothing, said as what they are.
  if (r.explainable() > 0 && !r.matches.empty() && r.matches.front().matched >= r.explainable()) {
    addMatchSentences(r, out);
    if (!r.degenerate.empty()) out.push_back(r.degenerate);
    if (!isolated.empty()) out.push_back(isolated);
    return out;
  }
  if (!r.degenerate.empty()) out.push_back(r.degenerate);
  if (r.explainable() == 0) return out;  // nothing else to explain
  if (r.matches.empty()) {
    std::string none = "no known mistake matches";
    if (!isolated.empty()) {
      out.push_back(none + "; " + isolated);
      return out;
    }
    none += "; the failing cases say which terms differ:";
    for (const CaseGrade& c : r.cases) {
      if (!c.passed) none += " " + c.name;
    }
    out.push_back(none);
    return out;
  }
  // No mistake explains them all: the lights and terms that differ, then the partial matches.
  if (!isolated.empty()) out.push_back(isolated);
  addMatchSentences(r, out);
  return out;
}

std::string worstPixelSentence(const GradeReport& r) {
  if (!r.worst) return "";
  const WorstPixel& w = *r.worst;
  return "worst pixel: (" + std::to_string(w.x) + ", " + std::to_string(w.y) + ") of " +
         w.case_name + ", " + std::to_string(w.difference) + "/255 apart: yours " + rgb(w.actual) +
         ", expected " + rgb(w.expected) + (w.breakdown.surface ? "" : " (the background)");
}

std::string worstPixelCommand(const GradeReport& r) {
  if (!r.worst || r.worst->scene_file.empty()) return "";
  const WorstPixel& w = *r.worst;
  return "phong-demo inspect " + std::filesystem::path(w.scene_file).lexically_normal().string() +
         " --width " + std::to_string(w.breakdown.scene.render.width) + " --height " +
         std::to_string(w.breakdown.scene.render.height) + " --pixel " + std::to_string(w.x) + " " +
         std::to_string(w.y);
}

std::string formatGradeReportJson(const GradeReport& r) {
  json cases = json::array();
  for (const CaseGrade& c : r.cases) {
    cases.push_back(
        {{"name", c.name},
         {"passed", c.passed},
         {"bad_pixels", c.bad_pixels},
         {"max_difference", c.max_difference},
         {"changed_region",
          c.box_x1 < 0 ? json(nullptr) : json::array({c.box_x0, c.box_y0, c.box_x1, c.box_y1})}});
  }
  json matches = json::array();
  for (const MistakeMatch& m : r.matches) {
    std::string says;
    for (const std::string& part : m.says) says += (says.empty() ? "" : "; and ") + part;
    json match = {{"mistake", m.name()},
                  {"mistakes", m.names},
                  {"says", says},
                  {"matched", m.matched},
                  {"sentence", matchSentence(m, r.explainable())}};
    if (m.edit) {
      match["edit"] = {
          {"id", m.edit->id},     {"operator", m.edit->op_what},   {"function", m.edit->function},
          {"line", m.edit->line}, {"before", m.edit->line_before}, {"after", m.edit->line_after}};
    }
    matches.push_back(std::move(match));
  }
  json out = {{"score", {r.passed, r.cases.size()}},
              {"failing", r.failing},
              {"flat", r.flat},
              {"cases", cases},
              {"not_graded", r.not_graded},
              {"other_models", r.other_models},
              {"isolated", r.isolated},
              {"degenerate", r.degenerate},
              {"diagnosis_cut_short", r.diagnosis_cut_short},
              {"mode", r.kit.empty() ? "solution" : "kit"},
              {"kit", r.kit},
              {"diagnosis", matches}};
  if (r.worst) {
    const WorstPixel& w = *r.worst;
    out["worst_pixel"] = {{"case", w.case_name},
                          {"pixel", {w.x, w.y}},
                          {"difference", w.difference},
                          {"yours", w.actual},
                          {"expected", w.expected},
                          {"breakdown", json::parse(formatPixelReportJson(w.breakdown))}};
    json terms = json::array();
    for (const TermAtPixel& t : w.terms) {
      terms.push_back({{"term", t.what}, {"yours", t.yours}, {"expected", t.expected}});
    }
    out["worst_pixel"]["terms"] = terms;
  }
  return out.dump(-1, ' ', false, json::error_handler_t::replace) + "\n";
}

std::string formatGradeReportJunit(const GradeReport& r) {
  const std::vector<std::string> sentences = diagnosisSentences(r);
  const std::string diagnosis = sentences.empty() ? "" : sentences.front();
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<testsuite name=\"phong-demo grade\" tests=\"" + std::to_string(r.cases.size()) +
         "\" failures=\"" + std::to_string(r.failing) + "\">\n";
  for (const CaseGrade& c : r.cases) {
    out += "  <testcase classname=\"grade\" name=\"" + markupEscaped(utf8Repaired(c.name)) + "\"";
    if (c.passed) {
      out += "/>\n";
      continue;
    }
    out += ">\n    <failure message=\"" + markupEscaped(utf8Repaired(diagnosis)) + "\">" +
           std::to_string(c.bad_pixels) + " pixels over the tolerance, at most " +
           std::to_string(c.max_difference) + "/255</failure>\n  </testcase>\n";
  }
  return out + "</testsuite>\n";
}

std::string formatGradeReportGradescope(const GradeReport& r) {
  json tests = json::array();
  for (const CaseGrade& c : r.cases) {
    std::string output = c.passed ? "passes"
                                  : std::to_string(c.bad_pixels) +
                                        " pixels over the tolerance, at most " +
                                        std::to_string(c.max_difference) + "/255";
    if (!c.passed && c.box_x1 >= 0) output += ", in " + changedRegionText(c);
    tests.push_back({{"name", c.name},
                     {"score", c.passed ? 1 : 0},
                     {"max_score", 1},
                     {"status", c.passed ? "passed" : "failed"},
                     {"output", output},
                     {"visibility", "visible"}});
  }
  std::string output = "score: " + std::to_string(r.passed) + "/" + std::to_string(r.cases.size());
  if (!r.kit.empty()) output += "\n" + kitModeSentence(r);
  for (const std::string& sentence : diagnosisSentences(r)) output += "\n" + sentence;
  if (r.worst) output += "\n" + worstPixelSentence(r);
  if (!r.not_graded.empty()) {
    output += "\nnot graded (the report's code as written): " + commaList(r.not_graded);
  }
  const json out = {{"score", r.passed},       {"max_score", r.cases.size()},   {"output", output},
                    {"visibility", "visible"}, {"stdout_visibility", "hidden"}, {"tests", tests}};
  return out.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

std::string formatGradescopeNotGraded(const std::string& why) {
  const json out = {{"score", 0},
                    {"output", why},
                    {"visibility", "visible"},
                    {"stdout_visibility", "hidden"},
                    {"tests", json::array()}};
  return out.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

}  // namespace phong
