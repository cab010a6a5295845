#include "render/ground_detail.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace lksim {
namespace {

// Value noise: a hash per lattice point, blended with a smoothstep.
float ValueNoise(float x, float y, float cell_m) {
  const float gx = x / cell_m, gy = y / cell_m;
  const float fx = std::floor(gx), fy = std::floor(gy);
  const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
  const float u = gx - fx, v = gy - fy;
  const float su = u * u * (3 - 2 * u), sv = v * v * (3 - 2 * v);
  const float a = Hash01(ix, iy), b = Hash01(ix + 1, iy), c = Hash01(ix, iy + 1), d = Hash01(ix + 1, iy + 1);
  return 2 * ((a + (b - a) * su) + ((c + (d - c) * su) - (a + (b - a) * su)) * sv) - 1;
}

// The grass's dry tint, where a broad noise says the ground is drier.
constexpr float kDryGrass[3] = {0.50f, 0.52f, 0.30f};

void Push(std::vector<ColoredVertex>& out, const Eigen::Vector2f& p, float z, const float rgb[3], float k) {
  out.push_back({p.x(), p.y(), z, rgb[0] * k, rgb[1] * k, rgb[2] * k});
}

// A face of a solid, shaded by its normal against the scene's sun (the
// mesh shader's), since the flat shader does no lighting.
void Face(std::vector<ColoredVertex>& out, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
          const Eigen::Vector3f& c, const float rgb[3]) {
  Eigen::Vector3f n = (b - a).cross(c - a);
  if (n.norm() < 1e-9f) return;
  n.normalize();
  if (n.z() < 0) n = -n;
  const Eigen::Vector3f sun = Eigen::Vector3f(0.4f, 0.3f, 0.85f).normalized();
  const float k = 0.55f + 0.5f * std::max(0.0f, n.dot(sun));
  for (const Eigen::Vector3f& p : {a, b, c}) out.push_back({p.x(), p.y(), p.z(), rgb[0] * k, rgb[1] * k, rgb[2] * k});
}

// A ring of `sides` faces from a circle of radius r0 at z0 up to r1 at z1
// (r1 = 0: a cone).
void Frustum(std::vector<ColoredVertex>& out, float x, float y, float z0, float r0, float z1, float r1, int sides,
             float phase, const float rgb[3]) {
  for (int i = 0; i < sides; ++i) {
    const float a0 = phase + 6.2831853f * static_cast<float>(i) / static_cast<float>(sides);
    const float a1 = phase + 6.2831853f * static_cast<float>(i + 1) / static_cast<float>(sides);
    const Eigen::Vector3f p0(x + r0 * std::cos(a0), y + r0 * std::sin(a0), z0);
    const Eigen::Vector3f p1(x + r0 * std::cos(a1), y + r0 * std::sin(a1), z0);
    const Eigen::Vector3f q0(x + r1 * std::cos(a0), y + r1 * std::sin(a0), z1);
    const Eigen::Vector3f q1(x + r1 * std::cos(a1), y + r1 * std::sin(a1), z1);
    Face(out, p0, p1, q1, rgb);
    if (r1 > 0) Face(out, p0, q1, q0, rgb);
  }
}

}  // namespace

float Hash01(int a, int b) {
  std::uint32_t h = static_cast<std::uint32_t>(a) * 0x8da6b343u ^ static_cast<std::uint32_t>(b) * 0xd8163841u;
  h ^= h >> 13;
  h *= 0x9E3779B1u;
  h ^= h >> 16;
  h *= 0x85EBCA6Bu;
  h ^= h >> 13;
  return static_cast<float>(h >> 8) * (1.0f / 16777216.0f);
}

float AsphaltNoise(float x, float y) {
  return 0.5f * ValueNoise(x, y, 2.5f) + 0.5f * ValueNoise(x - 7.7f, y + 3.1f, 0.7f);
}

float GroundNoise(float x, float y) {
  return 0.65f * ValueNoise(x, y, 3.5f) + 0.35f * ValueNoise(x + 17.3f, y - 9.1f, 1.2f);
}

void AddMottledQuad(std::vector<ColoredVertex>& out, const GroundQuad& q, float z, const float rgb[3],
                    float amplitude, float piece_m) {
  const Eigen::Vector2f p[4] = {{static_cast<float>(q.x[0]), static_cast<float>(q.y[0])},
                                {static_cast<float>(q.x[1]), static_cast<float>(q.y[1])},
                                {static_cast<float>(q.x[2]), static_cast<float>(q.y[2])},
                                {static_cast<float>(q.x[3]), static_cast<float>(q.y[3])}};
  const float width = (p[0] - p[1]).norm(), length = (p[2] - p[0]).norm();
  const int n = std::clamp(static_cast<int>(std::lround(width / piece_m)), 1, 16);
  const int m = std::clamp(static_cast<int>(std::lround(length / (2 * piece_m))), 1, 8);
  auto at = [&](int i, int j) {
    const float a = static_cast<float>(i) / static_cast<float>(n), b = static_cast<float>(j) / static_cast<float>(m);
    return Eigen::Vector2f((1 - b) * (p[0] + a * (p[1] - p[0])) + b * (p[2] + a * (p[3] - p[2])));
  };
  // Patched asphalt: a quad whose midpoint's 4.5 m cell hashes low is
  // resurfaced (darker) or worn (lighter), whole and with hard edges.
  const Eigen::Vector2f mid = 0.25f * (p[0] + p[1] + p[2] + p[3]);
  const float h = Hash01(static_cast<int>(std::floor(mid.x() / 4.5f)), static_cast<int>(std::floor(mid.y() / 4.5f)) + 9173);
  const float patch = h < 0.06f ? 0.84f : h < 0.1f ? 1.06f : 1.0f;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2f v[4] = {at(i, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1)};
      for (int k : {0, 1, 2, 2, 1, 3}) Push(out, v[k], z, rgb, patch * (1 + amplitude * AsphaltNoise(v[k].x(), v[k].y())));
    }
}

