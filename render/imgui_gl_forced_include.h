#pragma once
// Forced into imgui_impl_opengl3.cpp (IMGUI_IMPL_OPENGL_LOADER_CUSTOM), so that
// its GL calls resolve against whichever single GL library the binary links
// (OSMesa offscreen, libGL in the window) instead of its own loader, which
// opens libGL.so.1 itself and fails under OSMesa (docs/rendering.md).
#include "render/gl.h"
