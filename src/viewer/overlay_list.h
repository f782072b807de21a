// A draw list of its own for one small thing drawn over the 3-D view (an edge arrow, a label,
// the legend): an invisible, input-less ImGui window over the whole display. The panel cache
// (overlay_cache.h) blends one rectangle per draw list; things drawn into one shared list (the
// background list) would make one rectangle around all of them, across the view.
#pragma once

#include <imgui.h>

namespace phong {

class OverlayList {
 public:
  explicit OverlayList(const char* id) {
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(0.0f, 0.0f));
    ImGui::SetNextWindowSize(io.DisplaySize);
    ImGui::Begin(id, nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground |
                     ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoBringToFrontOnFocus |
                     ImGuiWindowFlags_NoNav);
    list_ = ImGui::GetWindowDrawList();
  }
  ~OverlayList() { ImGui::End(); }
  OverlayList(const OverlayList&) = delete;
  OverlayList& operator=(const OverlayList&) = delete;

  ImDrawList* operator->() const { return list_; }

 private:
  ImDrawList* list_ = nullptr;
};

}  // namespace phong
