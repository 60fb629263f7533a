#include "cli/perturb_command.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "cli/args.hpp"
#include "cli/perturbation.hpp"
#include "cli/perturbed_sequence.hpp"
#include "core/prng.hpp"
#include "io/partial_output.hpp"

namespace uno::cli {
namespace {

const std::vector<OptionSpec> kPerturbOptions = {
    {"--every", true},   {"--blur", true},   {"--noise", true}, {"--gain", true},   {"--black", true},
    {"--uniform", true}, {"--static", true}, {"--seed", true},  {"--force", false},
};

// Near-uniform frames: what is left of a scene behind a hand or in fog.
constexpr int kUniformBlurPxAt640 = 21;
constexpr int kUniformContrastPercent = 20;

// --every N keeps one frame in N; more than this leaves no sequence.
constexpr long long kMaxEvery = 1000;
// Frame numbers are ints (FrameRange::contains); FROM + COUNT stays exact.
constexpr long long kMaxFrameNumber = std::numeric_limits<int>::max();

struct FrameRange {
  long long from = 0;
  long long count = 0;
  bool contains(int k) const { return k >= from && k < from + count; }
};

struct Schedule {
  int every = 1;
  double blur_sigma_px = 0.0;
  long long blur_period = 0;
  double noise_sigma_grey = 0.0;
  int gain_permille = 1000;
  FrameRange gain, black, uniform, static_noise;
  std::uint64_t seed = 1;
};

// "A:B:C" into its parts.
std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts(1);
  for (char c : text) {
    if (c == ':') {
      parts.emplace_back();
    } else {
      parts.back() += c;
    }
  }
  return parts;
}

Result<FrameRange> parse_range(const std::string& option, const std::vector<std::string>& parts, std::size_t first) {
  if (parts.size() != first + 2) return usage_error("option '" + option + "' expects ...FROM:COUNT");
  auto from = parse_integer(option, parts[first], 0, kMaxFrameNumber);
  if (!from.ok()) return from.error();
  auto count = parse_integer(option, parts[first + 1], 0, kMaxFrameNumber);
  if (!count.ok()) return count.error();
  return FrameRange{*from, *count};
}

Status parse_blur_and_gain(const ParsedArgs& args, Schedule* s) {
  if (auto v = args.get("--blur")) {
    const auto parts = split(*v);
    if (parts.size() != 2) return usage_error("option '--blur' expects SIGMA:PERIOD, got '" + *v + "'");
    auto sigma = parse_positive("--blur", parts[0]);
    if (!sigma.ok()) return sigma.error();
    auto period = parse_integer("--blur", parts[1], 1, kMaxFrameNumber);
    if (!period.ok()) return period.error();
    s->blur_sigma_px = *sigma;
    s->blur_period = *period;
  }
  if (auto v = args.get("--gain")) {
    const auto parts = split(*v);
    auto gain = parse_positive("--gain", parts[0]);
    if (!gain.ok()) return gain.error();
    auto range = parse_range("--gain", parts, 1);
    if (!range.ok()) return range.error();
    s->gain_permille = static_cast<int>(std::lround(std::min(*gain, 100.0) * 1000.0));
    s->gain = *range;
  }
  return ok_status();
}

Status parse_schedule(const ParsedArgs& args, Schedule* s) {
  if (auto v = args.get("--every")) {
    auto every = parse_integer("--every", *v, 1, kMaxEvery);
    if (!every.ok()) return every.error();
    s->every = static_cast<int>(*every);
  }
  if (auto v = args.get("--noise")) {
    auto sigma = parse_positive("--noise", *v);
    if (!sigma.ok()) return sigma.error();
    s->noise_sigma_grey = std::min(*sigma, 255.0);
  }
  if (auto v = args.get("--seed")) {
    auto seed = parse_integer("--seed", *v, 0, kNoUpperBound);
    if (!seed.ok()) return seed.error();
    s->seed = static_cast<std::uint64_t>(*seed);
  }
  for (auto [option, range] : {std::pair{"--black", &s->black}, std::pair{"--uniform", &s->uniform},
                               std::pair{"--static", &s->static_noise}}) {
    if (auto v = args.get(option)) {
      auto parsed = parse_range(option, split(*v), 0);
      if (!parsed.ok()) return parsed.error();
      *range = *parsed;
    }
  }
  return parse_blur_and_gain(args, s);
}

// Frame k's perturbations, in the order a camera would add them: scene
// (uniform), optics (blur), exposure (gain, black), sensor (static, noise).
std::string apply(const Schedule& s, int k, Image& image) {
  std::string what;
  auto note = [&](const char* word) {
    if (!what.empty()) what.push_back('+');
    what.append(word);
  };
  if (s.uniform.contains(k)) {
    perturb::flatten(image, perturb::scaled_to_width(kUniformBlurPxAt640, image.width()), kUniformContrastPercent);
    note("uniform");
  }
  if (s.blur_period > 0 && k % s.blur_period == s.blur_period - 1) {
    perturb::gaussian_blur(image, s.blur_sigma_px);
    note("blur");
  }
  if (s.gain.contains(k)) {
    perturb::apply_gain(image, s.gain_permille);
    note("gain");
  }
  if (s.black.contains(k)) {
    perturb::fill_black(image);
    note("black");
  }
  if (s.static_noise.contains(k)) {
    // Its own stream: the sensor noise of frame k stays what it was without --static.
    perturb::fill_static(image, Prng::mix(~s.seed, static_cast<std::uint64_t>(k)));
    note("static");
  }
  if (s.noise_sigma_grey > 0.0) {
    perturb::add_noise(image, s.noise_sigma_grey, Prng::mix(s.seed, static_cast<std::uint64_t>(k)));
    note("noise");
  }
  return what.empty() ? "none" : what;
}

int fail(std::FILE* err, const Error& error) {
  std::fprintf(err, "uno perturb: %s\n", error.message.c_str());
  return static_cast<int>(error.code);
}

}  // namespace

