// The lines `uno run` prints about a run besides the poses: progress, the
// stage and pipeline tables, the evaluation against ground truth, the scale
// and the warnings that keep a poor trajectory from passing for a good one.
#pragma once

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>

#include "cli/camera_height_scale.hpp"
#include "pipeline/pipeline.hpp"
#include "uno/odometry.hpp"
#include "uno/stage_profile.hpp"
#include "uno/tools/trajectory_io.hpp"

namespace uno::cli {

// --stats: one row per VO stage that ran: runs, p50, p99, max, total and
// the mean per frame over `frames`.
std::string stage_profile_table(const StageProfile& profile, std::uint64_t frames);
// "frames N  with pose M (estimated E, placeholders P: B before
// initialisation, Q predicted only)  without pose W  keyframes K": a
// trajectory file has a line for each of the M, the placeholders' too.
std::string pose_counts_line(const OdometryStats& s);
// On a terminal, after every frame and once more after the last: the same
// counts (estimated, placeholders) as pose_counts_line.
void print_progress(std::FILE* err, std::uint64_t frame, std::optional<std::uint64_t> total, const OdometryStats& s);
void print_pipeline(std::FILE* out, const pipeline::PipelineReport& report);
// Scale drift, ATE after Sim(3) and, with metric poses, after SE(3).
void print_evaluation(std::FILE* out, const Trajectory& estimate, const Trajectory& groundtruth, bool metric);
void print_scale(std::FILE* out, const CameraHeightScale& scale);
// On stderr: more than kPredictedShareWarning of the frames predicted only.
void warn_predicted_share(std::FILE* err, const OdometryStats& stats);
// On stderr: no keyframe ever, so every pose is rotation-only at the origin.
void warn_if_never_initialised(std::FILE* err, const OdometryStats& stats);

}  // namespace uno::cli
