#include "grade/adequacy.h"

#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "grade/cases.h"
#include "grade/sweep.h"
#include "grade/variant_folder.h"
#include "headless/render_job.h"
#include "image/image_diff.h"
#include "render/renderer.h"
#include "util/error.h"
#include "util/files.h"
#include "util/paths.h"

namespace phong {

int AdequacyReport::count(MutantVerdict::Kind kind) const {
  int n = 0;
  for (const MutantVerdict& v : verdicts) n += v.kind == kind;
  return n;
}

AdequacyReport measureAdequacy(const GradeJob& job, int sweep_count, unsigned seed) {
  const ShaderFiles project = phongShaderFiles(shaderDirectory());
  const std::string source = readFileText(project.fragment_path, kMiB, "shader files");
  std::map<std::string, ModelData> models;
  std::vector<std::string> not_graded;
  const std::vector<GradeCase> cases = loadGradeCases(job, models, &not_graded);
  AdequacyReport report;
  report.cases = int(cases.size());
  report.tolerance = job.tolerance;
  report.sweep = sweepScenes(sweep_count, seed, 64, 48, models);

  std::unique_ptr<HeadlessContext> context =
      makeHeadlessContext(job.width, job.height, job.headless);
  Renderer reference(project);
  CaseDrawer reference_drawer(reference, models);
  std::vector<ImageRGBA8> expected, sweep_expected;
  for (const GradeCase& c : cases) expected.push_back(reference_drawer.draw(c.scene));

  VariantFolder folder;
  report.mutants = generateMutants(source);
  for (const Mutant& mutant : report.mutants) {
    if (job.on_progress) job.on_progress("mutant " + mutant.id);
    MutantVerdict verdict;
    std::unique_ptr<Renderer> built;
    try {
      built = std::make_unique<Renderer>(
          ShaderFiles{project.vertex_path, folder.write(mutant.id, applyMutant(mutant, source))});
    } catch (const Error&) {
      verdict.kind = MutantVerdict::Kind::Stillborn;  // a swap across types, a name not in scope
      report.verdicts.push_back(verdict);
      continue;
    }
    CaseDrawer drawer(*built, models);
    for (std::size_t i = 0; i < cases.size() && verdict.killed_by.empty(); ++i) {
      const ImageDiff diff = compareImages(expected[i], drawer.draw(cases[i].scene), job.tolerance);
      if (!diff.passes(job.max_bad_percent)) verdict.killed_by = cases[i].name;
    }
    if (verdict.killed_by.empty()) {
      if (sweep_expected.empty()) {
        for (const Scene& scene : report.sweep)
          sweep_expected.push_back(reference_drawer.draw(scene));
      }
      verdict.kind = MutantVerdict::Kind::Equivalent;
      for (std::size_t s = 0; s < report.sweep.size(); ++s) {
        const ImageDiff diff =
            compareImages(sweep_expected[s], drawer.draw(report.sweep[s]), job.tolerance);
        verdict.max_difference = std::max(verdict.max_difference, diff.max_channel_diff);
        if (diff.bad_pixels > verdict.bad_pixels) {
          verdict.kind = MutantVerdict::Kind::Surviving;
          verdict.sweep_scene = int(s);
          verdict.bad_pixels = diff.bad_pixels;
        }
      }
    }
    report.verdicts.push_back(verdict);
  }
  return report;
}

void writeKilledMutants(const AdequacyReport& report, const std::string& folder) {
  const std::string source =
      readFileText(phongShaderFiles(shaderDirectory()).fragment_path, kMiB, "shader files");
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw Error(folder, "cannot make the folder: " + ec.message());
  for (std::size_t i = 0; i < report.mutants.size(); ++i) {
    if (report.verdicts[i].kind != MutantVerdict::Kind::Killed) continue;
    const Mutant& m = report.mutants[i];
    std::string name = m.id;
    for (char& c : name) {
      if (c == '@' || c == ':' || c == '/') c = '-';
    }
    const std::string text = "// mutant " + m.id + ": " + m.says() + "\n" + applyMutant(m, source);
    writeFileAtomic(folder + "/" + name + ".frag",
                    std::vector<std::uint8_t>(text.begin(), text.end()));
  }
}

std::string formatAdequacy(const AdequacyReport& report, bool list_equivalent) {
  using Kind = MutantVerdict::Kind;
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%-16s %7s %10s %9s %13s\n", "operator", "killed", "equivalent",
                "surviving", "do not build");
  out += line;
  for (const MutationOperator& op : mutationOperators()) {
    int n[4] = {0, 0, 0, 0};
    for (std::size_t i = 0; i < report.mutants.size(); ++i) {
      if (report.mutants[i].op == op.name) ++n[int(report.verdicts[i].kind)];
    }
    std::snprintf(line, sizeof line, "%-16s %7d %10d %9d %13d\n", op.name, n[1], n[2], n[3], n[0]);
    out += line;
  }
  std::snprintf(line, sizeof line,
                "%zu mutants of shade() and its helpers over %d graded cases: %d killed, %d "
                "equivalent, %d surviving, %d do not build\n",
                report.mutants.size(), report.cases, report.count(Kind::Killed),
                report.count(Kind::Equivalent), report.count(Kind::Surviving),
                report.count(Kind::Stillborn));
  out += line;
  for (std::size_t i = 0; i < report.mutants.size(); ++i) {
    const Mutant& m = report.mutants[i];
    const MutantVerdict& v = report.verdicts[i];
    if (v.kind == Kind::Surviving) {
      out += "surviving " + m.id + " (" + m.function + ", line " + std::to_string(m.line) +
             "): " + m.says() + ": no graded case fails it; sweep scene " +
             std::to_string(v.sweep_scene) + " shows it (" + std::to_string(v.bad_pixels) +
             " pixels, " + std::to_string(v.max_difference) + "/255)\n";
    }
  }
  for (std::size_t i = 0; i < report.mutants.size() && list_equivalent; ++i) {
    const Mutant& m = report.mutants[i];
    const MutantVerdict& v = report.verdicts[i];
    if (v.kind != Kind::Equivalent) continue;
    out += "equivalent " + m.id + " (" + m.function + ", line " + std::to_string(m.line) +
           "): " + m.says() + ": no pixel of the " + std::to_string(report.sweep.size()) +
           " sweep scenes differs by more than " + std::to_string(report.tolerance) +
           "/255 (at most " + std::to_string(v.max_difference) + ")\n";
  }
  return out;
}

}  // namespace phong
