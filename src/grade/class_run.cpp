#include "grade/class_run.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>

#include <nlohmann/json.hpp>

#include "grade/report_html.h"
#include "grade/sandbox.h"
#include "process/child_process.h"
#include "util/error.h"
#include "util/files.h"
#include "util/interrupt.h"
#include "util/paths.h"
#include "util/text.h"

namespace phong {
namespace {

namespace fs = std::filesystem;

// What one student's `grade FILE --json` said.
struct StudentResult {
  int passed = 0, cases = 0;
  int exit_code = 0;
  std::string outcome;                // "graded", "does not build", "did not finish", "failed"
  std::string diagnosis;              // the best-matching mistake, or why it was not graded
  std::vector<std::string> mistakes;  // every mistake named first in the diagnosis (a pair: two)
};

StudentResult interpret(int exit_code, const std::string& out, const std::string& err) {
  StudentResult result;
  result.exit_code = exit_code;
  const auto first_error = [&] {
    std::string line = err.substr(0, err.find('\n'));
    const std::string prefix = "phong-demo: error: ";
    if (line.rfind(prefix, 0) == 0) line.erase(0, prefix.size());
    return line;
  };
  const nlohmann::json doc = nlohmann::json::parse(out, nullptr, false);
  if (exit_code == kExitUnfinished && doc.is_object() && doc.contains("unfinished")) {
    result.outcome = "did not finish";
    result.diagnosis = doc["unfinished"].get<std::string>();
    return result;
  }
  if ((exit_code == kExitOk || exit_code == kExitFailure) && doc.is_object() &&
      doc.contains("score")) {
    result.outcome = "graded";
    result.passed = doc["score"][0].get<int>();
    result.cases = doc["score"][1].get<int>();
    const nlohmann::json& diagnosis = doc["diagnosis"];
    // The failing cases a mistake can explain: those whose frames show the scene.
    const int explainable = doc["failing"].get<int>() - doc.value("flat", 0);
    // "your frames are black in 30 of 30 cases", without what follows its colon.
    const std::string flat = doc.value("degenerate", std::string());
    if (result.passed == result.cases) {
      result.diagnosis = "full marks";
    } else if (diagnosis.is_array() && !diagnosis.empty()) {
      const nlohmann::json& best = diagnosis[0];
      result.diagnosis = best["mistake"].get<std::string>() + " (" +
                         std::to_string(best["matched"].get<int>()) + " of " +
                         std::to_string(explainable) + " failing cases)";
      if (!flat.empty()) result.diagnosis += "; " + flat.substr(0, flat.find(':'));
      // A pair counts as each of its two mistakes in the class's summary, and a mistake
      // counts only where it explains all of the student's failing cases.
      if (best["matched"].get<int>() >= explainable) {
        for (const nlohmann::json& name : best["mistakes"]) {
          result.mistakes.push_back(name.get<std::string>());
        }
      }
    } else if (!flat.empty()) {
      result.diagnosis = flat.substr(0, flat.find(':'));
    } else if (doc.value("diagnosis_cut_short", std::string()) != "") {
      result.diagnosis = "diagnosis cut short";
    } else {
      result.diagnosis = "no known mistake matches";
    }
    return result;
  }
  if (exit_code == kExitUsage) {
    result.outcome = "does not build";
    result.diagnosis = first_error();
    return result;
  }
  result.outcome = "failed";
  result.diagnosis = err.empty() ? "exit " + std::to_string(exit_code) : first_error();
  return result;
}

// RFC 4180, and a cell a spreadsheet would take for a formula (= + - @, a tab or a CR first)
// made text with a leading apostrophe, as OWASP recommends against formula injection.
std::string csvField(const std::string& raw) {
  std::string text = utf8Repaired(raw);
  if (!text.empty() && std::string("=+-@\t\r").find(text[0]) != std::string::npos) {
    text = "'" + text;
  }
  if (text.find_first_of(",\"\n\r") == std::string::npos && text == raw) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string classPage(const std::vector<Submission>& submissions,
                      const std::vector<StudentResult>& results, const std::string& summary) {
  std::string rows;
  for (std::size_t i = 0; i < submissions.size(); ++i) {
    const StudentResult& r = results[i];
    const bool page = r.outcome == "graded";
    const std::string name = markupEscaped(utf8Repaired(submissions[i].student));
    rows +=
        "<tr class=\"" + std::string(r.passed == r.cases && page ? "pass" : "fail") + "\"><td>" +
        (page
             ? "<a href=\"" + urlPathSegment(submissions[i].slug) + "/index.html\">" + name + "</a>"
             : name) +
        "</td><td>" +
        (page ? std::to_string(r.passed) + "/" + std::to_string(r.cases) : "&mdash;") +
        "</td><td>" +
        markupEscaped(
            utf8Repaired(r.outcome == "graded" ? r.diagnosis : r.outcome + ": " + r.diagnosis)) +
        "</td></tr>\n";
  }
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>phong-demo "
         "grade: the class</title>\n<style>\n" +
         readReportAsset("report.css", "</style") +
         "\n</style></head><body>\n<h1>The class</h1>\n<pre>" + markupEscaped(summary) +
         "</pre>\n<table class=\"summary\"><thead><tr><th>student</th><th>score</th>"
         "<th>diagnosis</th></tr></thead><tbody>\n" +
         rows + "</tbody></table>\n</body></html>\n";
}

// The class as the terminal shows it after the students' lines.
std::string classSummary(const std::vector<Submission>& submissions,
                         const std::vector<StudentResult>& results, std::size_t not_submissions) {
  std::map<std::string, int> scores, mistakes, outcomes;
  int full = 0;
  for (const StudentResult& r : results) {
    if (r.outcome == "graded") {
      scores[std::to_string(r.passed) + "/" + std::to_string(r.cases)] += 1;
      full += r.passed == r.cases;
    } else {
      outcomes[r.outcome] += 1;
    }
    for (const std::string& m : r.mistakes) mistakes[m] += 1;
  }
  std::string out = "class: " + std::to_string(submissions.size()) + " submissions, " +
                    std::to_string(full) + " with full marks" +
                    (not_submissions == 0 ? std::string()
                                          : "; " + std::to_string(not_submissions) +
                                                " other entries, not submissions (listed above)") +
                    "\n";
  std::vector<std::pair<std::string, int>> ordered(scores.begin(), scores.end());
  std::sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) {
    const int x = std::stoi(a.first), y = std::stoi(b.first);
    return x != y ? x > y : a.first < b.first;
  });
  for (const auto& [score, count] : ordered) {
    out += "  " + score + std::string(std::max<std::size_t>(1, 8 - score.size()), ' ') +
           std::string(std::size_t(std::min(count, 60)), '#') + " " + std::to_string(count) + "\n";
  }
  std::vector<std::pair<std::string, int>> by_count(mistakes.begin(), mistakes.end());
  std::stable_sort(by_count.begin(), by_count.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  for (const auto& [mistake, count] : by_count) {
    out += "  mistake " + mistake + ": " + std::to_string(count) +
           (count == 1 ? " student\n" : " students\n");
  }
  for (const auto& [outcome, count] : outcomes) {
    out += "  " + outcome + ": " + std::to_string(count) + "\n";
  }
  return out;
}

// Each student's own `phong-demo grade FILE --json`, --jobs at a time: a child that dies with
// this run (Ctrl+C, SIGTERM, kill -9 of it), with its own sandbox under it. A child that cannot
// be started (the system's limit on processes) is tried again once one has ended; with none
// running, the student is said not graded, and the class goes on.
void runGradings(const std::string& exe, const std::vector<Submission>& submissions,
                 const ClassOptions& options, std::vector<StudentResult>& results,
                 const std::function<void(std::size_t)>& print) {
  ChildGroup children("the class was not graded");
  // The mutants' frames once for the whole class, before any student: else the first --jobs
  // students would each draw them.
  // Each child's drawing (the mutants' too, under the same memory limit) on its share of the cores
  // (llvmpipe takes them all by default): as fast in all, and a memory limit sized to it
  // (grade/sandbox.h).
  if (const char* set = std::getenv("LP_NUM_THREADS"); set == nullptr || *set == '\0') {
    ::setenv("LP_NUM_THREADS", std::to_string(drawingThreads(options.jobs)).c_str(), 1);
  }
  ChildSpec draw;
  draw.argv = {exe, "grade", "--draw-mutants"};
  draw.argv.insert(draw.argv.end(), options.grade_args.begin(), options.grade_args.end());
  children.start(draw);
  children.waitAny();
  std::map<int, std::size_t> student_of_child;
  std::size_t next = 0;
  // False when no child could be made now.
  const auto launch = [&](std::size_t i) {
    const Submission& s = submissions[i];
    if (!s.problem.empty()) {
      results[i].outcome = "not graded";
      results[i].diagnosis = s.problem;
      print(i);
      return true;
    }
    ChildSpec spec;
    spec.argv = {exe, "grade", s.file, "--json"};
    spec.argv.insert(spec.argv.end(), options.grade_args.begin(), options.grade_args.end());
    if (!options.report_dir.empty()) {
      spec.argv.push_back("--report");
      spec.argv.push_back(options.report_dir + "/" + s.slug);
    }
    spec.output = ChildSpec::Output::Capture;
    try {
      student_of_child[children.start(spec)] = i;
    } catch (const Interrupted&) {
      throw;
    } catch (const Error& error) {
      if (children.running() > 0) return false;  // again when one has ended
      results[i].outcome = "not graded";
      results[i].diagnosis = error.what();
      print(i);
    }
    return true;
  };
  while (next < submissions.size() || children.running() > 0) {
    while (next < submissions.size() && int(children.running()) < options.jobs) {
      if (!launch(next)) break;
      ++next;
    }
    if (children.running() == 0) continue;
    const auto [id, child] = children.waitAny();
    const std::size_t i = student_of_child.at(id);
    const int code =
        child.kind == ChildOutcome::Kind::Exited ? child.exit_code : 128 + child.signal;
    results[i] = interpret(code, child.out, child.err);
    print(i);
  }
}

}  // namespace

namespace {

// One class run at a time into a report folder: an flock on DIR/.phong-demo-class-report.lock,
// held while this run lives (the kernel lets it go however the run ends, kill -9 included).
class ReportLock {
 public:
  explicit ReportLock(const std::string& report_dir) {
    if (report_dir.empty()) return;
    const std::string path = report_dir + "/.phong-demo-class-report.lock";
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd_ < 0) throw Error(path, std::string("cannot lock the report: ") + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      fd_ = -1;
      throw Error(report_dir,
                  "another class run is writing this report; wait for it, or give another "
                  "--report folder");
    }
  }
  ~ReportLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  ReportLock(const ReportLock&) = delete;
  ReportLock& operator=(const ReportLock&) = delete;

