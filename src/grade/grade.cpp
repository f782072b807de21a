#include "grade/grade.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>

#include "grade/cases.h"
#include "grade/kit_frames.h"
#include "grade/mutant_diagnosis.h"
#include "grade/mutant_frames.h"
#include "image/image_diff.h"
#include "render/renderer.h"
#include "scene/scene_json.h"
#include "util/error.h"
#include "util/files.h"
#include "util/paths.h"
#include "util/text.h"

namespace phong {
namespace {

namespace fs = std::filesystem;

// On a terminal, one line redrawn in place: which case or mistake is being drawn, so that a
// student's shader that takes minutes (or never ends) shows where it is. Elsewhere, nothing.
class GradeProgress {
 public:
  explicit GradeProgress(const std::function<void(const std::string&)>& tell)
      : terminal_(::isatty(STDERR_FILENO) == 1), tell_(tell) {}
  ~GradeProgress() { clear(); }
  GradeProgress(const GradeProgress&) = delete;
  GradeProgress& operator=(const GradeProgress&) = delete;

  void show(const char* stage, std::size_t done, std::size_t total, const std::string& name) {
    if (tell_) tell_(std::string(stage) + " " + printable(name, false));
    if (!terminal_) return;
    std::fprintf(stderr, "\r\033[Kgrading: %s %zu/%zu (%s)", stage, done + 1, total,
                 printable(name, false).c_str());
    std::fflush(stderr);
    shown_ = true;
  }
  void clear() {
    if (shown_) std::fprintf(stderr, "\r\033[K");
    shown_ = false;
  }

