// Fuzzes the scenario loader with --set overrides: leading lines "--set
// PATH=VALUE" are overrides, the rest is the scenario JSON. A scenario that
// loads is run for up to 100 steps (a crash or UB in the model, too).
#include <algorithm>
#include <sstream>

#include "fuzz_common.h"
#include "io/input_error.h"
#include "io/scenario_loader.h"
#include "run/runner.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> sets;
  while (text.rfind("--set ", 0) == 0) {
    const auto nl = text.find('\n');
    sets.push_back(text.substr(6, nl == std::string::npos ? std::string::npos : nl - 6));
    text = nl == std::string::npos ? "" : text.substr(nl + 1);
  }
  const std::string path = lksim::fuzz::WriteInput(reinterpret_cast<const uint8_t*>(text.data()), text.size(), ".json");
  try {
    const lksim::Scenario sc = lksim::LoadScenario(path, sets);
    lksim::Params p = sc.params;
    lksim::State s = sc.Start(p);
    for (int k = 0; k < 100; ++k) {
      lksim::Step(p, s);
      if (!lksim::FirstNonFinite(s).empty()) break;
    }
    (void)lksim::Observe(p, s);
  } catch (const lksim::InputError&) {
  }
  return 0;
}
