#include "grade/mutant_frames.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>

#include "gl/gl.h"
#include "grade/cases.h"
#include "grade/grade.h"
#include "grade/variant_folder.h"
#include "headless/render_job.h"
#include "image/image_diff.h"
#include "render/renderer.h"
#include "scene/scene_json.h"
#include "util/error.h"
#include "util/files.h"
#include "util/paths.h"

namespace fs = std::filesystem;

namespace phong {
namespace {

constexpr char kMagic[] = "phong-demo mutant frames\n";
constexpr std::uint32_t kVersion = 1;

void putU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(std::uint8_t(v >> (8 * i)));
}
void putU64(std::vector<std::uint8_t>& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(std::uint8_t(v >> (8 * i)));
}

// Reads what putU32 and friends wrote; any read past the end makes it bad, and stays so.
class Reader {
 public:
  Reader(const std::vector<std::uint8_t>& bytes, std::size_t at) : b_(bytes), at_(at) {}
  std::uint64_t number(int size) {
    if (at_ + std::size_t(size) > b_.size()) {
      bad_ = true;
      return 0;
    }
    std::uint64_t v = 0;
    for (int i = 0; i < size; ++i) v |= std::uint64_t(b_[at_ + std::size_t(i)]) << (8 * i);
    at_ += std::size_t(size);
    return v;
  }
  bool bytes(std::size_t n, std::vector<std::uint8_t>* into) {
    if (bad_ || at_ + n > b_.size()) return !(bad_ = true);
    into->assign(b_.begin() + long(at_), b_.begin() + long(at_ + n));
    at_ += n;
    return true;
  }
  bool bad() const { return bad_; }
  bool atEnd() const { return at_ == b_.size(); }

 private:
  const std::vector<std::uint8_t>& b_;
  std::size_t at_;
  bool bad_ = false;
};

std::vector<std::uint8_t> payloadOf(const MutantFrames& frames) {
  std::vector<std::uint8_t> out;
  putU32(out, std::uint32_t(frames.mutants.size()));
  putU32(out, std::uint32_t(frames.fails.empty() ? 0 : frames.fails.front().size()));
  for (std::size_t m = 0; m < frames.mutants.size(); ++m) {
    putU32(out, std::uint32_t(frames.mutants[m].edit.begin));
    putU32(out, std::uint32_t(frames.mutants[m].edit.end));
    putU32(out, std::uint32_t(frames.mutants[m].id.size()));
    out.insert(out.end(), frames.mutants[m].id.begin(), frames.mutants[m].id.end());
    out.push_back(frames.builds[m]);
    for (std::size_t c = 0; c < frames.fails[m].size(); ++c) {
      out.push_back(frames.fails[m][c]);
      if (frames.fails[m][c]) {
        out.insert(out.end(), frames.thumbs[m][c].begin(), frames.thumbs[m][c].end());
      }
    }
  }
  return out;
}

}  // namespace

Thumbnail thumbnail(const ImageRGBA8& frame) {
  Thumbnail out(std::size_t(kThumbWidth * kThumbHeight * 3), 0);
  for (int ty = 0; ty < kThumbHeight; ++ty) {
    for (int tx = 0; tx < kThumbWidth; ++tx) {
      const int x0 = tx * frame.width / kThumbWidth, x1 = (tx + 1) * frame.width / kThumbWidth;
      const int y0 = ty * frame.height / kThumbHeight, y1 = (ty + 1) * frame.height / kThumbHeight;
      long sum[3] = {0, 0, 0};
      long n = 0;
      for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x, ++n) {
          const std::uint8_t* p = frame.pixel(x, y);
          for (int c = 0; c < 3; ++c) sum[c] += p[c];
        }
      }
      for (int c = 0; c < 3; ++c) {
        out[std::size_t((ty * kThumbWidth + tx) * 3 + c)] = std::uint8_t(n ? sum[c] / n : 0);
      }
    }
  }
  return out;
}