 private:
  bool terminal_;
  const std::function<void(const std::string&)>& tell_;
  bool shown_ = false;
};

// Whether every pixel of the frame has one colour, and which.
bool flatColour(const ImageRGBA8& frame, std::array<int, 3>* colour) {
  if (frame.pixels.size() < 4) return false;
  for (std::size_t i = 4; i < frame.pixels.size(); i += 4) {
    if (!std::equal(frame.pixels.begin(), frame.pixels.begin() + 3, frame.pixels.begin() + i)) {
      return false;
    }
  }
  *colour = {frame.pixels[0], frame.pixels[1], frame.pixels[2]};
  return true;
}

// "your frames are black in 13 of 30 cases": the failing cases whose student frame is one flat
// colour (and whose expected frame is not), by the colour most of them are.
std::string degenerateSentence(const std::vector<std::size_t>& failing,
                               const std::vector<bool>& flat,
                               const std::vector<std::array<int, 3>>& colours, std::size_t cases) {
  std::map<std::array<int, 3>, int> count;
  int total = 0;
  for (std::size_t i : failing) {
    if (!flat[i]) continue;
    ++count[colours[i]];
    ++total;
  }
  if (total == 0) return "";
  const auto most = std::max_element(
      count.begin(), count.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  const std::array<int, 3>& c = most->first;
  const std::string colour = c == std::array<int, 3>{0, 0, 0} ? "black"
                             : c == std::array<int, 3>{255, 255, 255}
                                 ? "white"
                                 : "one flat colour (" + std::to_string(c[0]) + ", " +
                                       std::to_string(c[1]) + ", " + std::to_string(c[2]) + ")";
  return "your frames are " + colour + (count.size() > 1 ? " or another flat colour" : "") +
         " in " + std::to_string(total) + " of " + std::to_string(cases) +
         " cases: nothing of the scene shows (a NaN, a discard, a test that never holds?)";
}

// How many failing cases a shader's frames match the student's in. A case counts only where the
// shader draws it otherwise than the project's (the mistake shows there) and the student's frame
// is not one flat colour: a black frame is not a mistake's because that mistake's is black too.
// A mistake that changes a case the student passes was not made (contradicted).
class FailingCases {
 public:
  FailingCases(const std::vector<Scene>& scenes, const std::vector<std::size_t>& failing,
               const std::vector<ImageRGBA8>& student_frames,
               const std::vector<ImageRGBA8>& expected_frames, const std::vector<bool>& flat,
               const std::map<std::string, ModelData>& models, const GradeJob& job)
      : scenes_(scenes),
        failing_(failing),
        frames_(student_frames),
        expected_(expected_frames),
        flat_(flat),
        models_(models),
        job_(job) {}

  int matched(Renderer& renderer, bool report_exact) const {
    CaseDrawer drawer(renderer, models_);
    int matched = 0;
    for (std::size_t i : failing_) {
      if (flat_[i]) continue;
      Scene scene = scenes_[i];
      if (report_exact) scene.lighting_model.code = Code::Report;
      const ImageRGBA8 drawn = drawer.draw(scene);
      if (compareImages(drawn, expected_[i], job_.tolerance).passes(job_.max_bad_percent)) {
        continue;  // the mistake does not show in this case
      }
      matched += compareImages(drawn, frames_[i], job_.tolerance).passes(job_.max_bad_percent);
    }
    return matched;
  }

  // Whether the shader draws a case the student passes otherwise than the project: then the
  // student did not make that mistake, however many failing cases it matches.
  bool contradicted(Renderer& renderer, bool report_exact) const {
    CaseDrawer drawer(renderer, models_);
    std::vector<bool> failing(scenes_.size(), false);
    for (std::size_t i : failing_) failing[i] = true;
    for (std::size_t i = 0; i < scenes_.size(); ++i) {
      if (failing[i]) continue;
      Scene scene = scenes_[i];
      if (report_exact) scene.lighting_model.code = Code::Report;
      if (!compareImages(drawer.draw(scene), expected_[i], job_.tolerance)
               .passes(job_.max_bad_percent)) {
        return true;
      }
    }
    return false;
  }

 private:
  const std::vector<Scene>& scenes_;
  const std::vector<std::size_t>& failing_;
  const std::vector<ImageRGBA8>& frames_;
  const std::vector<ImageRGBA8>& expected_;
  const std::vector<bool>& flat_;
  const std::map<std::string, ModelData>& models_;
  const GradeJob& job_;
};

// A candidate for the diagnosis: a catalogue mistake, or the report's code (mistake null).
struct Candidate {
  const Mistake* mistake = nullptr;
  int matched = 0;
};

// Beyond the catalogue: the generated mutants whose frames explain every failing case, put
// first (grade/mutant_diagnosis.h); or, where their frames are not on disk and the job asks,
// the report says so and nothing else.
void mutantDiagnosis(const GradeJob& job, const std::vector<GradeCase>& cases,
                     const std::vector<Scene>& scenes, const std::vector<std::uint64_t>& hashes,
                     const FailingCases& against, const std::vector<ImageRGBA8>& student_frames,
                     const std::vector<std::size_t>& failing, const std::vector<bool>& flat,
                     GradeReport& report) {
  if (job.mutants == GradeJob::Mutants::Off) return;
  std::vector<std::string> names, texts;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    names.push_back(cases[i].name);
    texts.push_back(sceneToJson(scenes[i]));
  }
  const std::string source =
      readFileText(phongShaderFiles(shaderDirectory()).fragment_path, kMiB, "shader files");
  const std::optional<MutantFrames> frames =
      loadMutantFrames(mutantFramesKey(job, names, texts, hashes), generateMutants(source));
  if (!frames) {
    report.mutants_missing = job.mutants == GradeJob::Mutants::Ask;
    return;
  }
  const std::vector<MistakeMatch> edits =
      matchMutants(*frames, {student_frames, failing, flat, report.explainable()},
                   [&](Renderer& renderer) { return against.matched(renderer, false); });
  report.matches.insert(report.matches.begin(), edits.begin(), edits.end());
}

}  // namespace

std::string MistakeMatch::name() const {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : "+") + n;
  return out;
}

