#include "io/tir_reader.h"

#include <cctype>
#include <cmath>
#include <algorithm>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "io/input_error.h"
#include "io/text_source.h"
#include "tyre/magic_formula.h"

namespace lksim {
namespace {

using Field = double MfParams::*;

const std::map<std::string, Field>& FieldTable() {
  static const std::map<std::string, Field> table = {
#define MF_COEF(name, def) {#name, &MfParams::name},
#include "tyre/mf_coefficients.def"
#undef MF_COEF
  };
  return table;
}

// Sections whose lines must all be `KEY = value`; others (e.g. [SHAPE] tables)
// may hold free-form rows and are skipped line by line.
const std::set<std::string> kStrictSections = {
    "MODEL", "DIMENSION", "OPERATING_CONDITIONS", "VERTICAL", "STRUCTURAL",
    "SCALING_COEFFICIENTS", "LONGITUDINAL_COEFFICIENTS", "LATERAL_COEFFICIENTS",
    "ALIGNING_COEFFICIENTS", "ROLLING_COEFFICIENTS", "VERTICAL_FORCE_RANGE",
    "LONG_SLIP_RANGE", "SLIP_ANGLE_RANGE", "INCLINATION_ANGLE_RANGE"};

// Without these the model has no shape; a file truncated before its
// coefficient sections fails here.
const char* const kRequired[] = {"FNOMIN", "UNLOADED_RADIUS", "PCX1", "PDX1", "PKX1",
                                 "PCY1",   "PDY1",            "PKY1", "PKY2", "QBZ1",
                                 "QCZ1",   "QDZ1"};

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

// Drops a trailing `!` or `$` comment that is not inside a quoted string.
std::string StripComment(const std::string& s) {
  bool quoted = false;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\'') quoted = !quoted;
    if (!quoted && (s[i] == '!' || s[i] == '$')) return s.substr(0, i);
  }
  return s;
}

bool ParseNumber(const std::string& v, double* out) {
  if (v.empty()) return false;
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (end == v.c_str() || Trim(end).size() != 0) return false;
  *out = d;
  return std::isfinite(d);
}

// Where a set of coefficients gives a non-finite force, moment or
// relaxation length: the first point of a probe grid over the file's own
// ranges (loads, slips, slip angles, both directions of travel), or "".
std::string FirstNonFinitePoint(const MfParams& p) {
  const double fz_hi = std::min(p.FZMAX, 3 * p.FNOMIN), fz_lo = std::max(p.FZMIN, 1e-3);
  for (double fz : {fz_lo, 0.25 * p.FNOMIN, p.FNOMIN, fz_hi}) {
    fz = std::clamp(fz, fz_lo, std::max(fz_lo, p.FZMAX));
    const MfRelaxation relax = MfRelaxationLengths(p, fz);
    const double re = MfEffectiveRollingRadius(p, fz);
    if (!std::isfinite(relax.sigma_kappa_m) || !std::isfinite(relax.sigma_alpha_m) || !std::isfinite(re) ||
        !std::isfinite(MfLoadedRadius(p, fz)))
      return "Fz = " + std::to_string(fz) + " N (relaxation length or rolling radius)";
    for (double kappa : {p.KPUMIN, -0.1, 0.0, 0.1, p.KPUMAX})
      for (double alpha : {p.ALPMIN, -0.1, 0.0, 0.1, p.ALPMAX})
        for (double vx : {-10.0, 0.5, 30.0}) {
          MfInput in;
          in.fz_n = fz;
          in.kappa = kappa;
          in.alpha_rad = alpha;
          in.vx_mps = vx;
          const MfOutput f = MfSteadyState(p, in);
          for (double v : {f.fx_n, f.fy_n, f.mz_nm, f.my_nm, f.slip_stiffness_n, f.cornering_stiffness_nprad,
                           f.dfx_dkappa_n})
            if (!std::isfinite(v))
              return "Fz = " + std::to_string(fz) + " N, kappa = " + std::to_string(kappa) +
                     ", alpha = " + std::to_string(alpha) + " rad, vx = " + std::to_string(vx) + " m/s";
        }
  }
  return "";
}

}  // namespace

