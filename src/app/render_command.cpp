// `phong-demo render`: scenes or models to PNG, headless (headless/render_job.h).
#include <map>

#include "app/command_line.h"
#include "app/commands.h"
#include "scene/scene_json.h"
#include "util/error.h"

namespace phong {
namespace {

const char kUsage[] =
    "usage: phong-demo render INPUT -o OUT.png [options]\n"
    "       phong-demo render INPUT... --out-dir DIR [options]";
const char kDescription[] =
    "Renders headless through OSMesa (no display needed) to 8-bit RGBA PNG, written atomically.\n"
    "INPUT is a scene file (.json, see docs/scene-format.md) or a model (.gltf, .glb), which is\n"
    "framed by the default camera and lights. With several inputs, each goes to DIR/<name>.png,\n"
    "all rendered in one process (one context, one shader compile).";

std::string outputPath(const std::string& output, const std::string& out_dir,
                       const std::string& input) {
  if (!output.empty()) return output;
  std::string name = input.substr(input.find_last_of('/') + 1);
  name = name.substr(0, name.find_last_of('.'));
  return out_dir + "/" + name + ".png";
}

}  // namespace

std::optional<RenderJob> parseRenderCommand(const std::vector<std::string>& args) {
  RenderJob job;
  std::string output, lighting_model;
  CLI::App app;
  setUpCommand(app, kUsage, kDescription);
  app.add_option("inputs", job.inputs, "scene files or models")->type_name("INPUT");
  app.add_option("-o,--output", output, "the PNG to write (one input)")->type_name("OUT.png");
  app.add_option("--out-dir", job.out_dir,
                 "the folder for the PNGs (any number of inputs; made if missing)")
      ->type_name("DIR");
  const std::string edge = "(1.." + std::to_string(kMaxRenderEdge) + ")";
  app.add_option("--width", job.width, "override the scene's render width " + edge)
      ->check(integerIn(1, kMaxRenderEdge))
      ->type_name("W");
  app.add_option("--height", job.height, "override the scene's render height " + edge)
      ->check(integerIn(1, kMaxRenderEdge))
      ->type_name("H");
  app.add_option("--lighting-model", lighting_model,
                 std::string("corrected (default) or report-exact (the report's code as written)"))
      ->type_name("M");
  app.add_flag("--verbose", job.verbose, "print GL_RENDERER, GL_VERSION and each stage's time");
  if (!parseCommandLine(app, "render", args)) return std::nullopt;

  if (!lighting_model.empty()) {
    job.lighting_model = lightingModelFromName(lighting_model);
    if (!job.lighting_model) {
      throw UsageError("render", "--lighting-model must be " + std::string(kLightingModelNames) +
                                     ", not '" + lighting_model + "'");
    }
  }
  if (job.inputs.empty()) throw UsageError("render", "no input scene or model");
  if (output.empty() == job.out_dir.empty()) {
    throw UsageError("render", "give either -o OUT.png (one input) or --out-dir DIR");
  }
  if (!output.empty() && job.inputs.size() != 1) {
    throw UsageError("render", "-o takes one input; use --out-dir DIR for several");
  }
  // One output per input; two inputs of the same name would silently overwrite each other.
  std::map<std::string, std::string> input_of;
  for (const std::string& input : job.inputs) {
    const std::string path = outputPath(output, job.out_dir, input);
    const auto [it, fresh] = input_of.emplace(path, input);
    if (!fresh)
      throw UsageError("render", it->second + " and " + input + " would both write " + path);
    job.outputs.push_back(path);
  }
  return job;
}

int runRenderCommand(const std::vector<std::string>& args) {
  const std::optional<RenderJob> job = parseRenderCommand(args);
  if (job) runRenderJob(*job);
  return kExitOk;
}

}  // namespace phong
