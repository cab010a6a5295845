#include "render/renderer.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "render/render_files.h"

namespace lksim {
namespace {

GLuint Compile(GLenum type, const std::string& src, const std::string& name) {
  const GLuint s = glCreateShader(type);
  const char* text = src.c_str();
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error("shader " + name + " does not compile: " + log);
  }
  return s;
}

// The shaders are built into the render module (render_files.h): the ones
// it was built with, wherever it runs.
std::string Shader(const std::string& name) {
  if (auto text = BuiltInRenderFile("shaders/" + name)) return *text;
  throw std::runtime_error("shader " + name + " is not built into the render module");
}

GLuint Program(const std::string& stem) {
  const std::string vs = Shader(stem + ".vert.glsl");
  const std::string fs = Shader(stem + ".frag.glsl");
  const GLuint p = glCreateProgram();
  const GLuint v = Compile(GL_VERTEX_SHADER, vs, stem + ".vert"), f = Compile(GL_FRAGMENT_SHADER, fs, stem + ".frag");
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("shader program " + stem + " does not link");
  return p;
}

void SetMat4(GLuint program, const char* name, const Mat4f& m) {
  glUniformMatrix4fv(glGetUniformLocation(program, name), 1, GL_FALSE, m.data());
}

}  // namespace

std::string Renderer::GlVersion() {
  const GLubyte* v = glGetString(GL_VERSION);
  if (!v) throw std::runtime_error("the GL context is unusable: glGetString(GL_VERSION) is null");
  return reinterpret_cast<const char*>(v);
}

std::string Renderer::GlRenderer() {
  const GLubyte* r = glGetString(GL_RENDERER);
  return r ? reinterpret_cast<const char*>(r) : "unknown";
}

Renderer::GpuModel Renderer::Upload(const VehicleModel& model) {
  GpuModel out;
  out.hubs = model.hubs, out.lo = model.lo, out.hi = model.hi;
  for (const MeshPart& m : model.parts) {
    GpuPart g;
    g.color = m.color;
    g.specular = m.specular;
    g.shininess = m.shininess;
    g.emissive = m.emissive;
    g.paint = m.paint;
    g.wheel = m.wheel;
    g.count = static_cast<GLsizei>(m.positions.size() / 3);
    std::vector<float> interleaved;
    for (size_t i = 0; i < m.positions.size(); i += 3) {
      interleaved.insert(interleaved.end(), {m.positions[i], m.positions[i + 1], m.positions[i + 2]});
      interleaved.insert(interleaved.end(), {m.normals[i], m.normals[i + 1], m.normals[i + 2]});
    }
    glGenVertexArrays(1, &g.vao);
    glGenBuffers(1, &g.vbo);
    glBindVertexArray(g.vao);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)), interleaved.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    out.parts.push_back(g);
  }
  return out;
}

Renderer::Renderer(const VehicleModel& model, const VehicleModel* motorcycle) {
  GlVersion();  // throws on a dead context
  mesh_program_ = Program("mesh");
  flat_program_ = Program("flat");
  sky_program_ = Program("sky");
  glGenVertexArrays(1, &sky_vao_);
  car_ = Upload(model);
  if (motorcycle) motorcycle_ = Upload(*motorcycle);
  glGenVertexArrays(1, &ground_vao_);
  glGenBuffers(1, &ground_vbo_);
  glBindVertexArray(ground_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, ground_vbo_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(ColoredVertex), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(ColoredVertex), reinterpret_cast<void*>(3 * sizeof(float)));
  glBindVertexArray(0);
}

Renderer::~Renderer() {
  for (GpuModel* m : {&car_, &motorcycle_})
    for (GpuPart& g : m->parts) {
      glDeleteBuffers(1, &g.vbo);
      glDeleteVertexArrays(1, &g.vao);
    }
  glDeleteBuffers(1, &ground_vbo_);
  glDeleteVertexArrays(1, &ground_vao_);
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (color_rb_) glDeleteRenderbuffers(1, &color_rb_);
  if (depth_rb_) glDeleteRenderbuffers(1, &depth_rb_);
  if (msaa_fbo_) glDeleteFramebuffers(1, &msaa_fbo_);
  if (msaa_color_rb_) glDeleteRenderbuffers(1, &msaa_color_rb_);
  if (msaa_depth_rb_) glDeleteRenderbuffers(1, &msaa_depth_rb_);
  glDeleteProgram(mesh_program_);
  glDeleteProgram(flat_program_);
  glDeleteProgram(sky_program_);
  glDeleteVertexArrays(1, &sky_vao_);
}

