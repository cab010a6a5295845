#include "warnings.h"

#include <iostream>
#include <mutex>
#include <set>

namespace lksim {

void WarnOnce(const Scenario& sc) {
  static std::mutex mu;
  static std::set<std::string> seen;
  const std::lock_guard<std::mutex> lock(mu);
  for (const std::string& w : sc.warnings)
    if (seen.insert(w).second) std::cerr << "lksim: warning: " << w << "\n";
}

}  // namespace lksim