double thumbnailDistance(const Thumbnail& a, const Thumbnail& b) {
  if (a.size() != b.size() || a.empty()) return 255.0;
  long total = 0;
  for (std::size_t i = 0; i < a.size(); ++i) total += std::abs(int(a[i]) - int(b[i]));
  return double(total) / double(a.size());
}

void Fnv64::add(const void* data, std::size_t size) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  for (std::size_t i = 0; i < size; ++i) hash_ = (hash_ ^ p[i]) * 0x100000001b3ull;
}
void Fnv64::add(const std::string& text) {
  const std::uint64_t size = text.size();
  add(&size, sizeof size);
  add(text.data(), text.size());
}

std::uint64_t frameHash(const ImageRGBA8& frame) {
  Fnv64 h;
  h.add(&frame.width, sizeof frame.width);
  h.add(&frame.height, sizeof frame.height);
  h.add(frame.pixels.data(), frame.pixels.size());
  return h.value();
}

std::uint64_t mutantFramesKey(const GradeJob& job, const std::vector<std::string>& case_names,
                              const std::vector<std::string>& scene_texts,
                              const std::vector<std::uint64_t>& expected_frames) {
  const ShaderFiles project = phongShaderFiles(shaderDirectory());
  Fnv64 h;
  h.add(kMagic);
  h.add(&kVersion, sizeof kVersion);
  // The whole stage a mutant is drawn in: the exercise file and the harness around it.
  h.add(wholeFragmentStage(shaderDirectory(),
                           readFileText(project.fragment_path, kMiB, "shader files")));
  h.add(readFileText(project.vertex_path, kMiB, "shader files"));
  h.add(std::to_string(job.width) + "x" + std::to_string(job.height) + " tolerance " +
        std::to_string(job.tolerance) + " " + std::to_string(job.max_bad_percent));
  for (std::size_t i = 0; i < case_names.size(); ++i) {
    h.add(case_names[i]);
    h.add(scene_texts[i]);
    h.add(&expected_frames[i], sizeof expected_frames[i]);
  }
  h.add(glRendererName());
  h.add(glVersionName());
  return h.value();
}

std::string mutantCacheFolder() {
  if (const char* dir = std::getenv("PHONG_DEMO_CACHE_DIR"); dir && *dir) return dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) {
    return std::string(xdg) + "/phong-demo";
  }
  const char* home = std::getenv("HOME");
  return std::string(home && *home ? home : "/tmp") + "/.cache/phong-demo";
}

std::string mutantCachePath(std::uint64_t key) {
  char name[64];
  std::snprintf(name, sizeof name, "/mutant-frames-%016llx.bin",
                static_cast<unsigned long long>(key));
  return mutantCacheFolder() + name;
}

std::optional<MutantFrames> loadMutantFrames(std::uint64_t key,
                                             const std::vector<Mutant>& mutants) {
  const std::string path = mutantCachePath(key);
  std::vector<std::uint8_t> bytes;
  try {
    if (!fileExists(path)) return std::nullopt;
    bytes = readFileBytes(path, 256 * kMiB, "mutant frames");
    allowReplacingInput(path);  // the cache's own file, not the user's: drawn again over it
  } catch (const Error&) {
    return std::nullopt;
  }
  const std::size_t magic = std::strlen(kMagic);
  if (bytes.size() < magic || std::memcmp(bytes.data(), kMagic, magic) != 0) return std::nullopt;
  Reader head(bytes, magic);
  if (head.number(4) != kVersion || head.number(8) != key) return std::nullopt;
  const std::uint64_t checksum = head.number(8);
  if (head.bad()) return std::nullopt;
  const std::size_t payload_at = magic + 20;
  Fnv64 sum;
  sum.add(bytes.data() + payload_at, bytes.size() - payload_at);
  if (sum.value() != checksum) return std::nullopt;
  Reader r(bytes, payload_at);
  MutantFrames frames;
  frames.key = key;
  frames.mutants = mutants;
  const std::size_t count = r.number(4), cases = r.number(4);
  if (count != mutants.size()) return std::nullopt;
  std::vector<std::uint8_t> id, thumb;
  for (std::size_t m = 0; m < count && !r.bad(); ++m) {
    const std::size_t begin = r.number(4), end = r.number(4);
    if (!r.bytes(r.number(4), &id)) return std::nullopt;
    if (begin != mutants[m].edit.begin || end != mutants[m].edit.end ||
        std::string(id.begin(), id.end()) != mutants[m].id) {
      return std::nullopt;  // another shader's mutants
    }
    frames.builds.push_back(r.number(1) != 0);
    frames.fails.emplace_back(cases, false);
    frames.thumbs.emplace_back(cases);
    for (std::size_t c = 0; c < cases && !r.bad(); ++c) {
      frames.fails[m][c] = r.number(1) != 0;
      if (frames.fails[m][c] && r.bytes(std::size_t(kThumbWidth * kThumbHeight * 3), &thumb)) {
        frames.thumbs[m][c] = thumb;
      }
    }
  }
  if (r.bad() || !r.atEnd()) return std::nullopt;
  return frames;
}

