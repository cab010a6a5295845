#pragma once
// Shader programs from shaders/ (embedded in the binary, or on disk beside
// it): compiled and linked, or a std::runtime_error naming the shader.
#include <string>

#include "render/gl.h"

namespace lksim {

// shaders/<vertex_stem>.vert.glsl with shaders/<fragment_stem>.frag.glsl.
GLuint LinkProgram(const std::string& vertex_stem, const std::string& fragment_stem);

}  // namespace lksim