 private:
  int fd_ = -1;
};

// A name's extension is .frag whatever its case, and whatever spaces end the name ("gus.frag ").
bool fragName(std::string name) {
  while (!name.empty() && (name.back() == ' ' || name.back() == '\t')) name.pop_back();
  if (name.size() < 6) return false;
  std::string ext = name.substr(name.size() - 5);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".frag";
}

// Why an entry of a class (or of a student's folder) is skipped, "" for a shader to consider.
std::string skipReason(const fs::directory_entry& entry) {
  const std::string name = entry.path().filename().string();
  std::error_code ec;
  if (name == "__MACOSX") return "a macOS zip's resource folder, skipped";
  if (!name.empty() && name[0] == '.') return "hidden, skipped";
  if (entry.is_symlink(ec) && !fs::exists(entry.path(), ec)) return "a link to nothing";
  if (fs::exists(entry.path() / kClassReportMark, ec)) {
    return "the report of an earlier class run, skipped";
  }
  if (entry.is_directory(ec)) return "";
  if (!entry.is_regular_file(ec)) return "not a regular file (a FIFO, a socket or a device)";
  if (!fragName(name)) return "not a shader (a submission is a .frag, or a folder holding one)";
  return "";
}

}  // namespace

std::vector<Submission> findSubmissions(const std::string& folder,
                                        std::vector<std::string>* not_submissions) {
  std::vector<Submission> out;
  std::vector<std::string> skipped;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (const std::string why = skipReason(entry); !why.empty()) {
      skipped.push_back(name + ": " + why);
      continue;
    }
    std::error_code kind_ec;
    if (!entry.is_directory(kind_ec)) {
      std::string stem = name.substr(0, name.find_last_of('.'));
      Submission submission{stem, entry.path().string(), "", name, ""};
      if (name.size() < 5 || name.compare(name.size() - 5, 5, ".frag") != 0) {
        skipped.push_back(name + ": taken as a submission (its name is not quite .frag)");
      }
      out.push_back(std::move(submission));
      continue;
    }
    std::vector<std::string> frags, others;
    for (const auto& inner : fs::directory_iterator(entry.path(), ec)) {
      if (skipReason(inner).empty() && !inner.is_directory(kind_ec)) {
        frags.push_back(inner.path().string());
      }
    }
    std::sort(frags.begin(), frags.end());
    Submission submission{name, frags.empty() ? "" : frags.front(), "", name + "/", ""};
    if (frags.empty()) submission.problem = "holds no .frag file";
    if (frags.size() > 1) {
      const auto phong = std::find_if(frags.begin(), frags.end(), [](const std::string& f) {
        return fs::path(f).filename() == "phong.frag";
      });
      if (phong != frags.end()) {
        submission.file = *phong;
      } else {
        submission.problem =
            "holds " + std::to_string(frags.size()) + " .frag files and none is phong.frag";
      }
    }
    out.push_back(std::move(submission));
  }
  if (ec) throw Error(folder, "cannot list the submissions: " + ec.message());
  // Two entries that would be one student (dup.frag and dup/): each is named by its entry.
  std::map<std::string, int> uses;
  for (const Submission& s : out) ++uses[s.student];
  for (Submission& s : out) {
    if (uses[s.student] > 1) s.student = s.entry;
  }
  std::sort(out.begin(), out.end(),
            [](const Submission& a, const Submission& b) { return a.student < b.student; });
  // Report pages by a slug of ASCII letters, digits, - and _, unique ("dup", "dup-2"), never by
  // the raw name (a name may be "index.html", "..", or bytes no browser takes).
  std::map<std::string, int> slugs;
  for (Submission& s : out) {
    std::string slug;
    for (const char c : s.student) {
      const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
      if (static_cast<unsigned char>(c) < 0x80 && keep) {
        slug += c;
      } else if (slug.empty() || slug.back() != '_') {
        slug += '_';
      }
    }
    if (slug.size() > 60) slug.resize(60);
    if (slug.empty() || slug == "_" || slug == "index") slug = "student_" + slug;
    const int n = ++slugs[slug];
    s.slug = n == 1 ? slug : slug + "-" + std::to_string(n);
  }
  std::sort(skipped.begin(), skipped.end());
  if (not_submissions) *not_submissions = skipped;
  if (out.empty()) {
    throw Error(folder, "holds no submissions (a .frag each, or a folder each holding one)" +
                            std::string(skipped.empty() ? "" : "; " + skipped.front()));
  }
  return out;
}

