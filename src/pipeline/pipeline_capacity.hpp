// Capacities of the staged pipeline: how many frames and estimates may be
// in flight between stages. Allocated once when a run starts.
#pragma once

#include <cstddef>

namespace uno::pipeline {

// Frame slots (camera-sized u8 images). Live capture keeps at most this many
// unprocessed frames and drops the oldest beyond; 8 frames at 30 Hz is a
// quarter of a second of backlog, more than a healthy VO stage ever needs,
// and 8 KITTI-sized slots are 3.6 MB.
inline constexpr std::size_t kFrameSlots = 8;
// The ring holds every slot plus the end-of-stream marker: a power of two
// above kFrameSlots.
inline constexpr std::size_t kFrameRingCapacity = 16;

// Estimate slots between VO and output. Finishing the two-view
// initialisation releases every frame it waited on at once, so this is
// deep enough for that burst not to stall VO on a slow output.
inline constexpr std::size_t kPoseSlots = 64;
inline constexpr std::size_t kPoseRingCapacity = 128;

// --threads N: one thread per stage at most (capture, VO, output, and the
// VO's back-end, which the Odometry runs on a thread of its own).
inline constexpr int kMaxStageThreads = 4;
// From this many threads the window bundle adjustment runs on its own
// back-end thread (pipeline/stage_worker.hpp); below, inline in VO.
inline constexpr int kBackendStageThreads = 4;

}  // namespace uno::pipeline
