#include "run/phaseless_filter.h"

#include <algorithm>
#include <cmath>

#include "angles.h"

namespace lksim {
namespace {


struct Biquad {
  double b0, b1, b2, a1, a2;
};

// The Butterworth's second-order sections: pole pair k has damping
// sin(pi (2k - 1) / (2N)); each through the bilinear transform with the
// cut-off prewarped (K = tan(pi fc dt)).
std::vector<Biquad> Sections(double dt, double fc, int order) {
  std::vector<Biquad> out;
  const double k = std::tan(kPi * fc * dt);
  for (int i = 1; i <= order / 2; ++i) {
    const double zeta = std::sin(kPi * (2 * i - 1) / (2.0 * order));
    const double norm = 1 + 2 * zeta * k + k * k;
    const double b0 = k * k / norm;
    out.push_back({b0, 2 * b0, b0, 2 * (k * k - 1) / norm, (1 - 2 * zeta * k + k * k) / norm});
  }
  return out;
}

// One pass of the cascade, each section starting at rest at the first sample.
void Pass(const std::vector<Biquad>& sections, std::vector<double>& x) {
  for (const Biquad& q : sections) {
    double x1 = x.front(), x2 = x.front(), y1 = x.front(), y2 = x.front();
    for (double& v : x) {
      const double y = q.b0 * v + q.b1 * x1 + q.b2 * x2 - q.a1 * y1 - q.a2 * y2;
      x2 = x1, x1 = v, y2 = y1, y1 = y;
      v = y;
    }
  }
}

}  // namespace

std::vector<double> PhaselessButterworth(const std::vector<double>& x, double dt, double fc, int order) {
  const int n = static_cast<int>(x.size());
  if (n < 2) return x;
  const std::vector<Biquad> sections = Sections(dt, fc, order);
  const int pad = std::min(n - 1, 3 * (2 * order + 1));
  std::vector<double> y;
  y.reserve(n + 2 * pad);
  for (int i = pad; i >= 1; --i) y.push_back(2 * x[0] - x[i]);
  y.insert(y.end(), x.begin(), x.end());
  for (int i = 1; i <= pad; ++i) y.push_back(2 * x[n - 1] - x[n - 1 - i]);
  Pass(sections, y);
  std::reverse(y.begin(), y.end());
  Pass(sections, y);
  std::reverse(y.begin(), y.end());
  return std::vector<double>(y.begin() + pad, y.begin() + pad + n);
}

}  // namespace lksim