int perturb_command(int argc, const char* const* argv, std::FILE* out, std::FILE* err) {
  auto args = parse_args(argc, argv, 1, kPerturbOptions);
  if (!args.ok()) return fail(err, args.error());
  if (args->positional.size() != 2) return fail(err, usage_error("expects SOURCE OUT (see uno --help)"));
  Schedule schedule;
  if (auto s = parse_schedule(*args, &schedule); !s.ok()) return fail(err, s.error());
  const std::string out_dir = args->positional[1];
  const bool replace = args->has("--force");
  if (!replace && std::filesystem::exists(out_dir)) {
    return fail(err, usage_error(out_dir + " exists; choose a new folder or pass --force to replace it"));
  }
  auto in = perturb::resolve_source(args->positional[0], out_dir + ".render");
  if (!in.ok()) return fail(err, in.error());
  // Built in OUT.partial and renamed onto OUT when complete: a failed run
  // leaves an existing OUT (--force) as it was (io/partial_output.hpp).
  auto kept = perturb::write_perturbed_sequence(*in, io::partial_path(out_dir), schedule.every, /*replace=*/true,
                                                [&](int k, int, Image& image) { return apply(schedule, k, image); });
  if (*in != args->positional[0]) std::filesystem::remove_all(*in);
  if (!kept.ok()) {
    const int code = fail(err, kept.error());
    std::fprintf(err, "uno perturb: %s\n", io::partial_kept_note(out_dir, "the frames").c_str());
    return code;
  }
  if (Status s = io::publish_partial(out_dir); !s) return fail(err, s.error());
  std::fprintf(out, "%s: %d frame(s) (every %d-th of %s); what each got: %s/perturbations.txt\n", out_dir.c_str(),
               *kept, schedule.every, args->positional[0].c_str(), out_dir.c_str());
  return 0;
}

}  // namespace uno::cli
