#pragma once
// World-fixed detail on the ground, carried in vertex colours: mottled
// asphalt with repair patches, mottled grass near the camera, trees beside
// plain roads. Vertex colours and not a texture because llvmpipe pays for a
// texture fetch on every fragment (docs/performance.md) while these cost a
// few thousand vertices. Everything is a function of world position, so it
// stays put on the ground and streams past as the car moves; the same scene
// gives the same bytes on every machine.

#include <vector>

#include "render/scene.h"
#include "render/road_drawing.h"

namespace lksim {

// Smooth value noise of the ground plane in [-1, 1]: two octaves, features
// of about 3.5 m and 1.2 m.
float GroundNoise(float x_m, float y_m);
// The asphalt's: features of about 2.5 m and 0.7 m (its grain where it is
// split finely).
float AsphaltNoise(float x_m, float y_m);

// A lane quad as asphalt (or whatever `rgb` is): split into pieces of about
// `piece_m` across and along, each vertex's colour scaled by 1 + amplitude * noise;
// a few quads are drawn darker or lighter whole (patched, worn asphalt).
void AddMottledQuad(std::vector<ColoredVertex>& out, const GroundQuad& q, float z, const float rgb[3],
                    float amplitude, float piece_m);

// Mottled grass on a world-fixed grid of `cell_m` squares over the region
// [-behind, ahead] x [-side(a), side(a)] in the frame at (x, y, heading),
// side(a) = min(side, side_at_behind + spread * (a + behind)): a rectangle,
// or a trapezoid that follows a camera's view out (the chase camera's: the
// cells it cannot see are not drawn). The mottling fades to plain `rgb`
// toward the region's edges, so it meets the plain grass without a seam.
struct GrassPatch {
  float x_m = 0, y_m = 0, heading_rad = 0;
  float behind_m = 12, ahead_m = 60, side_m = 30, cell_m = 3;
  float side_at_behind_m = 30, spread = 0;  // spread 0: a rectangle
};
void AddGrassField(std::vector<ColoredVertex>& out, const GrassPatch& patch, float z, const float rgb[3]);

// A broadleaf tree standing at (x, y): a trunk and a two-tiered crown,
// faces shaded by their direction; `height_m` its total height.
void AddTree(std::vector<ColoredVertex>& out, float x_m, float y_m, float height_m, float hue);

// A bush: a low, wide crown on the ground.
void AddBush(std::vector<ColoredVertex>& out, float x_m, float y_m, float radius_m);

// A deterministic number in [0, 1) for an integer pair (hash).
float Hash01(int a, int b);

}  // namespace lksim
