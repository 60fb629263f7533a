// uno-hard-set: one sequence of the hard evaluation set (issue 25, item 5),
// written to a scratch folder in the shared layout: every N-th frame only,
// with the degradations of degrade.hpp (cli/perturbed_sequence.hpp writes
// it, as for `uno perturb`). Nothing is committed; run.sh regenerates the
// whole set, replacing OUT_DIR.
//
//   uno-hard-set SOURCE OUT_DIR [--step N]
//   SOURCE: a folder in the shared layout (../shared/data/*) or synthetic:PROFILE
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cli/perturbed_sequence.hpp"
#include "degrade.hpp"

namespace {

int fail(const std::string& message) {
  std::fprintf(stderr, "uno-hard-set: %s\n", message.c_str());
  return 3;
}

std::string degrade(int k, int kept, uno::Image& image) {
  const auto d = uno::hard_set::degradation_of(k, kept);
  uno::hard_set::apply(d, image);
  return uno::hard_set::to_string(d);
}

}  // namespace

int main(int argc, char** argv) {
  const bool help = argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h");
  if (help || (argc != 3 && !(argc == 5 && std::string(argv[3]) == "--step"))) {
    std::fprintf(
        help ? stdout : stderr,
        "usage: uno-hard-set SOURCE OUT_DIR [--step N]\n"
        "  writes SOURCE's every N-th frame (default 2) with blur, exposure jumps, black frames and a\n"
        "  low-texture stretch into OUT_DIR, replacing it (bench/experiments/2026-12-24-hard-set-baseline.md)\n");
    return help ? 0 : 2;
  }
  const int step = argc == 5 ? std::atoi(argv[4]) : 2;
  if (step < 1) return fail("--step must be >= 1");
  const std::string out = argv[2];
  auto in = uno::perturb::resolve_source(argv[1], out + ".raw");
  if (!in.ok()) return fail(in.error().message);
  auto kept = uno::perturb::write_perturbed_sequence(*in, out, step, /*replace=*/true, degrade);
  if (!kept.ok()) return fail(kept.error().message);
  std::printf("%s: %d frames (every %d-th)\n", out.c_str(), *kept, step);
  return 0;
}
