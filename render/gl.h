#pragma once
// The one place render/ includes OpenGL. Prototypes are declared directly
// (GL_GLEXT_PROTOTYPES): the renderer links no GL library itself; the binary
// links exactly one, OSMesa for offscreen or libGL for the window (never both:
// they export the same symbols, and the mix renders black frames).
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
