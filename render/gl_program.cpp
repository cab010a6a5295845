#include "render/gl_program.h"

#include <stdexcept>

#include "io/text_source.h"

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

}  // namespace

GLuint LinkProgram(const std::string& vertex_stem, const std::string& fragment_stem) {
  const std::string vs = ReadSource("shaders/" + vertex_stem + ".vert.glsl").text;
  const std::string fs = ReadSource("shaders/" + fragment_stem + ".frag.glsl").text;
  const GLuint p = glCreateProgram();
  const GLuint v = Compile(GL_VERTEX_SHADER, vs, vertex_stem + ".vert");
  const GLuint f = Compile(GL_FRAGMENT_SHADER, fs, fragment_stem + ".frag");
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("shader program " + vertex_stem + "/" + fragment_stem + " does not link");
  return p;
}

}  // namespace lksim
