// What the viewer's pixel inspector adds to a frame, on the CPU: the breakdown of the picked
// point for the scene as it is (inspectPoint: the CPU reference, once) and its arrows. The GPU
// side of it, one pixel read back after the scene, is measured by bench/inspector_frames.sh in a
// real window. Issue 10 allows picking and the breakdown 1 ms of a 1280×720 frame.
#include <benchmark/benchmark.h>

#include "scene/scene_json.h"
#include "viewer/pixel_inspector.h"

namespace {

using namespace phong;

void BM_InspectPointAndArrows(benchmark::State& state) {
  const Scene scene = loadScene(std::string(PHONG_SOURCE_TREE) + "/assets/scenes/report.json");
  SurfaceSample sample;
  sample.position_eye = glm::vec3(scene.camera.view() * glm::vec4(-0.28f, 0.21f, 0.936f, 1));
  sample.normal_eye = glm::vec3(scene.camera.view() * glm::vec4(-0.28f, 0.21f, 0.936f, 0));
  const PickedPoint point = pickedPoint(sample, scene.camera.view());
  std::vector<GizmoVertex> lines;
  std::vector<ArrowLabel> labels;
  for (auto _ : state) {
    const PixelInspection inspection = inspectPoint(point, scene, 1280, 720);
    buildInspectorArrows(inspection, scene, 0.6f, -1, lines, labels);
    benchmark::DoNotOptimize(lines.data());
  }
  state.counters["us_per_frame"] = benchmark::Counter(
      double(state.iterations()) * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_InspectPointAndArrows)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
