#include <array>
#include <cerrno>
#include <cstring>

#include "uno/tools/trajectory_io.hpp"

namespace uno {

Result<std::unique_ptr<TrajectoryFileSink>> TrajectoryFileSink::open(const std::string& path,
                                                                     TrajectoryFormat format) {
  std::FILE* file = std::fopen(path.c_str(), "w");
  if (file == nullptr) return usage_error("cannot open '" + path + "' for writing: " + std::strerror(errno));
  // Unbuffered: stdio would otherwise malloc its buffer on the first write,
  // and every line is flushed at once anyway. fwrite of a whole line is then
  // a single write(2).
  std::setvbuf(file, nullptr, _IONBF, 0);
  return std::unique_ptr<TrajectoryFileSink>(new TrajectoryFileSink(file, path, format));
}

TrajectoryFileSink::~TrajectoryFileSink() {
  if (file_ != nullptr) std::fclose(file_);
}

Status TrajectoryFileSink::write(const PoseEstimate& estimate) {
  if (!estimate.has_pose()) return ok_status();
  std::array<char, kMaxPoseLineChars + 1> line;
  const StampedPose pose{estimate.t_ns, estimate.T_world_cam};
  const int n = format_pose_line(line.data(), static_cast<int>(line.size()) - 1, pose, format_);
  if (n < 0) {
    return runtime_error(path_ + ": frame " + std::to_string(estimate.index) +
                         ": pose does not fit a line (huge coordinates?)");
  }
  line[static_cast<std::size_t>(n)] = '\n';
  const auto n_bytes = static_cast<std::size_t>(n) + 1;
  if (std::fwrite(line.data(), 1, n_bytes, file_) != n_bytes || std::fflush(file_) != 0) {
    return runtime_error(path_ + ": write failed: " + std::strerror(errno));
  }
  return ok_status();
}

Status TrajectoryFileSink::flush() {
  if (std::fflush(file_) != 0) return runtime_error(path_ + ": flush failed: " + std::strerror(errno));
  return ok_status();
}

}  // namespace uno
