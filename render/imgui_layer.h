#pragma once
// Dear ImGui on the current GL context, through imgui_impl_opengl3 compiled
// in this tree (render/CMakeLists.txt). Fixed DeltaTime and no .ini file, so
// frames are repeatable. Draws into whatever framebuffer is bound.
struct ImGuiContext;

namespace lksim {

class ImGuiLayer {
 public:
  ImGuiLayer();  // creates the ImGui context and the GL backend
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  void BeginFrame(int width_px, int height_px, float delta_s = 1.0f / 30.0f);
  void EndFrame();  // renders the frame's draw lists into the bound framebuffer

 private:
  ::ImGuiContext* ctx_ = nullptr;  // this layer's own context, made current in BeginFrame
};

}  // namespace lksim