void Renderer::Resize(int w, int h) {
  if (w == width_ && h == height_ && fbo_) return;
  if (w < 1 || h < 1) throw std::runtime_error("render size must be at least 1x1");
  width_ = w;
  height_ = h;
  if (!fbo_) {
    glGenFramebuffers(1, &fbo_);
    glGenRenderbuffers(1, &color_rb_);
    glGenRenderbuffers(1, &depth_rb_);
  }
  glBindRenderbuffer(GL_RENDERBUFFER, color_rb_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_rb_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("framebuffer incomplete");
  AllocateMsaa();
}

void Renderer::SetMsaaSamples(int samples) {
  if (!IsMsaaSampleCount(samples)) throw std::runtime_error("MSAA samples must be 0, 2, 4 or 8");
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples = std::min(samples, static_cast<int>(max_samples));
  if (samples == samples_) return;
  samples_ = samples;
  if (fbo_) AllocateMsaa();
}

void Renderer::AllocateMsaa() {
  if (samples_ == 0) {
    if (msaa_fbo_) {
      glDeleteFramebuffers(1, &msaa_fbo_);
      glDeleteRenderbuffers(1, &msaa_color_rb_);
      glDeleteRenderbuffers(1, &msaa_depth_rb_);
      msaa_fbo_ = msaa_color_rb_ = msaa_depth_rb_ = 0;
    }
    return;
  }
  if (!msaa_fbo_) {
    glGenFramebuffers(1, &msaa_fbo_);
    glGenRenderbuffers(1, &msaa_color_rb_);
    glGenRenderbuffers(1, &msaa_depth_rb_);
  }
  glBindRenderbuffer(GL_RENDERBUFFER, msaa_color_rb_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width_, height_);
  glBindRenderbuffer(GL_RENDERBUFFER, msaa_depth_rb_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH_COMPONENT24, width_, height_);
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color_rb_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_depth_rb_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("multisampled framebuffer incomplete");
}

void Renderer::BindFramebuffer() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, width_, height_);
}

void Renderer::Draw(const Scene& scene, const std::vector<ScreenBox>& covered) {
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_ ? msaa_fbo_ : fbo_);
  glViewport(0, 0, width_, height_);
  // Depth only: every pixel gets the ground, a car or the sky (drawn last
  // where nothing else is), so clearing the colour would be a wasted pass.
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  // The covered boxes: filled with their background colour and closed at
  // the near plane (depth 0), so that every later fragment there fails the
  // depth test before it is shaded. A scissored clear costs a memset.
  if (!covered.empty()) {
    glEnable(GL_SCISSOR_TEST);
    glClearColor(kPanelRgb[0] / 255.0f, kPanelRgb[1] / 255.0f, kPanelRgb[2] / 255.0f, 1);
    glClearDepth(0.0);
    for (const ScreenBox& b : covered) {
      const int x0 = static_cast<int>(std::lround(b.x0)), x1 = static_cast<int>(std::lround(b.x1));
      const int y0 = static_cast<int>(std::lround(b.y0)), y1 = static_cast<int>(std::lround(b.y1));
      glScissor(x0, height_ - y1, std::max(0, x1 - x0), std::max(0, y1 - y0));
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
    glClearDepth(1.0);
    glDisable(GL_SCISSOR_TEST);
  }
  const Mat4f vp = scene.projection * scene.view;
  const Vec3f horizon(0.78f, 0.84f, 0.90f), zenith(0.36f, 0.55f, 0.85f);
  glUseProgram(flat_program_);
  SetMat4(flat_program_, "u_view_projection", vp);
  glUniform3f(glGetUniformLocation(flat_program_, "u_eye"), scene.eye.x(), scene.eye.y(), scene.eye.z());
  glUniform3f(glGetUniformLocation(flat_program_, "u_fog_color"), horizon.x(), horizon.y(), horizon.z());
  glUniform1f(glGetUniformLocation(flat_program_, "u_fog_start_m"), scene.fog_start_m);
  glUniform1f(glGetUniformLocation(flat_program_, "u_fog_end_m"), scene.fog_end_m);
  glBindVertexArray(ground_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, ground_vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(scene.ground.size() * sizeof(ColoredVertex)),
               scene.ground.data(), GL_STREAM_DRAW);
  // The ground layers are coplanar-ish: later layers (markings, trail) win ties.
  glDepthFunc(GL_LEQUAL);
  glUniform1f(glGetUniformLocation(flat_program_, "u_alpha"), 1.0f);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(scene.ground.size()));
  if (!scene.overlay.empty()) {
    // Translucent, over the ground and under the car (drawn before it, with
    // depth writes off so that the car still covers it).
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(scene.overlay.size() * sizeof(ColoredVertex)),
                 scene.overlay.data(), GL_STREAM_DRAW);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    glUniform1f(glGetUniformLocation(flat_program_, "u_alpha"), 0.6f);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(scene.overlay.size()));
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }

  glUseProgram(mesh_program_);
  SetMat4(mesh_program_, "u_view_projection", vp);
  glUniform3f(glGetUniformLocation(mesh_program_, "u_eye"), scene.eye.x(), scene.eye.y(), scene.eye.z());
  DrawModel(car_, scene.body_pose, scene.wheel_pose, Vec3f::Ones(), nullptr);
  DrawTargets(scene);
  // The sky last, at the far plane, where nothing was drawn: depth-tested,
  // so llvmpipe shades only the pixels the ground and car left empty.
  glDepthMask(GL_FALSE);
  glDepthFunc(GL_LEQUAL);
  glUseProgram(sky_program_);
  SetMat4(sky_program_, "u_inverse_view_projection", vp.inverse());
  glUniform3f(glGetUniformLocation(sky_program_, "u_horizon"), horizon.x(), horizon.y(), horizon.z());
  glUniform3f(glGetUniformLocation(sky_program_, "u_zenith"), zenith.x(), zenith.y(), zenith.z());
  glBindVertexArray(sky_vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDepthMask(GL_TRUE);
  glBindVertexArray(0);
  if (msaa_fbo_) {  // resolve: the samples' mean into the plain FBO
    glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    BindFramebuffer();
  }
}

