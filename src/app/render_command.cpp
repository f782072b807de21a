// `phong-demo render`: scenes or models to PNG, headless through OSMesa.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <future>
#include <iostream>
#include <map>
#include <memory>

#include "app/cli.h"
#include "app/headless.h"
#include "app/load_input.h"
#include "scene/scene_json.h"
#include "util/error.h"
#include "util/paths.h"

namespace phong {
namespace {

const char kRenderHelp[] =
    "usage: phong-demo render INPUT -o OUT.png [options]\n"
    "       phong-demo render INPUT... --out-dir DIR [options]\n"
    "\n"
    "Renders headless through OSMesa (no display needed) to 8-bit RGBA PNG, written atomically.\n"
    "INPUT is a scene file (.json, see docs/scene-format.md) or a model (.gltf, .glb), which is\n"
    "framed by the default camera and lights. With several inputs, each goes to DIR/<name>.png,\n"
    "all rendered in one process (one context, one shader compile).\n"
    "\n"
    "options:\n"
    "  -o, --output OUT.png      the PNG to write (one input)\n"
    "  --out-dir DIR             the folder for the PNGs (any number of inputs; made if missing)\n"
    "  --width W, --height H     override the scene's render size (1..16384)\n"
    "  --lighting-model M        corrected (default) or report-exact (the report's code as "
    "written)\n"
    "  --verbose                 print GL_RENDERER, GL_VERSION and the time of each stage\n"
    "  -h, --help                this text\n";

struct RenderOptions {
  std::vector<std::string> inputs;
  std::string output;
  std::string out_dir;
  int width = 0, height = 0;  // 0: the scene's
  std::string lighting_model;
  bool verbose = false;
  bool help = false;
};

RenderOptions parseOptions(ArgumentList& args) {
  RenderOptions options;
  while (!args.done()) {
    const std::string arg = args.take();
    if (arg == "-h" || arg == "--help") {
      options.help = true;
      return options;
    } else if (arg == "-o" || arg == "--output") {
      options.output = args.value(arg);
    } else if (arg == "--out-dir") {
      options.out_dir = args.value(arg);
    } else if (arg == "--width") {
      options.width = args.intValue(arg, 1, kMaxRenderEdge);
    } else if (arg == "--height") {
      options.height = args.intValue(arg, 1, kMaxRenderEdge);
    } else if (arg == "--lighting-model") {
      options.lighting_model = args.value(arg);
      if (options.lighting_model != "corrected" && options.lighting_model != "report-exact") {
        args.fail("--lighting-model must be corrected or report-exact");
      }
    } else if (arg == "--verbose") {
      options.verbose = true;
    } else if (!arg.empty() && arg[0] == '-') {
      args.fail("unknown option '" + arg + "'");
    } else {
      options.inputs.push_back(arg);
    }
  }
  if (options.inputs.empty()) args.fail("no input scene or model");
  if (options.output.empty() == options.out_dir.empty()) {
    args.fail("give either -o OUT.png (one input) or --out-dir DIR");
  }
  if (!options.output.empty() && options.inputs.size() != 1) {
    args.fail("-o takes one input; use --out-dir DIR for several");
  }
  return options;
}

std::string outputPath(const RenderOptions& options, const std::string& input) {
  if (!options.output.empty()) return options.output;
  std::string name = input.substr(input.find_last_of('/') + 1);
  name = name.substr(0, name.find_last_of('.'));
  return options.out_dir + "/" + name + ".png";
}

// One output per input; two inputs of the same name would silently overwrite each other.
std::vector<std::string> outputPaths(const RenderOptions& options, ArgumentList& args) {
  std::vector<std::string> outputs;
  std::map<std::string, std::string> input_of;
  for (const std::string& input : options.inputs) {
    const std::string output = outputPath(options, input);
    const auto [it, fresh] = input_of.emplace(output, input);
    if (!fresh) args.fail(it->second + " and " + input + " would both write " + output);
    outputs.push_back(output);
  }
  return outputs;
}

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

// Everything the inputs need before GL: scenes, meshes, decoded textures and their mipmaps.
struct PreparedInputs {
  std::vector<Scene> scenes;
  std::map<std::string, ModelData> models;  // by mesh path, each loaded once
};

PreparedInputs prepareInputs(const RenderOptions& options) {
  PreparedInputs prepared;
  for (const std::string& input : options.inputs) {
    const auto start = std::chrono::steady_clock::now();
    Scene scene = loadInputShared(input, prepared.models);
    if (options.width > 0) scene.render.width = options.width;
    if (options.height > 0) scene.render.height = options.height;
    if (options.lighting_model == "report-exact") scene.lighting_model = LightingModel::ReportExact;
    if (options.lighting_model == "corrected") scene.lighting_model = LightingModel::Corrected;
    if (options.verbose) {
      std::fprintf(stderr,
                   "%s: mesh load %.1f ms (scene, glTF, textures, mipmaps; on a second thread, "
                   "beside context and shader compile)\n",
                   input.c_str(), msSince(start));
    }
    prepared.scenes.push_back(std::move(scene));
  }
  return prepared;
}

}  // namespace

int runRender(ArgumentList& args) {
  const RenderOptions options = parseOptions(args);
  if (options.help) {
    std::cout << kRenderHelp;
    return kExitOk;
  }
  const std::vector<std::string> outputs = outputPaths(options, args);
  // The inputs are read on a second thread while this one makes the GL context and compiles the
  // shaders: both take tens of milliseconds, and render's whole budget is a few hundred. Nothing
  // is written before every input has been read and checked.
  std::future<PreparedInputs> preparing =
      std::async(std::launch::async, prepareInputs, std::cref(options));
  const int initial_width = options.width > 0 ? options.width : 1;
  const int initial_height = options.height > 0 ? options.height : 1;
  std::unique_ptr<HeadlessRenderer> headless;
  try {
    headless = std::make_unique<HeadlessRenderer>(initial_width, initial_height);
  } catch (...) {
    preparing.wait();  // a bad input is the more useful error; report it first
    preparing.get();
    throw;
  }
  PreparedInputs prepared = preparing.get();
  if (!options.out_dir.empty()) {
    std::error_code error;
    std::filesystem::create_directories(options.out_dir, error);
    if (error) throw Error(options.out_dir, "cannot create the output folder: " + error.message());
  }
  if (options.verbose) {
    std::fprintf(stderr, "GL_RENDERER: %s\nGL_VERSION: %s\n", headless->glRenderer().c_str(),
                 headless->glVersion().c_str());
    // llvmpipe compiles GLSL to machine code only at the first draw that uses a program: the
    // compile stage here is the front end, the JIT is in the first scene's draw.
    std::fprintf(stderr, "context: %.1f ms\nshader compile: %.1f ms (GLSL front end)\n",
                 headless->times().context_ms, headless->times().shader_compile_ms);
  }
  for (auto& [mesh_path, model] : prepared.models)
    headless->adoptModel(mesh_path, std::move(model));
  // All or nothing: a failure at the last input leaves no PNG of the first ones either.
  StagedFiles pngs;
  for (std::size_t i = 0; i < prepared.scenes.size(); ++i) {
    const ImageRGBA8 image = headless->render(prepared.scenes[i]);
    const auto start = std::chrono::steady_clock::now();
    const std::string& output = outputs[i];
    pngs.addPng(image, output);
    if (options.verbose) {
      const StageTimes& t = headless->times();
      std::fprintf(stderr,
                   "%s: upload %.1f ms, draw %.1f ms (the first includes the driver's JIT of "
                   "the shaders), readback %.1f ms, PNG encode+write %.1f ms "
                   "-> %s\n",
                   options.inputs[i].c_str(), t.upload_ms, t.draw_ms, t.readback_ms, msSince(start),
                   output.c_str());
    }
  }
  pngs.commit();
  return kExitOk;
}

}  // namespace phong
