#include "cli/run_report.hpp"

#include <algorithm>

#include "uno/tools/eval.hpp"

namespace uno::cli {
namespace {

// Ground truth in TUM files is sampled at the frame times; 20 ms matches
// `uno eval`'s default association window.
constexpr TimeNs kEvalMaxDtNs = 20'000'000;

std::uint64_t placeholders(const OdometryStats& s) { return s.before_initialisation + s.predicted; }

}  // namespace

std::string stage_profile_table(const StageProfile& profile, std::uint64_t frames) {
  std::string table = "vo stage (thread CPU) runs    p50 ms    p99 ms    max ms  total ms  ms/frame\n";
  char row[160];
  for (int s = 0; s < kVoStageCount; ++s) {
    const StageTiming& t = profile[static_cast<std::size_t>(s)];
    if (t.runs == 0) continue;
    const double per_frame = frames > 0 ? t.total_ms / static_cast<double>(frames) : 0.0;
    std::snprintf(row, sizeof row, "%-17s %9llu %9.3f %9.3f %9.3f %9.1f %9.3f\n", to_string(static_cast<VoStage>(s)),
                  static_cast<unsigned long long>(t.runs), t.median_ms, t.p99_ms, t.max_ms, t.total_ms, per_frame);
    table += row;
  }
  return table;
}

std::string pose_counts_line(const OdometryStats& s) {
  char line[256];
  std::snprintf(line, sizeof line,
                "frames %llu  with pose %llu (estimated %llu, placeholders %llu: %llu before initialisation, %llu "
                "predicted only)  without pose %llu  keyframes %llu",
                static_cast<unsigned long long>(s.frames), static_cast<unsigned long long>(s.with_pose),
                static_cast<unsigned long long>(s.estimated), static_cast<unsigned long long>(placeholders(s)),
                static_cast<unsigned long long>(s.before_initialisation), static_cast<unsigned long long>(s.predicted),
                static_cast<unsigned long long>(s.without_pose), static_cast<unsigned long long>(s.keyframes));
  return line;
}

void print_progress(std::FILE* err, std::uint64_t frame, std::optional<std::uint64_t> total, const OdometryStats& s) {
  const auto estimated = static_cast<unsigned long long>(s.estimated);
  const auto placeholder = static_cast<unsigned long long>(placeholders(s));
  if (total) {
    std::fprintf(err, "\r  frame %llu/%llu  estimated %llu  placeholders %llu  without pose %llu  keyframes %llu ",
                 static_cast<unsigned long long>(frame), static_cast<unsigned long long>(*total), estimated,
                 placeholder, static_cast<unsigned long long>(s.without_pose),
                 static_cast<unsigned long long>(s.keyframes));
  } else {
    std::fprintf(err, "\r  frame %llu  estimated %llu  placeholders %llu ", static_cast<unsigned long long>(frame),
                 estimated, placeholder);
  }
  std::fflush(err);
}

void print_pipeline(std::FILE* out, const pipeline::PipelineReport& report) {
  std::fprintf(out, "pipeline: %d thread%s (%s), %llu frames dropped; %s\n", report.threads,
               report.threads == 1 ? "" : "s", report.mode == SourceMode::kLive ? "live" : "replay",
               static_cast<unsigned long long>(report.frames_dropped),
               pipeline::latency_summary_line(report.latency).c_str());
}

// Sim(3) alignment: a monocular trajectory's scale is free. With a scale
// source (metric poses) the SE(3) line says what the scale is worth.
void print_evaluation(std::FILE* out, const Trajectory& estimate, const Trajectory& groundtruth, bool metric) {
  const PosePairs pairs = associate_by_time(estimate, groundtruth, kEvalMaxDtNs);
  if (const auto drift = compute_scale_drift(pairs); drift) std::fprintf(out, "%s\n", scale_drift_line(*drift).c_str());
  for (const bool with_scale : {true, false}) {
    if (!with_scale && !metric) break;
    auto ate = compute_ate(pairs, with_scale);
    if (!ate) {
      std::fprintf(out, "ATE n/a: %s\n", ate.error().message.c_str());
      return;
    }
    std::fprintf(out, "%s\n", ate_summary_line(*ate, with_scale).c_str());
  }
}

void print_scale(std::FILE* out, const CameraHeightScale& scale) {
  if (!scale.has_scale()) {
    std::fprintf(out, "scale: no ground plane found under the camera; no metric pose was output\n");
    return;
  }
  const std::uint64_t fits = scale.measurements();
  const auto window = std::min<std::uint64_t>(fits, CameraHeightScale::kScaleWindow);
  std::fprintf(out,
               "scale: %.4g m per map unit (camera height: median of the last %llu of %llu keyframe ground fits)\n",
               scale.metres_per_unit(), static_cast<unsigned long long>(window), static_cast<unsigned long long>(fits));
}

// On stderr as well as in the summary: a trajectory that is largely
// extrapolated must not pass for a tracked one, even with --quiet.
void warn_predicted_share(std::FILE* err, const OdometryStats& stats) {
  if (!predicted_share_exceeded(stats)) return;
  std::fprintf(err,
               "uno run: warning: %llu of %llu frames (%.0f %%, more than %.0f %%) have only a motion-model pose "
               "(TrackingState predicted): the picture was unusable (blurred, black, without texture) or could not "
               "be tracked; those poses are extrapolated\n",
               static_cast<unsigned long long>(stats.predicted), static_cast<unsigned long long>(stats.frames),
               100.0 * static_cast<double>(stats.predicted) / static_cast<double>(stats.frames),
               100.0 * kPredictedShareWarning);
}

// Frames before VO's first initialisation get rotation-only poses at the
// origin (src/vo/README.md); a run that never got further has a summary
// that looks like success, so say what its poses are.
void warn_if_never_initialised(std::FILE* err, const OdometryStats& stats) {
  if (stats.estimated > 0 || stats.before_initialisation == 0) return;
  std::fprintf(err,
               "uno run: warning: VO never initialised (no keyframe): the %llu poses are rotation-only, at the origin "
               "(a still camera, too little parallax or texture, too few features, or a wrong calibration?)\n",
               static_cast<unsigned long long>(stats.before_initialisation));
}
}  // namespace uno::cli