void Renderer::DrawModel(const GpuModel& m, const Mat4f& body, const std::array<Mat4f, 4>& wheel_pose,
                         const Vec3f& normal_scale, const Vec3f* paint) {
  glUniform3f(glGetUniformLocation(mesh_program_, "u_normal_scale"), normal_scale.x(), normal_scale.y(),
              normal_scale.z());
  for (const GpuPart& g : m.parts) {
    // Each material's highlight (Ks, Ns); lamps are lit by themselves.
    glUniform1f(glGetUniformLocation(mesh_program_, "u_shininess"), g.shininess);
    glUniform1f(glGetUniformLocation(mesh_program_, "u_specular"), g.specular);
    glUniform1f(glGetUniformLocation(mesh_program_, "u_emissive"), g.emissive ? 1.0f : 0.0f);
    SetMat4(mesh_program_, "u_model", g.wheel >= 0 ? wheel_pose[g.wheel] : body);
    const Vec3f c = g.paint && paint ? *paint : g.color;
    glUniform3f(glGetUniformLocation(mesh_program_, "u_color"), c.x(), c.y(), c.z());
    glBindVertexArray(g.vao);
    glDrawArrays(GL_TRIANGLES, 0, g.count);
  }
}

void Renderer::DrawTargets(const Scene& scene) {
  // The target car's paint: teal, apart from the car's red at a glance.
  const Vec3f kTargetPaint(0.10f, 0.55f, 0.62f);
  for (const TargetDraw& t : scene.targets) {
    const GpuModel& m = t.motorcycle ? motorcycle_ : car_;
    if (m.parts.empty()) continue;
    // The mesh fitted to the outline: centred on it, scaled to its length
    // and width (the height with the length), turned to its heading.
    const Vec3f size = m.hi - m.lo, centre = 0.5f * (m.hi + m.lo);
    const Vec3f k(t.length_m / size.x(), t.width_m / size.y(), t.length_m / size.x());
    Mat4f fit = Mat4f::Identity();
    fit(0, 0) = k.x(), fit(1, 1) = k.y(), fit(2, 2) = k.z();
    fit(0, 3) = -k.x() * centre.x(), fit(1, 3) = -k.y() * centre.y(), fit(2, 3) = -k.z() * m.lo.z();
    Mat4f place = Mat4f::Identity();
    const float c = std::cos(t.heading_rad), s = std::sin(t.heading_rad);
    place(0, 0) = c, place(0, 1) = -s, place(1, 0) = s, place(1, 1) = c;
    place(0, 3) = t.x_m, place(1, 3) = t.y_m;
    const Mat4f body = place * fit;
    // A car target's wheels roll about their hubs.
    std::array<Mat4f, 4> wheels;
    for (int i = 0; i < 4; ++i) {
      Mat4f hub = Mat4f::Identity(), roll = Mat4f::Identity();
      hub.block<3, 1>(0, 3) = m.hubs[i];
      const float cr = std::cos(t.wheel_angle_rad), sr = std::sin(t.wheel_angle_rad);
      roll(0, 0) = cr, roll(0, 2) = sr, roll(2, 0) = -sr, roll(2, 2) = cr;
      wheels[i] = body * hub * roll;
    }
    const Vec3f normal_scale(1 / (k.x() * k.x()), 1 / (k.y() * k.y()), 1 / (k.z() * k.z()));
    DrawModel(m, body, wheels, normal_scale, t.motorcycle ? nullptr : &kTargetPaint);
  }
}

Image Renderer::ReadPixels() const {
  Image img;
  img.width = width_;
  img.height = height_;
  img.rgba.resize(static_cast<size_t>(width_) * height_ * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  FlipRows(img);
  return img;
}

}  // namespace lksim