int buildMutantFrames(const GradeJob& job) {
  const ShaderFiles project = phongShaderFiles(shaderDirectory());
  const std::string source = readFileText(project.fragment_path, kMiB, "shader files");
  std::map<std::string, ModelData> models;
  std::vector<std::string> not_graded;
  const std::vector<GradeCase> cases = loadGradeCases(job, models, &not_graded);
  std::unique_ptr<HeadlessContext> context =
      makeHeadlessContext(job.width, job.height, job.headless);
  Renderer reference(project);
  CaseDrawer reference_drawer(reference, models);
  std::vector<ImageRGBA8> expected;
  std::vector<std::string> names, texts;
  std::vector<std::uint64_t> hashes;
  for (const GradeCase& c : cases) {
    expected.push_back(reference_drawer.draw(c.scene));
    names.push_back(c.name);
    texts.push_back(sceneToJson(c.scene));
    hashes.push_back(frameHash(expected.back()));
  }
  MutantFrames frames;
  frames.key = mutantFramesKey(job, names, texts, hashes);
  frames.mutants = generateMutants(source);
  if (loadMutantFrames(frames.key, frames.mutants)) return 0;  // drawn before, and whole
  VariantFolder folder;
  for (const Mutant& mutant : frames.mutants) {
    if (job.on_progress) job.on_progress("drawing mutant " + mutant.id);
    frames.fails.emplace_back(cases.size(), false);
    frames.thumbs.emplace_back(cases.size());
    std::unique_ptr<Renderer> built;
    try {
      built = std::make_unique<Renderer>(
          ShaderFiles{project.vertex_path, folder.write(mutant.id, applyMutant(mutant, source))});
    } catch (const Error&) {
      frames.builds.push_back(false);
      continue;
    }
    frames.builds.push_back(true);
    CaseDrawer drawer(*built, models);
    for (std::size_t c = 0; c < cases.size(); ++c) {
      const ImageRGBA8 drawn = drawer.draw(cases[c].scene);
      if (compareImages(expected[c], drawn, job.tolerance).passes(job.max_bad_percent)) continue;
      frames.fails.back()[c] = true;
      frames.thumbs.back()[c] = thumbnail(drawn);
    }
  }
  const std::vector<std::uint8_t> payload = payloadOf(frames);
  std::vector<std::uint8_t> file(kMagic, kMagic + std::strlen(kMagic));
  putU32(file, kVersion);
  putU64(file, frames.key);
  Fnv64 sum;
  sum.add(payload.data(), payload.size());
  putU64(file, sum.value());
  file.insert(file.end(), payload.begin(), payload.end());
  std::error_code ec;
  fs::create_directories(mutantCacheFolder(), ec);
  if (ec) throw Error(mutantCacheFolder(), "cannot make the cache folder: " + ec.message());
  writeFileAtomic(mutantCachePath(frames.key), file);
  return int(frames.mutants.size());
}

}  // namespace phong
