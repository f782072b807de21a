// Scene files: JSON ⇄ Scene. Strict: unknown keys, wrong types, wrong lengths and impossible values
// are errors that name the file and the field (`scene.json: lights[2].cutoff_deg: must be in (0,
// 90]`).
#pragma once

#include <cstdint>
#include <string>

#include "scene/scene.h"

namespace phong {

// Parses scene JSON text. `file` names the source in errors; `base_dir` resolves `mesh`.
Scene parseScene(const std::string& text, const std::string& file, const std::string& base_dir);

// Reads and parses a scene file; the mesh path is resolved relative to the file's folder.
Scene loadScene(const std::string& path);

// Checks the values of a scene built or edited in code (the same rules as the parser).
// Throws phong::Error naming `file` and the field.
void validateScene(const Scene& scene, const std::string& file);

// Serialises in the same schema, every field written; load(save(s)) == s.
std::string sceneToJson(const Scene& scene);

// Writes atomically.
void saveScene(const Scene& scene, const std::string& path);

// Largest scene file read: a scene is a few kilobytes; this bounds what a hostile one costs.
constexpr std::uint64_t kMaxSceneFileBytes = std::uint64_t(8) << 20;

// Largest render size a scene may ask for; the context may allow less (checked when rendering).
constexpr int kMaxRenderEdge = 16384;

}  // namespace phong
