// How long `phong-demo render` takes from process start to the PNG on disk, next to a bare C
// program that only makes the OSMesa context, compiles an equivalent 4-light shader and draws one
// frame (bench/bare_osmesa.c). Both run as child processes, as a user runs them.
//
//   build/render_bench                      # Mesa's shader cache off: every run compiles cold
//   PHONG_BENCH_SHADER_CACHE=1 build/render_bench   # cache on, as on a second run at a desk
//
// The ratio target (issue 2) is render ≤ 1.3 × bare at 800×600. Stage times come from
// `render --verbose` and are printed after the table.
#include <benchmark/benchmark.h>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

extern char** environ;

namespace {

const std::string kScene = std::string(PHONG_SOURCE_TREE) + "/assets/scenes/default.json";
const std::string kOutput = "/tmp/phong_render_bench.png";

void runChild(std::vector<std::string> args, benchmark::State& state) {
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) {
    state.SkipWithError("cannot start the child");
    return;
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) state.SkipWithError("child failed");
}

void BM_BareOsMesaFrame(benchmark::State& state) {
  for (auto _ : state) runChild({BARE_OSMESA_EXE}, state);
}

void BM_PhongDemoRender(benchmark::State& state) {
  for (auto _ : state) {
    runChild({PHONG_DEMO_EXE, "render", kScene, "-o", kOutput, "--width", "800", "--height", "600"},
             state);
  }
}

BENCHMARK(BM_BareOsMesaFrame)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Repetitions(10)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_PhongDemoRender)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Repetitions(10)
    ->ReportAggregatesOnly(true);

void printStageTimes() {
  const std::string command = std::string(PHONG_DEMO_EXE) + " render " + kScene + " -o " + kOutput +
                              " --width 800 --height 600 --verbose 2>&1";
  std::printf("\nstage times of one run (render --verbose):\n");
  if (FILE* pipe = popen(command.c_str(), "r")) {
    char line[1024];
    while (std::fgets(line, sizeof line, pipe)) std::printf("  %s", line);
    pclose(pipe);
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Mesa keeps JIT-compiled shaders on disk; with it on, every run after the first skips the
  // compile that dominates both programs. Off by default so the figure is a first run's.
  const char* cache = std::getenv("PHONG_BENCH_SHADER_CACHE");
  if (cache == nullptr || std::string(cache) != "1") setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  printStageTimes();
  std::remove(kOutput.c_str());
  return 0;
}
