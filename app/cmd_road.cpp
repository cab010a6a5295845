// lksim road: an OpenDRIVE file as a map (PNG) and as a listing (JSON).
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "atomic_file.h"
#include "cli_args.h"
#include "commands.h"
#include "io/opendrive_reader.h"
#include "gfx_loader.h"

namespace lksim {
namespace {

const char* kHelp = R"(usage: lksim road FILE.xodr [--png FILE] [--size WxH] [--json]

Reads an OpenDRIVE file as a scenario's road.file would (docs/opendrive.md)
and shows what lksim makes of it.

  --png FILE   a top-down map: every road, lanes coloured by type, marks,
               road ids and arrows along each road's s (default 1200x900)
  --size WxH   the map's size, 320x240..8192x8192
  --json       list roads, lengths, links, geometry and lanes with their
               widths on standard output

With neither option, a one-line count. A file lksim cannot read gives
`FILE:LINE: element: what is wrong` and exit code 2.
)";

nlohmann::json LinkJson(const RoadLink& l) {
  if (!l.present) return nullptr;
  return {{"element_type", l.element_type}, {"element_id", l.element_id},
          {"contact_point", l.at_end ? "end" : "start"}};
}

const char* GeometryName(PlanGeometry::Kind k) {
  switch (k) {
    case PlanGeometry::Kind::kLine: return "line";
    case PlanGeometry::Kind::kArc: return "arc";
    case PlanGeometry::Kind::kSpiral: return "spiral";
    case PlanGeometry::Kind::kPoly3: return "poly3";
    case PlanGeometry::Kind::kParamPoly3: return "paramPoly3";
  }
  return "?";
}

// A lane's width at its section's start, and its least and greatest along
// the section (sampled every 0.5 m).
nlohmann::json LaneJson(const Lane& l, double length_m) {
  double lo = 1e300, hi = -1e300;
  for (double ds = 0; ds <= length_m + 1e-9; ds += std::max(0.5, length_m / 2000)) {
    const double w = l.width.Value(ds);
    lo = std::min(lo, w), hi = std::max(hi, w);
  }
  nlohmann::json marks = nlohmann::json::array();
  for (const RoadMark& m : l.marks) marks.push_back({{"s_offset_m", m.s_offset_m}, {"type", MarkTypeName(m.type)}});
  return {{"id", l.id}, {"type", l.type_name}, {"width_start_m", l.width.Value(0)}, {"width_min_m", lo},
          {"width_max_m", hi}, {"marks", marks}};
}

nlohmann::json NetworkJson(const RoadNetwork& net) {
  nlohmann::json roads = nlohmann::json::array();
  for (const NetworkRoad& r : net.roads) {
    nlohmann::json geo = nlohmann::json::array();
    for (const PlanGeometry& g : r.geometry)
      geo.push_back({{"s_m", g.s_m}, {"type", GeometryName(g.kind)}, {"length_m", g.length_m}});
    nlohmann::json sections = nlohmann::json::array();
    for (const LaneSection& ls : r.sections) {
      nlohmann::json lanes = nlohmann::json::array();
      const double len = ls.end_m - ls.s_m;
      for (auto it = ls.left.rbegin(); it != ls.left.rend(); ++it) lanes.push_back(LaneJson(*it, len));
      for (const Lane& l : ls.right) lanes.push_back(LaneJson(l, len));
      sections.push_back({{"s_m", ls.s_m}, {"length_m", len}, {"lanes", lanes}});
    }
    roads.push_back({{"id", r.id}, {"name", r.name}, {"length_m", r.length_m}, {"junction", r.junction},
                     {"predecessor", LinkJson(r.predecessor)}, {"successor", LinkJson(r.successor)},
                     {"geometry", geo}, {"lane_sections", sections}});
  }
  return {{"file", net.file}, {"roads", roads}, {"ignored", net.ignored}};
}

}  // namespace

int CmdRoad(const Args& args) {
  const CliArgs a(args, {"--png", "--size"}, {"--help", "--json"});
  if (a.Has("--help")) {
    std::cout << kHelp;
    return 0;
  }
  if (a.positionals().size() != 1) throw UsageError{"expected one OpenDRIVE file (lksim road FILE.xodr)"};
  int w = 1200, h = 900;
  a.Size("--size", 1200, 900, 320, 240, &w, &h);
  const std::shared_ptr<const RoadNetwork> net = LoadOpenDrive(a.positionals()[0]);
  if (const std::string warning = IgnoredWarning(*net); !warning.empty()) std::cerr << "lksim: warning: " << warning << "\n";
  if (a.Has("--json")) std::cout << NetworkJson(*net).dump(2) << "\n";
  if (const auto png = a.Value("--png")) {
    Gfx().road_map_png(*net, w, h, net->file, *png);
  }
  if (!a.Has("--json")) {
    double total = 0;
    for (const NetworkRoad& r : net->roads) total += r.length_m;
    std::cout << "lksim: road: " << net->file << ": " << net->roads.size() << " road(s), " << total << " m"
              << (a.Value("--png") ? " -> " + *a.Value("--png") : "") << "\n";
  }
  return 0;
}

}  // namespace lksim
