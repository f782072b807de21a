// `phong-demo render`: scenes or models to PNG, headless (headless/render_job.h).
#include <iostream>
#include <map>

#include "app/command_line.h"
#include "app/commands.h"
#include "app/scene_options.h"
#include "platform/egl_context.h"
#include "scene/scene_json.h"
#include "util/error.h"

namespace phong {
namespace {

const char kUsage[] =
    "usage: phong-demo render INPUT -o OUT.png [options]\n"
    "       phong-demo render INPUT... --out-dir DIR [options]";
const char kDescription[] =
    "Renders headless (no display needed: EGL, else OSMesa) to 8-bit RGBA PNG, written\n"
    "atomically.\n"
    "INPUT is a scene file (.json, see docs/scene-format.md) or a model (.gltf, .glb), which is\n"
    "framed by the default camera and lights. With several inputs, each goes to DIR/<name>.png,\n"
    "all rendered in one process (one context, one shader compile); one that cannot be read or\n"
    "drawn is said in its own line and left out, the others are written, and the exit code is 1.\n"
    "A lesson (.json with steps, docs/lessons.md) writes one PNG per step: DIR/01-<title>.png, ...";

std::string outputPath(const std::string& output, const std::string& out_dir,
                       const std::string& input) {
  if (!output.empty()) return output;
  std::string name = input.substr(input.find_last_of('/') + 1);
  name = name.substr(0, name.find_last_of('.'));
  return out_dir + "/" + name + ".png";
}

}  // namespace

std::optional<RenderJob> parseRenderCommand(const std::vector<std::string>& args,
                                            bool* list_devices) {
  bool no_list = false;
  if (list_devices == nullptr) list_devices = &no_list;
  RenderJob job;
  std::string output;
  CLI::App app;
  setUpCommand(app, kUsage, kDescription);
  app.add_option("inputs", job.inputs, "scene files or models")->type_name("INPUT");
  app.add_option("-o,--output", output, "the PNG to write (one input)")->type_name("OUT.png");
  app.add_option("--out-dir", job.out_dir,
                 "the folder for the PNGs (any number of inputs; made if missing)")
      ->type_name("DIR");
  SceneOptions scene;
  addSceneOptions(app, scene);
  std::string show;
  app.add_option("--show", show,
                 "write a false-colour map instead of the frame: n_dot_l, attenuation, spot, "
                 "r_dot_v (each [:K], light K), light:K, term:T or normals (docs/inspector.md)")
      ->type_name("MAP");
  bool no_legend = false;
  app.add_flag("--no-legend", no_legend,
               "with --show: leave out the map's title and colour bar (the map's pixels alone)");
  std::vector<std::string> animate;
  app.add_option("--animate", animate,
                 "render a sequence of one input: PATH=A:B sweeps a field from A to B, "
                 "orbit:TARGET[:axis=X,Y,Z][:center=X,Y,Z][:turns=T] turns the camera or "
                 "lights[N] (repeatable; see docs/headless.md)")
      ->type_name("SPEC")
      ->allow_extra_args(false);
  int frames = 0, fps = 30;
  app.add_option("--frames", frames, "how many frames the sequence has (with --animate)")
      ->check(integerIn(1, 100000))
      ->type_name("N");
  app.add_option("--fps", fps, "frames a second of --video and --gif (default 30)")
      ->check(integerIn(1, 120))
      ->type_name("N");
  std::string video, gif;
  app.add_option("--video", video, "write the sequence as one H.264 MP4 too")->type_name("OUT.mp4");
  app.add_option("--gif", gif, "write the sequence as one looping GIF too")->type_name("OUT.gif");
  app.add_option("--shader", job.fragment_shader,
                 "draw with this fragment shader in place of the data folder's shaders/phong.frag "
                 "(a student's own)")
      ->type_name("FILE.frag");
  std::string split;
  app.add_option("--split", split,
                 "split each frame, each side labelled: the left half as the scene says, the "
                 "right half in this lighting model: " +
                     lightingModelNames())
      ->type_name("MODEL");
  VariantOptions variants;
  addVariantOptions(app, variants, "each frame", "docs/lessons.md");
  app.add_flag("--captions", job.captions,
               "burn each lesson step's title and caption into its PNG (docs/lessons.md); in a "
               "sequence, what it changes and each frame's values");
  app.add_flag("--code", job.code,
               "a lesson step's code (its \"code\": the shader's lines it is about, "
               "highlighted) in a column beside its frame (docs/lessons.md)");
  app.add_flag("--list-devices", *list_devices,
               "list the EGL devices (index, kind, GL_RENDERER) and exit");
  app.add_flag("--verbose", job.verbose,
               "print the backend, GL_RENDERER, GL_VERSION and each stage's time");
  if (!parseCommandLine(app, "render", args)) return std::nullopt;
  finishSceneOptions(scene, "render");
  scene.copyInto(job);
  if (*list_devices) return job;
  if (!show.empty()) {
    try {
      job.map = parseMapSpec(show);
    } catch (const Error& error) {
      throw UsageError("render", error.what());
    }
  }
  job.map_legend = !no_legend;
  if (!split.empty()) {
    job.split = lightingModelFromName(split);
    if (!job.split) {
      throw UsageError("render", "--split: " + lightingModelNames() + ", not " + split);
    }
  }
  if (job.inputs.empty()) throw UsageError("render", "no input scene or model");
  const bool sequence_wanted = !animate.empty() || frames > 0 || !video.empty() || !gif.empty();
  job.grid = finishVariantOptions(variants, "render");
  if (!job.grid.empty() && job.split) {
    throw UsageError("render", "--split and --variant: a frame is split or a grid, not both");
  }
  if (sequence_wanted && job.map)
    throw UsageError("render", "--show makes one frame, not a sequence");
  if (sequence_wanted) {
    if (animate.empty() || frames == 0) {
      throw UsageError("render", "a sequence needs --animate SPEC and --frames N");
    }
    if (job.inputs.size() != 1) throw UsageError("render", "--animate takes one input");
    if (!output.empty()) {
      throw UsageError("render",
                       "a sequence goes to --out-dir DIR (numbered PNGs), --video or "
                       "--gif, not -o");
    }
    if (job.out_dir.empty() && video.empty() && gif.empty()) {
      throw UsageError("render", "give --out-dir DIR, --video OUT.mp4 or --gif OUT.gif");
    }
    SequenceOutputs outputs;
    try {
      for (const std::string& spec : animate) outputs.specs.push_back(parseAnimationSpec(spec));
    } catch (const Error& error) {
      throw UsageError("render", error.what());
    }
    outputs.frames = frames;
    outputs.fps = fps;
    outputs.pngs = !job.out_dir.empty();
    outputs.video = video;
    outputs.gif = gif;
    job.sequence = outputs;
    return job;
  }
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
  bool list_devices = false;
  const std::optional<RenderJob> job = parseRenderCommand(args, &list_devices);
  if (!job) return kExitOk;
  if (list_devices) {
    const std::vector<EglDeviceInfo> devices = listEglDevices();
    if (devices.empty()) std::cout << "no EGL devices\n";
    for (const EglDeviceInfo& device : devices) {
      std::cout << device.index << ": " << device.kind << ": " << device.gl_renderer << "\n";
    }
    return kExitOk;
  }
  runRenderJob(*job);
  return kExitOk;
}

}  // namespace phong
