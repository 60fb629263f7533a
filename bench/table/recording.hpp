// A sequence decoded into memory before anything is timed: image decoding
// (PNG/JPEG) or rendering is the source's cost, not the odometry's.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "sequence_list.hpp"
#include "uno/camera/camera.hpp"
#include "uno/frame.hpp"
#include "uno/image.hpp"
#include "uno/result.hpp"
#include "uno/trajectory.hpp"

namespace uno::bench {

struct Recording {
  std::optional<Camera> camera;
  std::vector<Image> images;
  std::vector<TimeNs> t_ns;
  std::optional<Trajectory> groundtruth;  // camera-to-world, when the sequence has it

  std::size_t frames() const { return images.size(); }
  Frame frame(std::size_t i) const { return {i, t_ns[i], images[i].view()}; }
  std::size_t pixel_bytes() const;
  // Capture span plus one frame period: what a live camera would take.
  double duration_s() const;
};

// Decodes (or renders) up to max_frames frames; 0 = all.
Result<Recording> load_recording(const SequenceSpec& spec, std::size_t max_frames);

}  // namespace uno::bench
