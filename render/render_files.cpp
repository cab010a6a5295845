#include "render/render_files.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace lksim {

std::optional<std::string> BuiltInRenderFile(const std::string& path) {
  const std::string norm = std::filesystem::path(path).lexically_normal().generic_string();
  for (const RenderFile* f = RenderFiles(); f->path; ++f)
    if (norm == f->path) return std::string(f->data, f->size);
  return std::nullopt;
}

std::optional<std::string> ReadModelFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    if (in.good() || in.eof()) return bytes.str();
    return std::nullopt;
  }
  return BuiltInRenderFile(path);
}

}  // namespace lksim