void AddGrassField(std::vector<ColoredVertex>& out, const GrassPatch& g, float z, const float rgb[3]) {
  const float c = std::cos(g.heading_rad), s = std::sin(g.heading_rad);
  // The rectangle's world-aligned bounding box, on the grid.
  float lo_x = 1e30f, hi_x = -1e30f, lo_y = 1e30f, hi_y = -1e30f;
  for (float a : {-g.behind_m, g.ahead_m})
    for (float b : {-g.side_m, g.side_m}) {
      const float x = g.x_m + c * a - s * b, y = g.y_m + s * a + c * b;
      lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x), lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
    }
  const int i0 = static_cast<int>(std::floor(lo_x / g.cell_m)), i1 = static_cast<int>(std::ceil(hi_x / g.cell_m));
  const int j0 = static_cast<int>(std::floor(lo_y / g.cell_m)), j1 = static_cast<int>(std::ceil(hi_y / g.cell_m));
  const int nx = i1 - i0 + 1, ny = j1 - j0 + 1;
  // Each lattice point's colour once (every point is shared by up to 6 triangles).
  std::vector<float> colour(static_cast<size_t>(nx) * static_cast<size_t>(ny) * 3);
  std::vector<char> inside(static_cast<size_t>(nx) * static_cast<size_t>(ny));
  const float fade_m = 12.0f;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const float x = static_cast<float>(i0 + i) * g.cell_m, y = static_cast<float>(j0 + j) * g.cell_m;
      const float dx = x - g.x_m, dy = y - g.y_m;
      const float a = c * dx + s * dy, b = -s * dx + c * dy;  // in the patch's frame
      const float side = g.spread > 0 ? std::min(g.side_m, g.side_at_behind_m + g.spread * (a + g.behind_m)) : g.side_m;
      const float edge = std::min({a + g.behind_m, g.ahead_m - a, side - std::fabs(b)});
      const size_t k = static_cast<size_t>(j) * static_cast<size_t>(nx) + static_cast<size_t>(i);
      inside[k] = edge > -g.cell_m;
      const float w = std::clamp(edge / fade_m, 0.0f, 1.0f);
      const float light = 1 + 0.26f * w * GroundNoise(x, y);
      const float dry = 0.4f * w * std::max(0.0f, ValueNoise(x - 31.0f, y + 47.0f, 9.0f));
      for (int ch = 0; ch < 3; ++ch) colour[3 * k + ch] = light * (rgb[ch] + dry * (kDryGrass[ch] - rgb[ch]));
    }
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const size_t k[4] = {static_cast<size_t>(j) * nx + i, static_cast<size_t>(j) * nx + i + 1,
                           static_cast<size_t>(j + 1) * nx + i, static_cast<size_t>(j + 1) * nx + i + 1};
      if (!(inside[k[0]] && inside[k[1]] && inside[k[2]] && inside[k[3]])) continue;
      for (int t : {0, 1, 2, 2, 1, 3}) {
        const int di = t & 1, dj = t >> 1;
        out.push_back({static_cast<float>(i0 + i + di) * g.cell_m, static_cast<float>(j0 + j + dj) * g.cell_m, z,
                       colour[3 * k[t]], colour[3 * k[t] + 1], colour[3 * k[t] + 2]});
      }
    }
}

void AddTree(std::vector<ColoredVertex>& out, float x, float y, float h, float hue) {
  const float trunk[3] = {0.36f, 0.27f, 0.18f};
  const float leaves[3] = {0.16f + 0.08f * hue, 0.36f + 0.06f * hue, 0.13f};
  const float darker[3] = {leaves[0] * 0.85f, leaves[1] * 0.85f, leaves[2] * 0.85f};
  Frustum(out, x, y, 0.0f, 0.07f * h, 0.45f * h, 0.05f * h, 4, 0.3f, trunk);
  Frustum(out, x, y, 0.28f * h, 0.22f * h, 0.55f * h, 0.33f * h, 6, 0.0f, darker);
  Frustum(out, x, y, 0.55f * h, 0.33f * h, 0.80f * h, 0.26f * h, 6, 0.45f, leaves);
  Frustum(out, x, y, 0.80f * h, 0.26f * h, 1.0f * h, 0.0f, 6, 0.9f, leaves);
}

void AddBush(std::vector<ColoredVertex>& out, float x, float y, float r) {
  const float leaves[3] = {0.22f, 0.40f, 0.16f};
  Frustum(out, x, y, 0.0f, 0.8f * r, 0.45f * r, r, 6, 0.2f, leaves);
  Frustum(out, x, y, 0.45f * r, r, 0.9f * r, 0.0f, 6, 0.7f, leaves);
}

}  // namespace lksim
