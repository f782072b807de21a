// The headless backends side by side, and sequences for slides (issue 9's figures):
//
//   build/headless_bench
//
// - BM_Frame/egl, BM_Frame/osmesa: one frame of the default scene at 800×600 in a warm context
//   (the shaders' JIT done before timing): draw + readback, as `render` does per scene.
// - BM_Sequence720p/png, /mp4: `phong-demo render --animate orbit:camera --frames 120` at
//   1280×720 to numbered PNGs, or to one MP4, from process start; items/s is frames/s.
// - BM_ProcessToPng/egl: `render` from process start to the PNG through EGL, to set beside
//   render_bench's bare OSMesa program.
#include <benchmark/benchmark.h>

#include <spawn.h>
#include <sys/wait.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "headless/headless_renderer.h"
#include "load/load_input.h"
#include "util/paths.h"

extern char** environ;

namespace {

const std::string kScene = std::string(PHONG_SOURCE_TREE) + "/assets/scenes/default.json";
const char* const kBackends[] = {"egl", "osmesa"};

bool runChild(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return false;
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

void BM_Frame(benchmark::State& state) {
  phong::HeadlessOptions options;
  options.backend =
      state.range(0) == 0 ? phong::HeadlessBackend::Egl : phong::HeadlessBackend::OsMesa;
  phong::LoadedInput input = phong::loadInput(kScene, phong::LoadOptions{true, true, -1, false});
  input.scene.render.width = 800;
  input.scene.render.height = 600;
  phong::HeadlessRenderer renderer(800, 600, options);
  renderer.adoptModel(input.scene.mesh_path, std::move(input.model));
  renderer.render(input.scene);  // the JIT and the upload, outside the timing
  for (auto _ : state) benchmark::DoNotOptimize(renderer.render(input.scene));
  state.SetLabel(renderer.backendName());
}

void BM_Sequence720p(benchmark::State& state) {
  const std::string folder = "/tmp/phong_headless_bench";
  const bool video = state.range(0) == 1;
  for (auto _ : state) {
    std::filesystem::remove_all(folder);
    std::vector<std::string> args = {PHONG_DEMO_EXE, "render",   kScene, "--animate",
                                     "orbit:camera", "--frames", "120",  "--width",
                                     "1280",         "--height", "720"};
    if (video) {
      std::filesystem::create_directories(folder);
      args.insert(args.end(), {"--video", folder + "/orbit.mp4"});
    } else {
      args.insert(args.end(), {"--out-dir", folder});
    }
    if (!runChild(args)) state.SkipWithError("render --animate failed");
  }
  state.SetItemsProcessed(state.iterations() * 120);
  state.SetLabel(video ? "to one MP4" : "to 120 PNGs");
  std::filesystem::remove_all(folder);
}

void BM_ProcessToPng(benchmark::State& state) {
  const std::string backend = kBackends[state.range(0)];
  for (auto _ : state) {
    if (!runChild({PHONG_DEMO_EXE, "render", kScene, "-o", "/tmp/phong_headless_bench.png",
                   "--width", "800", "--height", "600", "--backend", backend})) {
      state.SkipWithError("render failed");
    }
  }
  state.SetLabel(backend);
}

BENCHMARK(BM_Frame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_Sequence720p)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);
BENCHMARK(BM_ProcessToPng)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace

int main(int argc, char** argv) {
  // As render_bench: a first run's compile, not the one Mesa's disk cache remembers.
  setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
