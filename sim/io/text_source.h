#pragma once
// Reading input files: from disk, or from the copies of assets/ embedded in the
// binary. A path that names a shipped asset ("assets/tyres/x.tir", or a bare
// scenario name such as "paper_case1_straight") resolves to the embedded copy
// when no such file exists on disk.

#include <string>
#include <vector>

namespace lksim {

struct SourceText {
  std::string name;  // the path as shown in messages
  std::string text;
  bool embedded = false;
};

// Reads `path`; throws InputError (file, "", reason) when it is missing.
SourceText ReadSource(const std::string& path);

// Resolves `ref`, a path written inside `from` (a file on disk or an embedded
// asset), relative to that file's folder.
std::string ResolveRelative(const SourceText& from, const std::string& ref);

// Names of the embedded scenarios ("assets/scenarios/*.json"), sorted.
std::vector<std::string> EmbeddedScenarioPaths();

}  // namespace lksim
