#include "viewer/scene_history.h"

namespace phong {

void SceneHistory::reset(const Scene& scene) {
  settled_ = scene;
  undo_.clear();
  redo_.clear();
}

void SceneHistory::settle(const Scene& scene, bool editing) {
  if (editing || scene == settled_) return;
  undo_.push_back(settled_);
  if (undo_.size() > kMaxSteps) undo_.erase(undo_.begin());
  redo_.clear();
  settled_ = scene;
}

bool SceneHistory::undo(Scene& scene) {
  // An edit not settled yet (made this frame) is undone first: settle it now.
  settle(scene, false);
  if (undo_.empty()) return false;
  redo_.push_back(settled_);
  settled_ = undo_.back();
  undo_.pop_back();
  scene = settled_;
  return true;
}

bool SceneHistory::redo(Scene& scene) {
  if (redo_.empty() || scene != settled_) return false;
  undo_.push_back(settled_);
  settled_ = redo_.back();
  redo_.pop_back();
  scene = settled_;
  return true;
}

}  // namespace phong
