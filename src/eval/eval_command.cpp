#include "eval/eval_command.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>

#include "core/seconds_text.hpp"
#include "io/input_guard.hpp"
#include "io/text_lines.hpp"
#include "uno/tools/eval.hpp"
#include "uno/tools/trajectory_io.hpp"

namespace uno {
namespace {

constexpr TimeNs kDefaultMaxDtNs = 20'000'000;  // 0.02 s: TUM's associate.py default
constexpr int kDefaultRpeDeltaFrames = 1;
// Below the shortest KITTI segment no t_err/r_err exists.
constexpr double kShortestKittiSegmentM = 100.0;

constexpr const char* kUsage =
    "usage: uno eval EST GT [--format tum|kitti] [--no-scale] [--rpe-delta N] [--max-dt SECONDS] [--plot FILE.svg]\n"
    "  EST, GT           trajectory files, TUM or KITTI (detected per file unless --format)\n"
    "  --format F        read both files as F\n"
    "  --no-scale        SE(3) alignment (metric estimate) instead of Sim(3)\n"
    "  --rpe-delta N     relative pose error over N frames (default 1)\n"
    "  --max-dt SECONDS  TUM association tolerance (default 0.02)\n"
    "  --plot FILE.svg   write a top-view plot of the aligned estimate\n";

struct EvalOptions {
  std::string est_path;
  std::string gt_path;
  std::optional<TrajectoryFormat> format;
  bool with_scale = true;
  int rpe_delta_frames = kDefaultRpeDeltaFrames;
  TimeNs max_dt_ns = kDefaultMaxDtNs;
  std::string plot_path;
  bool help = false;
};

const char* format_name(TrajectoryFormat format) { return format == TrajectoryFormat::kTum ? "tum" : "kitti"; }

Result<int> parse_frames(std::string_view text) {
  int value = 0;
  if (!io::parse_int(text, &value) || value < 1) {
    return usage_error("--rpe-delta needs a whole number of frames >= 1, got '" + std::string(text) + "'");
  }
  return value;
}

Result<TimeNs> parse_max_dt(std::string_view text) {
  const std::optional<TimeNs> dt_ns = parse_seconds_text(text);
  if (!dt_ns || *dt_ns < 0) return usage_error("--max-dt needs seconds >= 0, got '" + std::string(text) + "'");
  return *dt_ns;
}

// Applies one option that takes a value.
Status apply_option(EvalOptions& options, std::string_view name, std::string_view value) {
  if (name == "--format") {
    Result<TrajectoryFormat> format = parse_trajectory_format(std::string(value));
    if (!format.ok()) return format.error();
    options.format = *format;
  } else if (name == "--rpe-delta") {
    Result<int> delta = parse_frames(value);
    if (!delta.ok()) return delta.error();
    options.rpe_delta_frames = *delta;
  } else if (name == "--max-dt") {
    Result<TimeNs> dt = parse_max_dt(value);
    if (!dt.ok()) return dt.error();
    options.max_dt_ns = *dt;
  } else if (name == "--plot") {
    options.plot_path = std::string(value);
  } else {
    return usage_error("unknown option '" + std::string(name) + "'");
  }
  return ok_status();
}

bool takes_value(std::string_view name) {
  return name == "--format" || name == "--rpe-delta" || name == "--max-dt" || name == "--plot";
}

Result<EvalOptions> parse_arguments(int argc, const char* const* argv) {
  EvalOptions options;
  int n_positional = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      options.help = true;
    } else if (arg == "--no-scale") {
      options.with_scale = false;
    } else if (takes_value(arg)) {
      if (i + 1 >= argc) return usage_error(std::string(arg) + " needs a value");
      UNO_TRY(apply_option(options, arg, argv[++i]));
    } else if (arg.size() > 1 && arg.front() == '-') {
      return usage_error("unknown option '" + std::string(arg) + "'");
    } else if (n_positional < 2) {
      (n_positional++ == 0 ? options.est_path : options.gt_path) = std::string(arg);
    } else {
      return usage_error("unexpected argument '" + std::string(arg) + "' (expected EST GT)");
    }
  }
  if (!options.help && n_positional < 2) {
    return usage_error(n_positional == 0 ? "missing arguments EST and GT" : "missing argument GT");
  }
  UNO_TRY(io::refuse_overwriting_input(options.plot_path, options.est_path, "--plot"));
  UNO_TRY(io::refuse_overwriting_input(options.plot_path, options.gt_path, "--plot"));
  return options;
}

