#include "grade/report_html.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <utility>

#include "image/image_diff.h"
#include "util/error.h"
#include "util/files.h"
#include "util/paths.h"
#include "util/text.h"

namespace phong {
namespace {

namespace fs = std::filesystem;

const char* const kRoles[] = {"expected", "actual", "diff"};

}  // namespace

// assets/report/<name>, the one style and script of both reports (not a copy of them here).
std::string readReportAsset(const std::string& name, const std::string& closing_tag) {
  const std::string path = dataDirectory() + "/assets/report/" + name;
  std::string text = readFileText(path, kMiB, "report styles and scripts");
  // Inlined as it is: its closing tag, in any case, would end the <style> or <script> early.
  std::string lower = text;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if (lower.find(closing_tag) != std::string::npos) {
    throw Error(path, "holds " + closing_tag + ", which would end the report's inlined copy");
  }
  return text;
}

namespace {

std::string imageTag(const std::string& src, const char* alt, const char* css,
                     const ImageRGBA8& image, int scale) {
  return "<img src=\"" + markupEscaped(src) + "\" alt=\"" + alt + "\"" +
         (css[0] ? std::string(" class=\"") + css + "\"" : "") + " width=\"" +
         std::to_string(image.width * scale) + "\" height=\"" +
         std::to_string(image.height * scale) + "\">";
}

std::string summaryTable(const GradeReport& r) {
  std::string out =
      "<table class=\"summary\"><thead><tr><th>case</th><th>result</th>"
      "<th>pixels over tolerance</th><th>max diff</th><th>where</th></tr></thead><tbody>\n";
  for (const CaseGrade& c : r.cases) {
    const std::string name = markupEscaped(c.name);
    out += "<tr data-case=\"" + name + "\"" + (c.passed ? "" : " class=\"failed\"") + "><td>" +
           (c.passed ? name
                     : "<a href=\"#case-" + markupEscaped(urlPathSegment(c.name)) + "\">" + name +
                           "</a>") +
           "</td><td class=\"" + (c.passed ? "passed\">pass" : "failed\">FAIL") +
           "</td><td class=\"number\">" + std::to_string(c.bad_pixels) +
           "</td><td class=\"number\">" + std::to_string(c.max_difference) + "/255</td><td>" +
           markupEscaped(changedRegionText(c)) + "</td></tr>\n";
  }
  return out + "</tbody><tfoot><tr><td colspan=\"5\">score: " + std::to_string(r.passed) + "/" +
         std::to_string(r.cases.size()) + "</td></tr></tfoot></table>\n";
}

std::string caseSection(const CaseGrade& c) {
  const std::string folder = urlPathSegment(c.name) + "/";
  // Small frames (the grader's 160×120) shown at twice their size, pixels kept square.
  const int scale = std::max(1, 320 / std::max(1, c.expected.width));
  std::string out = "<div class=\"case\" id=\"case-" + markupEscaped(urlPathSegment(c.name)) +
                    "\"><h3>" + markupEscaped(c.name) + ": FAIL</h3><p>" +
                    std::to_string(c.bad_pixels) + " pixels over the tolerance, at most " +
                    std::to_string(c.max_difference) + "/255";
  const std::string where = changedRegionText(c);
  if (!where.empty()) out += ", at " + where;
  out += ".</p>\n<div class=\"row\">";
  out += "<div class=\"compare\" data-compare><div class=\"compare-view\">" +
         imageTag(folder + "expected.png", "expected", "compare-expected", c.expected, scale) +
         imageTag(folder + "actual.png", "actual", "compare-actual", c.actual, scale) +
         "<div class=\"compare-handle\" hidden></div></div>"
         "<div class=\"compare-controls\" hidden><span>actual</span><input type=\"range\" "
         "class=\"compare-slider\" min=\"0\" max=\"100\" value=\"50\" aria-label=\"where the "
         "actual frame gives way to the expected one\"><span>expected</span><button "
         "type=\"button\" class=\"compare-flicker\" aria-pressed=\"false\">flicker</button>"
         "<span class=\"compare-showing\" aria-live=\"polite\"></span></div></div>\n";
  for (const char* role : kRoles) {
    out += "<figure><a href=\"" + markupEscaped(folder + role + ".png") + "\">" +
           imageTag(folder + role + ".png", role, "", c.expected, scale) + "</a><figcaption>" +
           role + "</figcaption></figure>";
  }
  return out + "</div></div>\n";
}

}  // namespace

std::string formatGradeReportHtml(const GradeReport& r, const GradeJob& job, const std::string& css,
                                  const std::string& js) {
  char rule[160];
  std::snprintf(rule, sizeof rule,
                "A case passes when at most %g %% of its pixels differ by more than %d/255 in "
                "some channel.",
                job.max_bad_percent, job.tolerance);
  const std::string student = markupEscaped(utf8Repaired(job.student));
  std::string out =
      "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + student +
      ": phong-demo grade</title>\n<style>\n" + css +
      "</style></head><body>\n<h1>phong-demo grade</h1>\n<p><code>" + student +
      (r.kit.empty() ? "</code> against the project's <code>shaders/phong.frag</code>, "
                     : "</code>: " + markupEscaped(utf8Repaired(kitModeSentence(r))) + " ") +
      std::to_string(r.cases.size()) + " cases at " + std::to_string(job.width) + "×" +
      std::to_string(job.height) + ": <b>score " + std::to_string(r.passed) + "/" +
      std::to_string(r.cases.size()) + "</b>. " + rule + "</p>\n";
  out += "<h2>Summary</h2>\n" + summaryTable(r);
  out += "<h2>Diagnosis</h2>\n";
  const std::vector<std::string> sentences = diagnosisSentences(r);
  if (sentences.empty()) {
    out += "<p class=\"passed\">Every case passes: nothing to diagnose.</p>\n";
  } else {
    out += "<div class=\"diagnosis\">";
    for (std::size_t i = 0; i < sentences.size(); ++i) {
      out += std::string("<p>") + (i == 0 ? "<b>diagnosis:</b> " : "also: ") +
             markupEscaped(sentences[i]) + "</p>";
    }
    out += "</div>\n";
    if (r.worst) {
      out += "<h2>Worst pixel</h2>\n<p>" + markupEscaped(worstPixelSentence(r)) + ".";
      const std::string command = worstPixelCommand(r);
      if (!command.empty()) out += " <code>" + markupEscaped(command) + "</code> explains it.";
      out += "</p>\n<pre class=\"breakdown\">" +
             markupEscaped(formatPixelReport(r.worst->breakdown)) + "</pre>\n";
    }
    out +=
        "<h2>Failing cases</h2>\n<p>Drag across a case's frames, or move its slider: "
        "the student's frame (actual) shows left of it, the project's (expected) right. "
        "<i>flicker</i> alternates the two whole.</p>\n";
    for (const CaseGrade& c : r.cases) {
      if (!c.passed) out += caseSection(c);
    }
  }
  return out + "<script>\n" + js + "</script>\n</body></html>\n";
}

void writeGradeReport(const GradeReport& report, const GradeJob& job, const std::string& dir) {
  // Every byte first: a failure here (an asset, an encoder) writes nothing at all.
  const std::string html =
      formatGradeReportHtml(report, job, readReportAsset("report.css", "</style"),
                            readReportAsset("compare.js", "</script"));
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> files;
  files.emplace_back(dir + "/index.html", std::vector<std::uint8_t>(html.begin(), html.end()));
  std::vector<std::string> folders = {dir};
  for (const CaseGrade& c : report.cases) {
    if (c.passed) continue;
    if (c.expected.empty() || c.actual.empty()) {
      throw Error(dir, c.name + ": the grade kept no frames (GradeJob::keep_frames is off)");
    }
    folders.push_back(dir + "/" + c.name);
    const ImageRGBA8 diff = toleranceHeatMap(c.expected, c.actual, job.tolerance);
    const ImageRGBA8* images[] = {&c.expected, &c.actual, &diff};
    for (int i = 0; i < 3; ++i) {
      const std::string path = folders.back() + "/" + kRoles[i] + ".png";
      files.emplace_back(path, encodePngChecked(*images[i], path));
    }
  }
  std::vector<std::string> inputs = {job.student};
  for (const CaseGrade& c : report.cases) inputs.push_back(c.file);
  for (const auto& file : files) refuseOverwritingInputs(file.first, inputs);

  MadeFolders made("the report");
  for (const std::string& folder : folders) made.make(folder);
  StagedFiles staged;
  for (auto& file : files) staged.add(file.first, std::move(file.second));
  staged.commit();
  made.keep();
}

}  // namespace phong
