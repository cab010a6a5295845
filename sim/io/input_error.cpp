#include "io/input_error.h"

namespace lksim {

// Built with append(): GCC 12 warns falsely (-Wrestrict, bug 105329) on
// chains of std::string operator+.
std::string InputError::Format(const std::string& file, int line, const std::string& key,
                               const std::string& what) {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) s.append(":").append(std::to_string(line));
  if (!key.empty()) s.append(": ").append(key);
  s.append(": ").append(what);
  return s;
}

}  // namespace lksim
