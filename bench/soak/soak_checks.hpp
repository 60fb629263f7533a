// The soak's verdict: its curves (one sample per window of frames) and the
// trajectory's steps, judged against the bounds in soak_checks.cpp.
#pragma once

#include <vector>

#include "process_sampler.hpp"
#include "uno/odometry.hpp"

namespace uno::soak {

struct Sample {
  int frames = 0;  // frames processed when taken
  ProcessSample process;
  double frame_cpu_ms = 0;  // mean CPU time per frame over the window (all threads)
};

struct TrajectorySummary {
  int poses = 0;
  int non_finite = 0;
  int recovered = 0;
  double median_step = 0;  // between consecutive poses, map units
  double max_step = 0;
  // Blackouts (blackout.hpp): those followed by a full stretch of frames,
  // those after which a frame was tracked against a map within it, and the
  // most frames that took after a blackout's end.
  int black_frames = 0;
  int estimated_in_blackouts = 0;  // black frames tracked (posed against the map afterwards)
  int blackouts = 0;
  int blackouts_recovered = 0;
  int max_frames_to_track = 0;
};

TrajectorySummary summarise_steps(std::vector<double> steps, int poses, int non_finite, int recovered);

// Prints first / last / max of each curve and the trajectory's figures;
// true when every check passes (each failure is printed).
bool report(const std::vector<Sample>& curve, const TrajectorySummary& trajectory, const OdometryStats& stats);

}  // namespace uno::soak
