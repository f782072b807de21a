#include "grade/mistake_matrix.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>

#include "grade/cases.h"
#include "image/image_diff.h"
#include "render/renderer.h"
#include "util/paths.h"

namespace phong {

std::vector<std::string> MistakeMatrix::invisible() const {
  std::vector<std::string> out;
  for (std::size_t a = 0; a < names.size(); ++a) {
    if (failing[a] == 0) out.push_back(names[a]);
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> MistakeMatrix::confused() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (std::size_t a = 0; a < names.size(); ++a) {
    for (std::size_t b = 0; b < names.size(); ++b) {
      if (a != b && failing[a] > 0 && explained[a][b] == failing[a]) {
        out.emplace_back(names[a], names[b]);
      }
    }
  }
  return out;
}

MistakeFrames drawMistakeFrames(const GradeJob& job) {
  std::map<std::string, ModelData> models;
  std::vector<std::string> not_graded;
  const std::vector<GradeCase> cases = loadGradeCases(job, models, &not_graded);
  std::unique_ptr<HeadlessContext> context =
      makeHeadlessContext(job.width, job.height, job.headless);
  Renderer reference(phongShaderFiles(shaderDirectory()));
  MistakeShaders shaders;

  MistakeFrames out;
  for (const GradeCase& c : cases) out.cases.push_back(c.name);
  const auto drawAll = [&](Renderer& renderer, bool report_exact) {
    CaseDrawer drawer(renderer, models);
    std::vector<ImageRGBA8> drawn;
    for (const GradeCase& c : cases) {
      Scene scene = c.scene;
      if (report_exact) scene.lighting_model.code = Code::Report;
      drawn.push_back(drawer.draw(scene));
    }
    out.frames.push_back(std::move(drawn));
  };
  drawAll(reference, false);
  for (const Mistake& mistake : shaders.catalogue()) {
    drawAll(*shaders.build({&mistake}), false);
    out.names.push_back(mistake.name);
  }
  drawAll(reference, true);
  out.names.push_back(kReportExactName);
  return out;
}

MistakeMatrix buildMistakeMatrix(const GradeJob& job) {
  const MistakeFrames drawn = drawMistakeFrames(job);
  const std::vector<std::vector<ImageRGBA8>>& frames = drawn.frames;
  MistakeMatrix matrix;
  matrix.cases = int(drawn.cases.size());
  matrix.names = drawn.names;
  const auto same = [&](const ImageRGBA8& a, const ImageRGBA8& b) {
    return compareImages(a, b, job.tolerance).passes(job.max_bad_percent);
  };
  const std::size_t n = matrix.names.size();
  matrix.failing.assign(n, 0);
  matrix.explained.assign(n, std::vector<int>(n, 0));
  for (std::size_t a = 0; a < n; ++a) {
    const std::vector<ImageRGBA8>& made = frames[a + 1];
    for (std::size_t c = 0; c < drawn.cases.size(); ++c) {
      if (same(frames[0][c], made[c])) continue;  // the case does not see mistake a
      matrix.failing[a] += 1;
      for (std::size_t b = 0; b < n; ++b) matrix.explained[a][b] += same(frames[b + 1][c], made[c]);
    }
  }
  return matrix;
}

std::string formatMistakeMatrix(const MistakeMatrix& m) {
  std::size_t width = 8;
  for (const std::string& name : m.names) width = std::max(width, name.size());
  char line[512];
  std::snprintf(line, sizeof line, "%-*s %5s  %s\n", int(width), "mistake", "fails",
                "closest other mistake (of its failing cases, those the other explains)");
  std::string out = line;
  for (std::size_t a = 0; a < m.names.size(); ++a) {
    std::size_t closest = a;
    for (std::size_t b = 0; b < m.names.size(); ++b) {
      if (b != a && (closest == a || m.explained[a][b] > m.explained[a][closest])) closest = b;
    }
    std::string other = "-";
    if (closest != a && m.explained[a][closest] > 0) {
      other = m.names[closest] + " " + std::to_string(m.explained[a][closest]) + "/" +
              std::to_string(m.failing[a]);
    }
    std::snprintf(line, sizeof line, "%-*s %2d/%-2d  %s\n", int(width), m.names[a].c_str(),
                  m.failing[a], m.cases, other.c_str());
    out += line;
  }
  const auto invisible = m.invisible();
  const auto confused = m.confused();
  for (const std::string& name : invisible) {
    out += "CANNOT TELL: " + name + " from the correct shader: no case differs\n";
  }
  for (const auto& [a, b] : confused) {
    out += "CANNOT TELL: " + a + " from " + b + ": " + b + " explains every case " + a + " fails\n";
  }
  if (invisible.empty() && confused.empty()) {
    out += "every mistake is told apart from the correct shader and from every other, over " +
           std::to_string(m.cases) + " cases\n";
  }
  return out;
}

}  // namespace phong
