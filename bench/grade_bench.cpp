// `phong-demo grade` over the whole suite in one process (issue 12: at most 10 s on 2 cores,
// diagnosis included):
//
//   build/grade_bench
//
// - BM_GradeSuite/project: the project's shaders/phong.frag, every case passes, no diagnosis.
// - BM_GradeSuite/mistake: shaders/mistakes.json's blinn_phong applied to phong.frag, graded as a
//   student's file: some cases fail, so each known mistake is built and drawn for them.
// - BM_GradeSuite/mistake_report: the same, and `--report` written (frames kept, three PNGs per
//   failing case, index.html).
// - BM_GradeSuite/edit: tests/students/view_vector_not_normalised.frag, a mistake outside the
//   catalogue: the catalogue and its pairs drawn, then the generated mutants' frames (drawn once
//   before the timing, into a folder of the bench's own: the warm case) rank the edits and the
//   best are drawn again, then one light and one term at a time.
// - BM_DrawMutantFrames: the first, uncached diagnosis's extra: every mutant built and drawn over
//   the suite (grade/mutant_frames.h).
// Each iteration is gradeShader() from scratch: the context, every program built and drawn. Mesa's
// shader cache is off, as in headless_bench, so the figures include llvmpipe's JIT of every
// program: a first run's, not one the disk cache remembers.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "grade/grade.h"
#include "grade/mutant_frames.h"
#include "grade/report_html.h"
#include "util/files.h"
#include "util/paths.h"

namespace {

const std::string kSource = PHONG_SOURCE_TREE;
const std::string kFolder = "/tmp/phong_grade_bench";

// phong.frag with the catalogue's `name` applied, as tests/cli/grade_test.py makes its students'
// files.
std::string mistakenShader(const std::string& name) {
  std::string text = phong::readFileText(kSource + "/shaders/phong.frag", phong::kMiB, "shaders");
  const nlohmann::json catalogue = nlohmann::json::parse(
      phong::readFileText(kSource + "/shaders/mistakes.json", phong::kMiB, "mistake catalogues"));
  for (const auto& mistake : catalogue.at("mistakes")) {
    if (mistake.at("name") != name) continue;
    for (const auto& pair : mistake.at("replace")) {
      const std::string from = pair.at(0), to = pair.at(1);
      const std::size_t at = text.find(from);
      if (at != std::string::npos) text.replace(at, from.size(), to);
    }
  }
  std::filesystem::create_directories(kFolder);
  const std::string path = kFolder + "/" + name + ".frag";
  if (phong::fileExists(path)) return path;  // written once: graded, it is an input thereafter
  phong::writeFileAtomic(path, std::vector<std::uint8_t>(text.begin(), text.end()));
  return path;
}

void BM_GradeSuite(benchmark::State& state) {
  const int which = int(state.range(0));
  phong::GradeJob job;
  job.student = which == 0   ? kSource + "/shaders/phong.frag"
                : which == 3 ? kSource + "/tests/students/view_vector_not_normalised.frag"
                             : mistakenShader("blinn_phong");
  job.cases_dir = kSource + "/tests/frames/scenes";
  if (which == 3) {
    job.mutants = phong::GradeJob::Mutants::IfDrawn;
    phong::buildMutantFrames(job);  // warm: the frames on disk before the timing
  }
  job.keep_frames = which == 2;
  phong::GradeReport report;
  for (auto _ : state) {
    report = phong::gradeShader(job);
    if (which == 2) phong::writeGradeReport(report, job, kFolder + "/report");
  }
  if (which != 0 && report.matches.empty()) state.SkipWithError("no diagnosis: nothing matched");
  state.counters["cases"] = double(report.cases.size());
  state.counters["failing"] = report.failing;
  if (which == 3 && (report.matches.empty() || !report.matches.front().edit)) {
    state.SkipWithError("no edit named: the mutants' frames were not used");
  }
  state.SetLabel(std::string(which == 0   ? "project"
                             : which == 1 ? "mistake"
                             : which == 2 ? "mistake_report"
                                          : "edit") +
                 ", score " + std::to_string(report.passed) + "/" +
                 std::to_string(report.cases.size()));
}

BENCHMARK(BM_GradeSuite)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(3);

void BM_DrawMutantFrames(benchmark::State& state) {
  phong::GradeJob job;
  job.cases_dir = kSource + "/tests/frames/scenes";
  int mutants = 0;
  for (auto _ : state) {
    std::error_code ec;
    std::filesystem::remove_all(kFolder + "/mutant-cache", ec);  // uncached: drawn every time
    mutants = phong::buildMutantFrames(job);
  }
  state.counters["mutants"] = mutants;
}

BENCHMARK(BM_DrawMutantFrames)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace

int main(int argc, char** argv) {
  setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
  setenv("PHONG_DEMO_CACHE_DIR", (kFolder + "/mutant-cache").c_str(), 1);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::error_code ec;
  std::filesystem::remove_all(kFolder, ec);
  return 0;
}
