#include "grade/mutant_diagnosis.h"

#include <algorithm>
#include <memory>

#include "grade/variant_folder.h"
#include "util/error.h"
#include "util/files.h"
#include "util/paths.h"

namespace phong {
namespace {

// How many of the ranked mutants are drawn again in full.
constexpr std::size_t kConfirmed = 6;

struct Ranked {
  std::size_t mutant;
  int other_failures;  // cases the mutant fails that the student passes: none, to be named
  double distance;     // mean thumbnail distance over the explainable failing cases
};

MatchedEdit editOf(const Mutant& m) {
  MatchedEdit e;
  e.id = m.id;
  for (const MutationOperator& op : mutationOperators()) {
    if (m.op == op.name) e.op_what = op.what;
  }
  e.says = m.says();
  e.function = m.function;
  e.line = m.line;
  e.line_before = m.line_before;
  e.line_after = m.line_after;
  return e;
}

}  // namespace

std::vector<MistakeMatch> matchMutants(const MutantFrames& mutants, const StudentFailures& student,
                                       const std::function<int(Renderer&)>& matched) {
  if (student.explainable <= 0) return {};
  std::vector<bool> fails_too(student.frames.size(), false);
  for (std::size_t i : student.failing) fails_too[i] = true;
  std::vector<Thumbnail> thumbs(student.frames.size());
  for (std::size_t i : student.failing) thumbs[i] = thumbnail(student.frames[i]);

  std::vector<Ranked> ranked;
  for (std::size_t m = 0; m < mutants.mutants.size(); ++m) {
    if (!mutants.builds[m]) continue;
    Ranked r{m, 0, 0.0};
    bool covers = true;
    for (std::size_t i : student.failing) {
      if (student.flat[i]) continue;
      if (!mutants.fails[m][i]) {
        covers = false;  // the mutant draws this case as the project does: not the student's
        break;
      }
      r.distance += thumbnailDistance(thumbs[i], mutants.thumbs[m][i]);
    }
    if (!covers) continue;
    for (std::size_t c = 0; c < fails_too.size(); ++c) {
      r.other_failures += mutants.fails[m][c] && !fails_too[c];
    }
    // A case the student passes that the mutant fails: the student did not make that edit.
    if (r.other_failures > 0) continue;
    r.distance /= student.explainable;
    ranked.push_back(r);
  }
  std::sort(ranked.begin(), ranked.end(),
            [](const Ranked& a, const Ranked& b) { return a.distance < b.distance; });
  if (ranked.size() > kConfirmed) ranked.resize(kConfirmed);

  const ShaderFiles project = phongShaderFiles(shaderDirectory());
  const std::string source = readFileText(project.fragment_path, kMiB, "shader files");
  VariantFolder folder;
  std::vector<MistakeMatch> out;
  for (const Ranked& r : ranked) {
    const Mutant& m = mutants.mutants[r.mutant];
    Renderer built(ShaderFiles{project.vertex_path, folder.write(m.id, applyMutant(m, source))});
    const int count = matched(built);
    if (count < student.explainable) continue;
    MistakeMatch match;
    match.names = {"edit:" + m.id};
    match.says = {m.says()};
    match.matched = count;
    match.edit = editOf(m);
    out.push_back(std::move(match));
  }
  return out;
}

}  // namespace phong
