#include "io/scenario_loader.h"

#include <cmath>
#include <filesystem>

#include "io/input_error.h"
#include "io/json_reader.h"
#include "io/text_source.h"
#include "io/tir_reader.h"
#include "io/vehicle_loader.h"

namespace lksim {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
constexpr double kKmhToMps = 1.0 / 3.6;

bool IsIndex(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

// Applies one "PATH=VALUE" to the document. Intermediate objects are created
// as needed; whether the final key is known is decided by the strict reader.
void ApplyOverride(Json& doc, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set", 0, assignment, "expected PATH=VALUE");
  const std::string path = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  Json value;
  try {
    value = Json::parse(text);
  } catch (const Json::parse_error&) {
    value = text;  // not JSON: a plain string
  } catch (const Json::exception&) {
    throw InputError("--set", 0, path, "number out of range: " + text);
  }
  Json* node = &doc;
  size_t start = 0;
  while (true) {
    const auto dot = path.find('.', start);
    const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty()) throw InputError("--set", 0, path, "empty path component");
    const bool last = dot == std::string::npos;
    if (node->is_array()) {
      if (!IsIndex(part) || std::stoul(part) >= node->size())
        throw InputError("--set", 0, path, "'" + part + "' is not an index of an array of " +
                                              std::to_string(node->size()));
      node = &(*node)[std::stoul(part)];
    } else if (node->is_object()) {
      if (!node->contains(part) && !last) (*node)[part] = Json::object();
      node = &(*node)[part];
    } else {
      throw InputError("--set", 0, path, "'" + part + "' is below a value that is not an object");
    }
    if (last) break;
    start = dot + 1;
  }
  *node = value;
}

Profile ReadSteer(const JsonReader& r) {
  Profile p;
  const std::string type = r.String("type");
  const Range any{};
  if (type == "none") {
    p.kind = Profile::Kind::kZero;
  } else if (type == "step") {
    p.kind = Profile::Kind::kStep;
    p.start_s = r.Number("start_s", 0.0, Range::NonNegative());
    p.amplitude = r.Number("amplitude_deg", Range::Closed(-45, 45)) * kDegToRad;
    p.rise_s = r.Number("rise_s", 0.0, Range::NonNegative());
  } else if (type == "ramp") {
    p.kind = Profile::Kind::kRamp;
    p.start_s = r.Number("start_s", 0.0, Range::NonNegative());
    p.rate_per_s = r.Number("rate_deg_per_s", Range::Closed(-100, 100)) * kDegToRad;
    p.limit = r.Number("max_deg", 0.0, Range::Closed(0, 45)) * kDegToRad;
  } else if (type == "sine") {
    p.kind = Profile::Kind::kSine;
    p.start_s = r.Number("start_s", 0.0, Range::NonNegative());
    p.amplitude = r.Number("amplitude_deg", Range::Closed(-45, 45)) * kDegToRad;
    p.frequency_hz = r.Number("frequency_hz", Range{0, 20, true, false});
    p.cycles = r.Number("cycles", 0.0, Range::NonNegative());
  } else if (type == "table") {
    p.kind = Profile::Kind::kTable;
    p.table = r.Table("points_deg", false);
    for (auto& [t, v] : p.table) {
      if (std::fabs(v) > 45) r.Fail("points_deg", "road-wheel angle beyond +-45 deg");
      v *= kDegToRad;
    }
  } else {
    const std::string near = NearestKey(type, {"none", "step", "ramp", "sine", "table"});
    r.Fail("type", "unknown steer type '" + type + "'" +
                       (near.empty() ? " (use none, step, ramp, sine or table)" : " (did you mean '" + near + "'?)"));
  }
  (void)any;
  r.Finish();
  return p;
}

Scenario ReadScenario(const Json& doc, const SourceText& src) {
  const JsonReader r(doc, src.name, "");
  Scenario sc;
  sc.source = src.name;
  sc.name = r.String("name", std::filesystem::path(src.name).stem().string());
  sc.description = r.String("description", "");
  sc.duration_s = r.Number("duration_s", Range{0, 3600, true, false});
  Params& p = sc.params;
  p.dt_s = r.Number("dt_s", Range{0, 0.02, true, false});
  sc.output_rate_hz = r.Number("output_rate_hz", 100.0, Range{0, 10000, true, false});
  sc.controller_rate_hz = r.Number("controller_rate_hz", 100.0, Range{0, 10000, true, false});
  for (const char* key : {"output_rate_hz", "controller_rate_hz"}) {
    const double rate = std::string(key) == "output_rate_hz" ? sc.output_rate_hz : sc.controller_rate_hz;
    const double ratio = 1.0 / (rate * p.dt_s);
    if (ratio < 1 - 1e-9 || std::fabs(ratio - std::round(ratio)) > 1e-6)
      r.Fail(key, "must divide the integration rate 1/dt_s = " + std::to_string(1.0 / p.dt_s) + " Hz");
  }
  p.control_every_steps = static_cast<int>(std::lround(1.0 / (sc.controller_rate_hz * p.dt_s)));

  const JsonReader veh = r.Object("vehicle");
  const std::string vfile = ResolveRelative(src, veh.String("file"));
  Json patch = veh.Has("params") ? veh.Raw("params") : Json::object();
  if (!patch.is_object()) veh.Fail("params", "expected an object of vehicle-file keys");
  p.vehicle = LoadVehicle(vfile, patch);
  const double speed_kmh = veh.Number("speed_kmh", Range::Closed(0, 250));
  p.speed = DefaultSpeedControl(p.vehicle, speed_kmh * kKmhToMps);
  p.speed.target_ramp_mps2 = veh.Number("speed_ramp_kmh_per_s", 0.0, Range::Closed(-50, 50)) * kKmhToMps;
  p.speed.enabled = veh.Bool("speed_control", true);
  sc.initial_speed_mps = veh.Number("initial_speed_kmh", speed_kmh, Range::Closed(0, 250)) * kKmhToMps;
  veh.Finish();

  const JsonReader road = r.Object("road");
  p.friction = road.Number("friction", Range::Closed(0, 1.5));
  road.Finish();

  if (auto steer = r.OptionalObject("steer")) p.road_wheel_angle_rad = ReadSteer(*steer);
  r.Finish();
  return sc;
}

}  // namespace

std::string DefaultScenarioPath() {
  const auto all = EmbeddedScenarioPaths();
  for (const auto& s : all)
    if (s == "assets/scenarios/paper_case1_straight.json") return s;
  return all.empty() ? "assets/scenarios/paper_case1_straight.json" : all.front();
}

Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  const SourceText src = ReadSource(path);
  Json doc = ParseJsonText(src.text, src.name);
  if (!doc.is_object()) throw InputError(src.name, 0, "<top level>", "expected a JSON object");
  for (const auto& o : overrides) ApplyOverride(doc, o);
  try {
    return ReadScenario(doc, src);
  } catch (const InputError& e) {
    // A bad value that came from --set is reported against --set.
    for (const auto& o : overrides) {
      const std::string key = o.substr(0, o.find('='));
      if (e.file() == src.name && e.key() == key)
        throw InputError("--set", 0, e.key(), std::string(e.what()).substr(e.file().size() + e.key().size() + 4));
    }
    throw;
  }
}

}  // namespace lksim
