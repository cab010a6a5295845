#include "render/yuv_converter.h"

#include <stdexcept>

#include "render/gl_program.h"

namespace lksim {

YuvConverter::YuvConverter() {
  luma_program_ = LinkProgram("fullscreen", "yuv_luma");
  chroma_program_ = LinkProgram("fullscreen", "yuv_chroma");
  glGenVertexArrays(1, &vao_);
}

YuvConverter::~YuvConverter() {
  glDeleteProgram(luma_program_);
  glDeleteProgram(chroma_program_);
  glDeleteVertexArrays(1, &vao_);
  if (luma_fbo_) {
    glDeleteFramebuffers(1, &luma_fbo_);
    glDeleteFramebuffers(1, &chroma_fbo_);
    glDeleteRenderbuffers(1, &luma_rb_);
    glDeleteRenderbuffers(1, &chroma_rb_);
  }
}

void YuvConverter::Resize(int w, int h) {
  if (w == width_ && h == height_) return;
  if (w < 2 || h < 2 || w % 2 || h % 2) throw std::runtime_error("YUV 4:2:0 needs an even frame size");
  width_ = w;
  height_ = h;
  if (!luma_fbo_) {
    glGenFramebuffers(1, &luma_fbo_);
    glGenFramebuffers(1, &chroma_fbo_);
    glGenRenderbuffers(1, &luma_rb_);
    glGenRenderbuffers(1, &chroma_rb_);
  }
  const struct {
    GLuint fbo, rb;
    GLenum format;
    int w, h;
  } targets[2] = {{luma_fbo_, luma_rb_, GL_R8, w, h}, {chroma_fbo_, chroma_rb_, GL_RG8, w / 2, h / 2}};
  for (const auto& t : targets) {
    glBindRenderbuffer(GL_RENDERBUFFER, t.rb);
    glRenderbufferStorage(GL_RENDERBUFFER, t.format, t.w, t.h);
    glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.rb);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("YUV framebuffer incomplete");
  }
}

void YuvConverter::Convert(GLuint frame, int w, int h, std::vector<std::uint8_t>* out) {
  // The caller's framebuffers and viewport come back as they were (the
  // window draws its panels right after).
  GLint draw_fbo = 0, read_fbo = 0, viewport[4];
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_fbo);
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_fbo);
  glGetIntegerv(GL_VIEWPORT, viewport);
  const GLboolean depth = glIsEnabled(GL_DEPTH_TEST), blend = glIsEnabled(GL_BLEND), scissor = glIsEnabled(GL_SCISSOR_TEST);
  Resize(w, h);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, frame);
  glBindVertexArray(vao_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  const size_t luma = static_cast<size_t>(w) * h, quarter = luma / 4;
  out->resize(luma + 2 * quarter);
  // One pass per plane; each reads its target back top row first.
  glBindFramebuffer(GL_FRAMEBUFFER, luma_fbo_);
  glViewport(0, 0, w, h);
  glUseProgram(luma_program_);
  glUniform1i(glGetUniformLocation(luma_program_, "u_frame"), 0);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glReadPixels(0, 0, w, h, GL_RED, GL_UNSIGNED_BYTE, out->data());
  glBindFramebuffer(GL_FRAMEBUFFER, chroma_fbo_);
  glViewport(0, 0, w / 2, h / 2);
  glUseProgram(chroma_program_);
  glUniform1i(glGetUniformLocation(chroma_program_, "u_frame"), 0);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  chroma_.resize(2 * quarter);
  glReadPixels(0, 0, w / 2, h / 2, GL_RG, GL_UNSIGNED_BYTE, chroma_.data());
  std::uint8_t* cb = out->data() + luma;
  std::uint8_t* cr = cb + quarter;
  for (size_t i = 0; i < quarter; ++i) {
    cb[i] = chroma_[2 * i];
    cr[i] = chroma_[2 * i + 1];
  }
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  for (const auto& [cap, on] : {std::pair{GL_DEPTH_TEST, depth}, {GL_BLEND, blend}, {GL_SCISSOR_TEST, scissor}})
    if (on) glEnable(cap);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw_fbo));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_fbo));
  glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
}

}  // namespace lksim
