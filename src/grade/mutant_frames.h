// The mutants' frames of a graded suite (docs/grading.md, "Diagnosis beyond the catalogue"):
// which cases each single-edit mutant of the project's shader fails, and a thumbnail of its
// frame there. Drawn once per suite, shader and driver, and kept on disk under a key made of all
// three (the shaders' text, the cases, the project's own frames, GL_RENDERER and GL_VERSION), so
// that a class pays once. A file that is missing, stale (another key) or corrupt (its checksum,
// its mutants not today's) is drawn again, never trusted.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "grade/mutants.h"
#include "image/image.h"
#include "scene/scene.h"

namespace phong {

struct GradeJob;

// A frame shrunk to kThumbWidth × kThumbHeight block means, RGB: enough to rank mutants against
// a student's frames before the best few are drawn again in full.
constexpr int kThumbWidth = 16, kThumbHeight = 12;
using Thumbnail = std::vector<std::uint8_t>;
Thumbnail thumbnail(const ImageRGBA8& frame);
// Mean absolute difference per channel, out of 255.
double thumbnailDistance(const Thumbnail& a, const Thumbnail& b);

// FNV-1a, 64 bits: the cache's key and its checksum (not a defence against an attacker: the
// cache is the user's own, and a match is always confirmed by drawing).
class Fnv64 {
 public:
  void add(const void* data, std::size_t size);
  void add(const std::string& text);
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ull;
};

// The key of a suite's mutant frames: both shaders' text, the grading's size and tolerance, each
// case's name and scene, the hash of the project's frame of it, and the driver.
std::uint64_t mutantFramesKey(const GradeJob& job, const std::vector<std::string>& case_names,
                              const std::vector<std::string>& scene_texts,
                              const std::vector<std::uint64_t>& expected_frames);
std::uint64_t frameHash(const ImageRGBA8& frame);

struct MutantFrames {
  std::uint64_t key = 0;
  std::vector<Mutant> mutants;                 // generateMutants of the project's shader
  std::vector<bool> builds;                    // [m]
  std::vector<std::vector<bool>> fails;        // [m][case], under the job's tolerance
  std::vector<std::vector<Thumbnail>> thumbs;  // [m][case]: empty where m passes the case
};

// The folder the frames are kept in: $PHONG_DEMO_CACHE_DIR, else $XDG_CACHE_HOME/phong-demo,
// else ~/.cache/phong-demo.
std::string mutantCacheFolder();
std::string mutantCachePath(std::uint64_t key);

// The frames under `key`, or nothing where the file is missing, stale or corrupt.
std::optional<MutantFrames> loadMutantFrames(std::uint64_t key, const std::vector<Mutant>& mutants);

// Draws every mutant over the job's cases and keeps the result on disk (atomically: two graders
// drawing at once leave one whole file), unless a whole file of the same key is there already.
// Returns how many mutants were drawn (0: they were on disk). Throws phong::Error. The
// project's shaders only: no student's code runs here.
int buildMutantFrames(const GradeJob& job);

}  // namespace phong
