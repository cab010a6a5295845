#include "gfx_loader.h"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>
#include <stdexcept>

namespace lksim {
namespace {

// The folder of the object this function is linked into.
std::filesystem::path OwnFolder() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&OwnFolder), &info) == 0 || !info.dli_fname) return {};
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::canonical(info.dli_fname, ec);
  return ec ? std::filesystem::path(info.dli_fname).parent_path() : self.parent_path();
}

const GfxApi* Load() {
  std::vector<std::string> tried;
  if (const char* env = std::getenv("LKSIM_GFX_MODULE"); env && *env) tried.push_back(env);
  const std::filesystem::path here = OwnFolder();
  tried.push_back((here / "lksim_gfx.so").string());
  tried.push_back((here / ".." / "lib" / "lksim" / "lksim_gfx.so").string());
#ifdef LKSIM_GFX_INSTALL_DIR
  tried.push_back(std::string(LKSIM_GFX_INSTALL_DIR) + "/lksim_gfx.so");  // installed (the Python module's way to it)
#endif
  std::string why;
  for (const std::string& path : tried) {
    if (!std::filesystem::exists(path)) continue;
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      why = dlerror();
      continue;
    }
    auto entry = reinterpret_cast<const GfxApi* (*)()>(dlsym(handle, "lksim_gfx_api"));
    if (!entry) throw std::runtime_error(path + " has no lksim_gfx_api: not lksim's render module");
    const GfxApi* api = entry();
    if (api->version != kGfxApiVersion)
      throw std::runtime_error(path + " is from another build of lksim (render API " + std::to_string(api->version) +
                               ", this one " + std::to_string(kGfxApiVersion) + ")");
    return api;
  }
  std::string list;
  for (const std::string& p : tried) list.append(list.empty() ? "" : ", ").append(p);
  throw std::runtime_error("rendering needs lksim's render module lksim_gfx.so, not loadable from " + list +
                           (why.empty() ? "" : " (" + why + ")"));
}

}  // namespace

const GfxApi& Gfx() {
  static std::once_flag once;
  static const GfxApi* api = nullptr;
  std::call_once(once, [] { api = Load(); });
  return *api;
}

}  // namespace lksim
