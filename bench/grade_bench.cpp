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
// Each iteration is gradeShader() from scratch: the context, every program built and drawn. Mesa's
// shader cache is off, as in headless_bench, so the figures include llvmpipe's JIT of every
// program: a first run's, not one the disk cache remembers.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "grade/grade.h"
#include "grade/report_html.h"
#include "util/files.h"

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
  phong::writeFileAtomic(path, std::vector<std::uint8_t>(text.begin(), text.end()));
  return path;
}

void BM_GradeSuite(benchmark::State& state) {
  const int which = int(state.range(0));
  phong::GradeJob job;
  job.student = which == 0 ? kSource + "/shaders/phong.frag" : mistakenShader("blinn_phong");
  job.cases_dir = kSource + "/tests/frames/scenes";
  job.keep_frames = which == 2;
  phong::GradeReport report;
  for (auto _ : state) {
    report = phong::gradeShader(job);
    if (which == 2) phong::writeGradeReport(report, job, kFolder + "/report");
  }
  if (which != 0 && report.matches.empty()) state.SkipWithError("no diagnosis: nothing matched");
  state.counters["cases"] = double(report.cases.size());
  state.counters["failing"] = report.failing;
  state.SetLabel(std::string(which == 0   ? "project"
                             : which == 1 ? "mistake"
                                          : "mistake_report") +
                 ", score " + std::to_string(report.passed) + "/" +
                 std::to_string(report.cases.size()));
}

BENCHMARK(BM_GradeSuite)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(3);

}  // namespace

int main(int argc, char** argv) {
  setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::error_code ec;
  std::filesystem::remove_all(kFolder, ec);
  return 0;
}