struct LoadedTrajectory {
  Trajectory poses;
  TrajectoryFormat format = TrajectoryFormat::kTum;
};

Result<LoadedTrajectory> load(const std::string& path, std::optional<TrajectoryFormat> forced) {
  LoadedTrajectory loaded;
  if (forced) {
    loaded.format = *forced;
  } else {
    Result<TrajectoryFormat> detected = detect_trajectory_format(path);
    if (!detected.ok()) return detected.error();
    loaded.format = *detected;
  }
  Result<Trajectory> poses = read_trajectory(path, loaded.format);
  if (!poses.ok()) return poses.error();
  loaded.poses = std::move(*poses);
  return loaded;
}

double path_length_m(const std::vector<SE3>& poses) {
  double length_m = 0.0;
  for (std::size_t i = 1; i < poses.size(); ++i) length_m += (poses[i].translation() - poses[i - 1].translation()).norm();
  return length_m;
}

void print_ate(std::FILE* out, const AteStats& ate, bool with_scale) {
  const Sim3& a = ate.alignment;
  std::fprintf(out, "alignment: %s, scale %.6f, rotation %.3f deg, translation [%.6f %.6f %.6f] m\n",
               with_scale ? "Sim3" : "SE3", a.scale, rotation_angle_rad(a.R) * (180.0 / std::numbers::pi), a.t.x(),
               a.t.y(), a.t.z());
  std::fprintf(out, "ATE: rmse %.6f m, mean %.6f m, median %.6f m, max %.6f m\n", ate.rmse_m, ate.mean_m,
               ate.median_m, ate.max_m);
}

void print_rpe(std::FILE* out, const PosePairs& pairs, int delta_frames, double scale) {
  const Result<RpeStats> rpe = compute_rpe(pairs, delta_frames, scale);
  if (!rpe.ok()) {
    std::fprintf(out, "RPE: n/a: %s\n", rpe.error().message.c_str());
    return;
  }
  std::fprintf(out, "RPE (delta %d frames, %zu pairs): translation rmse %.6f m, rotation rmse %.4f deg\n",
               rpe->delta_frames, rpe->pairs, rpe->trans_rmse_m, rpe->rot_rmse_deg);
}

// KITTI segment errors on the aligned estimate; printed for KITTI files and
// for any ground truth long enough to hold a segment.
void print_kitti(std::FILE* out, const PosePairs& pairs, const AteStats& ate, bool with_scale, bool kitti_files) {
  const double gt_length_m = path_length_m(pairs.gt);
  if (!kitti_files && gt_length_m < kShortestKittiSegmentM) return;
  PosePairs aligned = pairs;
  for (SE3& T : aligned.est) T = ate.alignment.apply(T);
  const std::optional<KittiStats> kitti = compute_kitti_errors(aligned);
  if (!kitti) {
    std::fprintf(out, "KITTI: n/a: path %.1f m < %.0f m\n", gt_length_m, kShortestKittiSegmentM);
    return;
  }
  std::fprintf(out, "KITTI (%s-aligned, %zu segments of 100..800 m): t_err %.4f %%, r_err %.4f deg/100m\n",
               with_scale ? "Sim3" : "SE3", kitti->segments, kitti->t_err_percent, kitti->r_err_deg_per_100m);
}

// One line; the usage follows only a mistake on the command line (eval_command).
int fail(std::FILE* err, const Error& error) {
  std::fprintf(err, "uno eval: %s\n", error.message.c_str());
  return static_cast<int>(error.code);
}

Status write_plot(const EvalOptions& options, const PosePairs& pairs, const Sim3& alignment,
                  const std::string& unaligned_note, std::FILE* out) {
  if (options.plot_path.empty()) return ok_status();
  const std::string title = std::filesystem::path(options.est_path).filename().string() + " vs " +
                            std::filesystem::path(options.gt_path).filename().string();
  UNO_TRY(write_trajectory_svg(options.plot_path, pairs, alignment, title, unaligned_note));
  std::fprintf(out, "plot: %s\n", options.plot_path.c_str());
  return ok_status();
}

std::vector<Vec3> positions_of(const std::vector<SE3>& poses) {
  std::vector<Vec3> positions;
  positions.reserve(poses.size());
  for (const SE3& T : poses) positions.push_back(T.translation());
  return positions;
}

Vec3 centroid_of(const std::vector<Vec3>& points) {
  Vec3 sum = Vec3::Zero();
  for (const Vec3& p : points) sum += p;
  return sum / static_cast<double>(points.size());
}