int gradeClass(const ClassOptions& options) {
  std::vector<std::string> not_submissions;
  const std::vector<Submission> submissions = findSubmissions(options.folder, &not_submissions);
  // The students' files are read by the children, not here: the outputs are checked against
  // them by name before anything runs.
  std::vector<std::string> inputs;
  for (const Submission& s : submissions) inputs.push_back(s.file);
  if (!options.csv.empty()) refuseOverwritingInputs(options.csv, inputs);
  if (!options.report_dir.empty()) {
    refuseOverwritingInputs(options.report_dir + "/index.html", inputs);
    if (sameFile(options.report_dir, options.folder)) {
      throw Error(options.report_dir, "is the submissions' folder: the report goes elsewhere");
    }
  }
  // No output inside the class (the next run would grade it) or inside another output.
  const auto inside = [](const std::string& path, const std::string& folder) {
    std::error_code ec;
    const fs::path p = fs::weakly_canonical(path, ec), f = fs::weakly_canonical(folder, ec);
    const auto [end, _] = std::mismatch(f.begin(), f.end(), p.begin(), p.end());
    return end == f.end();
  };
  for (const std::string& output : {options.csv, options.report_dir}) {
    if (!output.empty() && inside(output, options.folder)) {
      throw Error(output, "is inside the class folder " + options.folder +
                              ": the next run would take it for a submission");
    }
  }
  if (!options.csv.empty() && !options.report_dir.empty() &&
      inside(options.csv, options.report_dir)) {
    throw Error(options.csv, "is inside the report folder " + options.report_dir +
                                 ": one output would write over the other");
  }
  const std::string exe = executablePath();
  if (exe.empty()) throw Error("/proc/self/exe", "cannot find the program itself");
  std::vector<StudentResult> results(submissions.size());
  MadeFolders made("the report");
  if (!options.report_dir.empty()) made.make(options.report_dir);
  const ReportLock lock(options.report_dir);
  for (const std::string& line : not_submissions) {
    std::printf("not a submission: %s\n", terminalSafe(line).c_str());
  }

  // A student's name and what their grading said reach the terminal escaped: no name can move
  // the cursor or erase the line above it. Columns by display width, not bytes.
  std::size_t name_width = 8;
  for (const Submission& s : submissions) {
    name_width = std::max(name_width, displayWidth(terminalSafe(s.student)));
  }
  const auto print = [&](std::size_t i) {
    const StudentResult& r = results[i];
    const std::string score =
        r.outcome == "graded" ? std::to_string(r.passed) + "/" + std::to_string(r.cases) : "-";
    const std::string name = terminalSafe(submissions[i].student);
    std::printf(
        "%s%s %7s  %s\n", name.c_str(), std::string(name_width - displayWidth(name), ' ').c_str(),
        score.c_str(),
        terminalSafe(r.outcome == "graded" ? r.diagnosis : r.outcome + ": " + r.diagnosis).c_str());
    std::fflush(stdout);
  };

  runGradings(exe, submissions, options, results, print);

  const std::string summary = classSummary(submissions, results, not_submissions.size());
  std::printf("%s", summary.c_str());
  // Each output on its own: one that cannot be written (a full disk, a folder in its place)
  // never loses another, and the run says which.
  bool outputs_written = true;
  const auto write = [&](const std::string& path, const std::string& text, const char* what) {
    try {
      writeFileAtomic(path, std::vector<std::uint8_t>(text.begin(), text.end()));
    } catch (const Error& error) {
      std::fprintf(stderr, "phong-demo: error: %s (the %s; the other outputs are written)\n",
                   terminalSafe(error.what()).c_str(), what);
      outputs_written = false;
    }
  };
  if (!options.csv.empty()) {
    std::string csv = "student,file,passed,cases,outcome,diagnosis\n";
    for (std::size_t i = 0; i < submissions.size(); ++i) {
      const StudentResult& r = results[i];
      csv += csvField(submissions[i].student) + "," + csvField(submissions[i].file) + "," +
             std::to_string(r.passed) + "," + std::to_string(r.cases) + "," + csvField(r.outcome) +
             "," + csvField(r.diagnosis) + "\n";
    }
    write(options.csv, csv, "CSV");
  }
  if (!options.report_dir.empty()) {
    write(options.report_dir + "/" + kClassReportMark,
          "phong-demo grade DIR --report: a class report, not a student\n", "report's mark");
    write(options.report_dir + "/index.html", classPage(submissions, results, summary),
          "class page");
  }
  made.keep();
  if (!outputs_written) return kExitOutputs;
  const bool all_full = std::all_of(results.begin(), results.end(), [](const StudentResult& r) {
    return r.outcome == "graded" && r.passed == r.cases;
  });
  return all_full ? kExitOk : kExitFailure;
}

}  // namespace phong