std::vector<std::string> gradeInputs(const GradeJob& job) {
  const std::string shaders = shaderDirectory();
  const ShaderFiles project = phongShaderFiles(shaders);
  const std::string cases = job.cases_dir.empty() ? defaultGradeCases() : job.cases_dir;
  std::vector<std::string> inputs = {job.student,
                                     cases,
                                     project.vertex_path,
                                     project.fragment_path,
                                     shaders + "/contract.glsl",
                                     shaders + "/harness/lights.glsl",
                                     shaders + "/harness/main.frag",
                                     shaders + "/mistakes.json"};
  std::error_code ec;
  if (fs::is_directory(cases, ec)) {
    for (const auto& entry : fs::directory_iterator(cases, ec)) {
      if (entry.path().extension() == ".json") inputs.push_back(entry.path().string());
    }
  }
  return inputs;
}

namespace {

// The kit's frames for the job's cases, which must be the kit's (the same suite, size and
// tolerance): a kit made by another version's suite is refused, not half compared.
KitFrames kitFramesFor(const GradeJob& job, const std::vector<GradeCase>& cases) {
  KitFrames kit = readKitFrames(job.kit);
  std::vector<std::string> names;
  for (const GradeCase& c : cases) names.push_back(c.name);
  if (names != kit.cases || kit.width != job.width || kit.height != job.height ||
      kit.tolerance != job.tolerance || kit.max_bad_percent != job.max_bad_percent) {
    throw Error(job.kit + "/" + kKitIndexFile,
                "was made for other cases or another size or tolerance than this grading's: "
                "grade with the kit's own (no --cases, --size or --tolerance), or ask for a "
                "kit made by this phong-demo (phong-demo handout)");
  }
  return kit;
}

// The catalogue's mistakes named from the kit's frames of them, as the full diagnosis names them
// from their drawing (FailingCases): a failing case counts where the mistake shows and the
// student's frame matches it; a mistake that shows in a case the student passes was not made.
std::vector<MistakeMatch> kitMatches(const KitFrames& kit, const std::vector<std::size_t>& failing,
                                     const std::vector<ImageRGBA8>& student_frames,
                                     const std::vector<bool>& flat, const GradeJob& job) {
  std::vector<bool> fails(kit.cases.size(), false);
  for (std::size_t i : failing) fails[i] = true;
  std::vector<MistakeMatch> out;
  for (const KitFrames::Mistake& m : kit.mistakes) {
    int matched = 0;
    bool contradicted = false;
    for (const auto& [i, frame] : m.at) {
      if (!fails[i]) {
        contradicted = true;
        break;
      }
      if (!flat[i]) {
        matched +=
            compareImages(frame, student_frames[i], job.tolerance).passes(job.max_bad_percent);
      }
    }
    if (matched > 0 && !contradicted) out.push_back({{m.name}, {m.says}, matched, std::nullopt});
  }
  std::stable_sort(out.begin(), out.end(), [](const MistakeMatch& a, const MistakeMatch& b) {
    return a.matched > b.matched;
  });
  return out;
}

}  // namespace

