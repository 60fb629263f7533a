// Trajectory files.
//   TUM:   "t tx ty tz qx qy qz qw" per line, t in seconds, camera-to-world,
//          '#' comment lines allowed.
//   KITTI: 12 numbers per line, the 3x4 row-major camera-to-world matrix;
//          no timestamps (poses are matched by index).
#pragma once

#include <cstdio>
#include <memory>
#include <string>

#include "uno/pose_sink.hpp"
#include "uno/result.hpp"
#include "uno/trajectory.hpp"

namespace uno {

enum class TrajectoryFormat { kTum, kKitti };

Result<TrajectoryFormat> parse_trajectory_format(const std::string& name);

// Reads a whole file; errors name the file and the line. A KITTI file gets
// t_ns = line index * 1 s so that index matching and time matching agree.
Result<Trajectory> read_trajectory(const std::string& path, TrajectoryFormat format);

// Guesses the format of a file from its first data line (8 vs 12 numbers).
Result<TrajectoryFormat> detect_trajectory_format(const std::string& path);

Status write_trajectory(const std::string& path, const Trajectory& trajectory, TrajectoryFormat format);

// Line capacity of the sink and write_trajectory (plus one for the NUL):
// any pose with coordinates below 1e9 m fits (KITTI: at most 12 x 21 chars);
// lines that do not fit (absurd coordinates) are refused, never truncated.
inline constexpr int kMaxPoseLineChars = 320;

// Formats one pose line (no newline) into buf; returns the length, or -1 if
// it does not fit in capacity (NUL included). Shared by the file sink and
// write_trajectory so both produce identical bytes. TUM: the time is printed
// exactly from the nanoseconds ("%.9f" seconds), positions and quaternion
// with 9 decimals, qw >= 0. KITTI: 12 values with 9 decimals.
int format_pose_line(char* buf, int capacity, const StampedPose& pose, TrajectoryFormat format);

// A PoseSink that appends one line per estimate and flushes it at once, so a
// crash loses at most the frame being written. The line buffer is fixed-size:
// writing performs no heap allocation.
class TrajectoryFileSink final : public PoseSink {
 public:
  static Result<std::unique_ptr<TrajectoryFileSink>> open(const std::string& path, TrajectoryFormat format);
  ~TrajectoryFileSink() override;

  Status write(const PoseEstimate& estimate) override;
  Status flush() override;

 private:
  TrajectoryFileSink(std::FILE* file, std::string path, TrajectoryFormat format)
      : file_(file), path_(std::move(path)), format_(format) {}
  std::FILE* file_;
  std::string path_;
  TrajectoryFormat format_;
};

}  // namespace uno
