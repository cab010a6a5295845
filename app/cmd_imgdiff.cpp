// `lksim imgdiff`: the golden tests' image comparison, for users' own CI.
#include <iostream>

#include "atomic_file.h"
#include "cli_args.h"
#include "commands.h"
#include "io/input_error.h"
#include "io/text_source.h"
#include "render/image.h"

namespace lksim {
namespace {

const char* kHelp = R"(usage: lksim imgdiff A.png B.png [--max-diff N] [--mean-diff X] [--diff-out FILE]

Compares two PNG images of the same size, channel by channel. Prints
max_diff (0..255), mean_diff and differing_pixels; exits 0 when max_diff <= N
(default 0) and mean_diff <= X (default 0), 1 when outside them, 2 on bad
input (a missing or unreadable file, different sizes). --diff-out writes a
picture of A in grey with the differing pixels in red.
)";

Image Load(const std::string& path) {
  const SourceText src = ReadSource(path);
  Image img;
  std::string err;
  if (!DecodePng(src.text, &img, &err)) throw InputError(path, 0, "", "not a readable PNG (" + err + ")");
  return img;
}

}  // namespace

int CmdImgdiff(const Args& args) {
  const CliArgs a(args, {"--max-diff", "--mean-diff", "--diff-out"}, {"--help"});
  if (a.Has("--help")) {
    std::cout << kHelp;
    return 0;
  }
  if (a.positionals().size() != 2) throw UsageError{"expected two PNG files (see --help)"};
  const Image x = Load(a.positionals()[0]), y = Load(a.positionals()[1]);
  if (x.width != y.width || x.height != y.height)
    throw InputError(a.positionals()[1], 0, "",
                     "size " + std::to_string(y.width) + "x" + std::to_string(y.height) + " differs from " +
                         std::to_string(x.width) + "x" + std::to_string(x.height));
  const long max_allowed = a.Integer("--max-diff", 0);
  const double mean_allowed = a.Number("--mean-diff", 0);
  const ImageDiff d = CompareImages(x, y);
  std::cout << "max_diff " << d.max_diff << " mean_diff " << d.mean_diff << " differing_pixels " << d.differing_pixels
            << "\n";
  if (const auto out = a.Value("--diff-out")) WriteFileAtomically(*out, EncodePng(d.visual));
  return d.max_diff <= max_allowed && d.mean_diff <= mean_allowed ? 0 : 1;
}

}  // namespace lksim