GradeReport gradeShader(const GradeJob& job) {
  const ShaderFiles project = phongShaderFiles(shaderDirectory());
  // The cases, their meshes loaded once (each uploaded once per renderer when it changes).
  std::map<std::string, ModelData> models;
  std::vector<std::string> not_graded, other_models;
  const std::vector<GradeCase> cases = loadGradeCases(job, models, &not_graded, &other_models);
  checkReadable(job.student, kMiB, "shader files");

  // A kit's self-check: its frames stand for the solution's, which is not drawn
  // (grade/kit_frames.h).
  std::optional<KitFrames> kit;
  if (!job.kit.empty()) kit = kitFramesFor(job, cases);
  std::unique_ptr<HeadlessContext> context =
      makeHeadlessContext(job.width, job.height, job.headless);
  std::unique_ptr<Renderer> reference;
  if (!kit) reference = std::make_unique<Renderer>(project);
  std::unique_ptr<Renderer> built;
  try {
    built = std::make_unique<Renderer>(ShaderFiles{project.vertex_path, job.student});
  } catch (const Error& error) {
    throw StudentShaderError(error.file(), error.message());
  }
  std::optional<CaseDrawer> expected_drawer;
  if (reference) expected_drawer.emplace(*reference, models);
  CaseDrawer student_drawer(*built, models);

  std::vector<Scene> scenes;
  for (const GradeCase& c : cases) scenes.push_back(c.scene);
  GradeReport report;
  if (kit) report.kit = kit->folder;
  report.not_graded = not_graded;
  report.other_models = other_models;
  std::vector<std::size_t> failing;
  std::vector<ImageRGBA8> student_frames(scenes.size()), expected_frames(scenes.size());
  std::vector<bool> flat(scenes.size(), false);
  std::vector<std::array<int, 3>> flat_colours(scenes.size());
  std::vector<std::uint64_t> expected_hashes;  // the mutant frames' key (grade/mutant_frames.h)
  GradeProgress progress(job.on_progress);
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    progress.show("case", i, scenes.size(), cases[i].name);
    ImageRGBA8 expected = kit ? kit->reference[i] : expected_drawer->draw(scenes[i]);
    expected_hashes.push_back(frameHash(expected));
    student_frames[i] = student_drawer.draw(scenes[i]);
    const ImageDiff diff = compareImages(expected, student_frames[i], job.tolerance);
    CaseGrade grade;
    grade.name = cases[i].name;
    grade.file = cases[i].file;
    grade.passed = diff.passes(job.max_bad_percent);
    grade.bad_pixels = diff.bad_pixels;
    grade.max_difference = diff.max_channel_diff;
    grade.box_x0 = diff.box_x0;
    grade.box_y0 = diff.box_y0;
    grade.box_x1 = diff.box_x1;
    grade.box_y1 = diff.box_y1;
    report.passed += grade.passed;
    if (!grade.passed) {
      failing.push_back(i);
      std::array<int, 3> ignored{};
      flat[i] = flatColour(student_frames[i], &flat_colours[i]) && !flatColour(expected, &ignored);
      const PixelDifference most = largestDifference(expected, student_frames[i]);
      if (!report.worst || most.difference > report.worst->difference) {
        WorstPixel worst;
        worst.case_name = cases[i].name;
        if (!cases[i].lesson_step) worst.scene_file = cases[i].file;
        worst.x = most.x;
        worst.y = most.y;
        worst.difference = most.difference;
        for (int c = 0; c < 3; ++c) {
          worst.expected[std::size_t(c)] = expected.pixel(most.x, most.y)[c];
          worst.actual[std::size_t(c)] = student_frames[i].pixel(most.x, most.y)[c];
        }
        report.worst = worst;
      }
    }
    if (!grade.passed && job.keep_frames) {
      grade.expected = expected;  // the diagnosis below still needs both
      grade.actual = student_frames[i];
    }
    expected_frames[i] = std::move(expected);  // a mistake must not change a passing case
    report.cases.push_back(std::move(grade));
  }
  report.failing = int(failing.size());
  progress.clear();
  if (job.on_diagnosis) job.on_diagnosis();  // the student's drawing is done: its time ends
  if (failing.empty()) return report;
  report.degenerate = degenerateSentence(failing, flat, flat_colours, scenes.size());
  for (std::size_t i : failing) report.flat += flat[i] ? 1 : 0;
  // The worst pixel explained by the project's own drawing; then, term by term, the student's
  // drawn too (the diagnosis: the student's code runs there again).
  const auto worst_case = std::find_if(failing.begin(), failing.end(), [&](std::size_t i) {
    return cases[i].name == report.worst->case_name;
  });
  if (kit) {
    // The worst pixel's equations are the CPU reference's, at the surface found there (a probe,
    // not the shading: the student's renderer draws it alike). Its terms drawn alone and the
    // full diagnosis need the solution: the catalogue's mistakes are named from the kit's frames.
    explainWorstPixel(student_drawer, scenes[*worst_case], *report.worst);
    if (job.diagnose) report.matches = kitMatches(*kit, failing, student_frames, flat, job);
    report.diagnosis_cut_short = job.diagnose ? "" : job.diagnosis_cut_short;
    return report;
  }
  explainWorstPixel(*expected_drawer, scenes[*worst_case], *report.worst);
  if (!job.diagnose) {
    report.diagnosis_cut_short = job.diagnosis_cut_short;
    return report;
  }
  drawWorstPixelTerms(*expected_drawer, student_drawer, scenes[*worst_case], *report.worst);

  // The known mistakes, drawn for the failing cases only: the catalogue's, then the report's.
  MistakeShaders shaders;
  const FailingCases against(scenes, failing, student_frames, expected_frames, flat, models, job);
  const std::vector<Mistake>& mistakes = shaders.catalogue();
  std::vector<Candidate> candidates;
  for (const Mistake& mistake : mistakes) {
    progress.show("mistake", std::size_t(&mistake - mistakes.data()), mistakes.size(),
                  mistake.name);
    const std::unique_ptr<Renderer> variant = shaders.build({&mistake});
    int matched = against.matched(*variant, false);
    if (matched > 0 && against.contradicted(*variant, false)) matched = 0;
    candidates.push_back({&mistake, matched});
  }
  const int report_matched = against.matched(*reference, true);
  candidates.push_back(
      {nullptr, report_matched > 0 && against.contradicted(*reference, true) ? 0 : report_matched});
  const auto says = [](const Candidate& c) {
    return c.mistake ? std::make_pair(c.mistake->name, c.mistake->says)
                     : std::make_pair(std::string(kReportExactName), std::string(kReportExactSays));
  };
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.matched > b.matched; });
  for (const Candidate& c : candidates) {
    if (c.matched == 0) break;
    const auto [name, text] = says(c);
    report.matches.push_back({{name}, {text}, c.matched, std::nullopt});
  }

  // Two mistakes at once: where no single one explains every failing case, each pair of those
  // that explain some (the six that explain most) is made together, the report's code drawn with
  // a catalogue mistake made in it. Every pair that explains every failing case comes first:
  // where two do, the diagnosis says the cases cannot tell them apart.
  if (report.explainable() > 0 &&
      (report.matches.empty() || report.matches.front().matched < report.explainable())) {
    const std::size_t partial = std::min<std::size_t>(6, report.matches.size());
    std::vector<MistakeMatch> pairs;
    const std::size_t pair_count = partial * (partial - 1) / 2;
    std::size_t tried = 0;
    for (std::size_t a = 0; a < partial; ++a) {
      for (std::size_t b = a + 1; b < partial; ++b) {
        const Candidate& first = candidates[a];
        const Candidate& second = candidates[b];
        progress.show("pair", tried++, pair_count, says(first).first + "+" + says(second).first);
        std::vector<const Mistake*> made;
        for (const Candidate* c : {&first, &second}) {
          if (c->mistake) made.push_back(c->mistake);
        }
        const std::unique_ptr<Renderer> variant = shaders.build(made);
        if (!variant) continue;  // both replace the same text: not a pair one can make
        const bool report_exact = !first.mistake || !second.mistake;
        const int matched = against.matched(*variant, report_exact);
        if (matched < report.explainable() || against.contradicted(*variant, report_exact))
          continue;
        pairs.push_back({{says(first).first, says(second).first},
                         {says(first).second, says(second).second},
                         matched,
                         std::nullopt});
      }
    }
    report.matches.insert(report.matches.begin(), pairs.begin(), pairs.end());
  }
  if (report.explainable() > 0 &&
      (report.matches.empty() || report.matches.front().matched < report.explainable())) {
    progress.show("mutants", 0, 1, "the edits that explain the failing cases");
    mutantDiagnosis(job, cases, scenes, expected_hashes, against, student_frames, failing, flat,
                    report);
  }
  if (report.mutants_missing) return report;
  // Where no mistake explains every case, or only a generated edit does (its code says where,
  // not which light and term that changes), which lights and terms differ.
  if (report.explainable() > 0 &&
      (report.matches.empty() || report.matches.front().matched < report.explainable() ||
       report.matches.front().edit)) {
    progress.show("isolating", 0, 1, "lights and terms");
    CaseDrawer reference_again(*reference, models), student_again(*built, models);
    report.isolated = isolateDifference(reference_again, student_again, scenes, failing,
                                        job.tolerance, job.max_bad_percent);
  }
  return report;
}

}  // namespace phong
