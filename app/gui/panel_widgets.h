#pragma once
// Small layout helpers shared by the panels: everything sized from the
// column's width, so that nothing is cut at the narrowest column.
#include <imgui.h>

#include <initializer_list>

namespace lksim {

inline float ButtonWidth(const char* label) {
  return ImGui::CalcTextSize(label, nullptr, true).x + 2 * ImGui::GetStyle().FramePadding.x;
}

inline float RadioWidth(const char* label) {
  return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize(label, nullptr, true).x;
}

// The next item goes on the previous one's line if `width` px still fit there.
inline void SameLineIfFits(float width) {
  const float right = ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + width;
  if (right <= ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x) ImGui::SameLine();
}

// Widgets fill the line and leave room on their right for the widest label.
inline void PushWidthForLabels(std::initializer_list<const char*> labels) {
  float w = 0;
  for (const char* l : labels) w = ImGui::CalcTextSize(l, nullptr, true).x > w ? ImGui::CalcTextSize(l, nullptr, true).x : w;
  ImGui::PushItemWidth(-(w + ImGui::GetStyle().ItemInnerSpacing.x + 1));
}

}  // namespace lksim