// A trajectory that does not move (a still camera's ground truth, or the
// estimate of a run that never initialised) admits no alignment, so no ATE.
// Said where the ATE would be, as the last line; the plot is still drawn,
// the estimate shifted onto the ground truth's centroid; exit 3 (an input
// that cannot be evaluated). ate_error: the alignment's refusal, returned
// when both trajectories move (some other failure).
int report_still_trajectory(const EvalOptions& options, const PosePairs& pairs, const Error& ate_error, std::FILE* out,
                            std::FILE* err) {
  const std::vector<Vec3> est = positions_of(pairs.est);
  const std::vector<Vec3> gt = positions_of(pairs.gt);
  const bool gt_still = positions_coincide(gt);
  if (!gt_still && !positions_coincide(est)) return fail(err, ate_error);
  const std::string still = gt_still ? "the ground truth does not move" : "the estimate does not move";
  std::fprintf(out, "ATE: undefined: %s (%zu matched poses at one position)\n", still.c_str(), pairs.size());
  Sim3 shift;
  shift.t = centroid_of(gt) - centroid_of(est);
  if (Status s = write_plot(options, pairs, shift, still, out); !s) return fail(err, s.error());
  std::fprintf(out, "ATE undefined (%s)\n", still.c_str());
  std::fflush(out);
  return fail(err,
              input_error((gt_still ? options.gt_path : options.est_path) + ": " + still + ": the ATE is undefined"));
}

int run(const EvalOptions& options, std::FILE* out, std::FILE* err) {
  Result<LoadedTrajectory> est = load(options.est_path, options.format);
  if (!est.ok()) return fail(err, est.error());
  Result<LoadedTrajectory> gt = load(options.gt_path, options.format);
  if (!gt.ok()) return fail(err, gt.error());
  std::fprintf(out, "estimate: %s (%s, %zu poses)\n", options.est_path.c_str(), format_name(est->format),
               est->poses.size());
  std::fprintf(out, "ground truth: %s (%s, %zu poses)\n", options.gt_path.c_str(), format_name(gt->format),
               gt->poses.size());

  // Timestamps exist only when both files are TUM; otherwise match by line.
  const bool by_time = est->format == TrajectoryFormat::kTum && gt->format == TrajectoryFormat::kTum;
  const PosePairs pairs = by_time ? associate_by_time(est->poses, gt->poses, options.max_dt_ns)
                                  : associate_by_index(est->poses, gt->poses);
  if (by_time) {
    std::fprintf(out, "matched: %zu poses (by time, max dt %.3f s)\n", pairs.size(), ns_to_seconds(options.max_dt_ns));
  } else {
    std::fprintf(out, "matched: %zu poses (by index)\n", pairs.size());
  }
  if (pairs.size() < 3) {
    return fail(err, input_error("only " + std::to_string(pairs.size()) + " matched poses between '" +
                                 options.est_path + "' and '" + options.gt_path + "', need at least 3" +
                                 (by_time ? " (check the timestamps or --max-dt)" : "")));
  }
  const Result<AteStats> ate = compute_ate(pairs, options.with_scale);
  if (!ate.ok()) return report_still_trajectory(options, pairs, ate.error(), out, err);
  print_ate(out, *ate, options.with_scale);
  print_rpe(out, pairs, options.rpe_delta_frames, ate->alignment.scale);
  if (const Result<ScaleDrift> drift = compute_scale_drift(pairs); drift) {
    std::fprintf(out, "%s\n", scale_drift_line(*drift).c_str());
  }
  print_kitti(out, pairs, *ate, options.with_scale,
              est->format == TrajectoryFormat::kKitti || gt->format == TrajectoryFormat::kKitti);
  if (Status s = write_plot(options, pairs, ate->alignment, {}, out); !s) return fail(err, s.error());
  std::fprintf(out, "%s\n", ate_summary_line(*ate, options.with_scale).c_str());
  return 0;
}

}  // namespace

int eval_command(int argc, const char* const* argv, std::FILE* out, std::FILE* err) {
  const Result<EvalOptions> options = parse_arguments(argc, argv);
  if (!options.ok()) {
    const int code = fail(err, options.error());
    std::fputs(kUsage, err);
    return code;
  }
  if (options->help) {
    std::fputs(kUsage, out);
    return 0;
  }
  const int code = run(*options, out, err);
  std::fflush(out);
  return code;
}

}  // namespace uno
