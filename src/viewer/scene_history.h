// Undo and redo of every edit in the viewer (keys, the panel, the mouse's camera): snapshots of
// the scene. The frame loop settles each frame: a scene that differs from the last settled one
// is one step, so a drag of a slider or an orbit of the camera is one undo, not a hundred.
#pragma once

#include <cstddef>
#include <vector>

#include "scene/scene.h"

namespace phong {

class SceneHistory {
 public:
  // Forgets everything: `scene` is where undo stops (a file opened, a lesson step entered).
  void reset(const Scene& scene);
  // After a frame: when `scene` is not the last settled one and no edit is in progress (a drag,
  // a field being typed into), it becomes a step; redo is then gone.
  void settle(const Scene& scene, bool editing);
  // Puts the scene before the last step into `scene`; false when there is none.
  bool undo(Scene& scene);
  bool redo(Scene& scene);
  std::size_t undoSteps() const { return undo_.size(); }
  std::size_t redoSteps() const { return redo_.size(); }

  static constexpr std::size_t kMaxSteps = 500;  // a scene is a few kilobytes

 private:
  Scene settled_;
  std::vector<Scene> undo_, redo_;
};

}  // namespace phong
