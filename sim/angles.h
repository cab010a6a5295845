#pragma once
// One definition of pi and the degree conversions, for every file that needs
// them (they were written out in ten places).
namespace lksim {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kRadToDeg = 180.0 / kPi;

}  // namespace lksim
