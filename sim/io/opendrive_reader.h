#pragma once
// Reading OpenDRIVE (.xodr) road files, the subset in docs/opendrive.md:
// roads with their links, plan view (line, arc, spiral, poly3, paramPoly3),
// lane offset, lane sections, lanes with cubic widths, road marks.
//
// Anything wrong throws InputError as "FILE:LINE: element: what is wrong".
// Elements that are read past (elevation, objects, signals, junction
// geometry, ...) are listed in RoadNetwork::ignored, for one warning.

#include <memory>
#include <string>

#include "road/network.h"

namespace lksim {

// Parses the text of an OpenDRIVE file; `name` is how messages name it.
std::shared_ptr<const RoadNetwork> ParseOpenDrive(const std::string& text, const std::string& name);

// The one warning for what a file uses that lksim reads past
// ("FILE: reads past objects, signals (see docs/opendrive.md)"); empty if nothing.
std::string IgnoredWarning(const RoadNetwork& net);

// Reads and parses `path` (a file on disk, or a shipped asset).
std::shared_ptr<const RoadNetwork> LoadOpenDrive(const std::string& path);

}  // namespace lksim
