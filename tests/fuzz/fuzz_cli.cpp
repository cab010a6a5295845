// Fuzzes the command-line parser: NUL-separated arguments.
#include "cli_args.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<std::string> args;
  std::string cur;
  for (size_t i = 0; i < size; ++i) {
    if (data[i] == 0) {
      args.push_back(cur);
      cur.clear();
    } else {
      cur += static_cast<char>(data[i]);
    }
  }
  args.push_back(cur);
  try {
    const lksim::CliArgs a(args, {"--set", "--csv", "--fz", "--steps"}, {"--help", "--quiet"});
    (void)a.Values("--set");
    (void)a.Number("--fz", 0);
    (void)a.Integer("--steps", 0);
  } catch (const lksim::UsageError&) {
  }
  return 0;
}
