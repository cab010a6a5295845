#pragma once
// The renderer's own files: the shaders and the car model, compiled into the
// render module (cmake/EmbedAssets.cmake), so it reads nothing through the
// simulation's loaders. A model may also be a file on disk (a user's, the
// fuzzer's input).
#include <cstddef>
#include <optional>
#include <string>

namespace lksim {

struct RenderFile {
  const char* path;  // relative to the source root: "shaders/mesh.vert.glsl"; null ends the table
  const char* data;
  std::size_t size;
};
const RenderFile* RenderFiles();

// A built-in file's bytes ("shaders/mesh.vert.glsl",
// "assets/models/compact_car.obj"), or none.
std::optional<std::string> BuiltInRenderFile(const std::string& path);
// A model's file: on disk when `path` is a file there, else built in; none
// when neither has it.
std::optional<std::string> ReadModelFile(const std::string& path);

}  // namespace lksim