MfParams ParseTir(const std::string& text, const std::string& file) {
  MfParams p;
  p.source_name = file;
  std::set<std::string> seen;
  std::map<std::string, int> line_of;
  std::string section;
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  bool any_section = false;
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string line = Trim(StripComment(raw));
    if (line.empty()) continue;
    if (line.front() == '[') {
      if (line.back() != ']') throw InputError(file, line_no, "", "unterminated section header");
      section = Trim(line.substr(1, line.size() - 2));
      any_section = true;
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos) {
      if (kStrictSections.count(section))
        throw InputError(file, line_no, "", "expected KEY = value in [" + section + "]");
      continue;
    }
    const std::string key = Trim(line.substr(0, eq));
    const std::string value = Trim(line.substr(eq + 1));
    if (key.empty()) throw InputError(file, line_no, "", "missing key before '='");
    if (key == "TYRESIDE") {
      p.tyre_side = value;
      std::string side;
      for (char c : value)
        if (c != '\'' && c != ' ') side += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      p.right_side = side.rfind("RIGHT", 0) == 0;
      continue;
    }
    if (key == "FITTYP") {
      double d = 0;
      if (!ParseNumber(value, &d)) throw InputError(file, line_no, key, "not a number: '" + value + "'");
      // Compare as a double first: casting an out-of-range double to int is UB.
      const int f = d >= 0 && d <= 100 && d == std::floor(d) ? static_cast<int>(d) : -1;
      if (f != 6 && f != 21 && f != 61 && f != 62)
        throw InputError(file, line_no, key,
                         "unsupported Magic Formula version " + value + " (supported: 6, 21, 61, 62)");
      p.fittyp = f;
      continue;
    }
    const auto it = FieldTable().find(key);
    if (it == FieldTable().end()) continue;  // a key lksim does not use
    double d = 0;
    if (!ParseNumber(value, &d))
      throw InputError(file, line_no, key, "expected a finite number, got '" + value + "'");
    p.*(it->second) = d;
    seen.insert(key);
    line_of[key] = line_no;
  }
  if (!any_section) throw InputError(file, 0, "", "not a .tir property file (no [SECTION] headers)");
  for (const char* k : kRequired) {
    if (!seen.count(k)) throw InputError(file, 0, k, "required coefficient missing (file truncated?)");
  }
  auto require = [&](bool ok, const char* key, const char* why) {
    if (!ok) throw InputError(file, 0, key, why);
  };
  // Dimensions a tyre can have (a truck tyre's nominal load is 50 kN).
  require(p.FNOMIN > 0 && p.FNOMIN <= 1e6, "FNOMIN", "must be in (0, 1e6] N");
  require(p.UNLOADED_RADIUS > 0 && p.UNLOADED_RADIUS <= 5, "UNLOADED_RADIUS", "must be in (0, 5] m");
  require(p.LFZO > 0 && p.LFZO <= 100, "LFZO", "must be in (0, 100]");
  require(p.LONGVL > 0 && p.LONGVL <= 1000, "LONGVL", "must be in (0, 1000] m/s");
  require(p.VERTICAL_STIFFNESS >= 0 && p.VERTICAL_STIFFNESS <= 1e9, "VERTICAL_STIFFNESS", "must be in [0, 1e9] N/m");
  require(p.FZMIN < p.FZMAX, "FZMIN", "must be below FZMAX");
  require(p.KPUMIN < p.KPUMAX, "KPUMIN", "must be below KPUMAX");
  require(p.ALPMIN < p.ALPMAX, "ALPMIN", "must be below ALPMAX");
  require(p.CAMMIN <= p.CAMMAX, "CAMMIN", "must not exceed CAMMAX");
  require(p.PCX1 > 0, "PCX1", "shape factor must be > 0");
  require(p.PCY1 > 0, "PCY1", "shape factor must be > 0");
  require(p.PKY2 != 0, "PKY2", "must not be 0 (divides the load)");
  // Finite coefficients can still overflow the formulas (LMUY = 1e308). Then
  // the key whose default value makes the forces finite again is named,
  // trying the most extreme magnitudes first (several keys may each cure it).
  if (const std::string where = FirstNonFinitePoint(p); !where.empty()) {
    static const MfParams defaults;
    std::vector<std::string> keys(seen.begin(), seen.end());
    auto extremity = [&](const std::string& k) {
      const double v = std::fabs(p.*(FieldTable().at(k)));
      return v == 0 ? 0.0 : std::fabs(std::log10(v));
    };
    std::stable_sort(keys.begin(), keys.end(),
                     [&](const std::string& x, const std::string& y) { return extremity(x) > extremity(y); });
    for (const std::string& key : keys) {
      const Field f = FieldTable().at(key);
      MfParams trial = p;
      trial.*f = defaults.*f;
      if (FirstNonFinitePoint(trial).empty())
        throw InputError(file, line_of[key], key,
                         "value makes the Magic Formula non-finite (at " + where + ")");
    }
    throw InputError(file, 0, "", "the coefficients make the Magic Formula non-finite (at " + where + ")");
  }
  return p;
}

MfParams LoadTir(const std::string& path) {
  const SourceText src = ReadSource(path);
  return ParseTir(src.text, src.name);
}

}  // namespace lksim
