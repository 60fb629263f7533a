// Synthetic sequences: textured scenes ray-cast by uno's own renderer along
// exactly known trajectories. Used by the tests (front-end, geometry,
// end-to-end accuracy, depth priors) and by `uno run` without arguments.
//
// Everything is deterministic bit for bit on every architecture: the scene
// layout and textures come from uno's portable PRNG, the trajectory uses no
// libm function, rendering is plain IEEE double arithmetic.
//
// Scenes are sized when the sequence is created (the car's street is as
// long as the drive); frame i is then rendered on demand into buffers
// allocated once.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "uno/camera/camera.hpp"
#include "uno/frame_source.hpp"
#include "uno/result.hpp"
#include "uno/trajectory.hpp"

namespace uno {

enum class MotionProfile {
  kCar,       // street canyon, 8-12 m/s forward, 10 Hz, 120 frames by default
  kDrone,     // room, aggressive 6-DoF, 20 Hz, 150 frames
  kHandheld,  // office, slow walk with pure-rotation pans, 30 Hz, 150 frames
  kRotation,  // the drone's room, pure rotation on the spot (no translation at all), 20 Hz, 150 frames
};

const char* to_string(MotionProfile profile);
// "car" | "drone" | "handheld" | "rotation"; anything else is a usage error.
Result<MotionProfile> parse_motion_profile(const std::string& name);

// Frames rendered when SyntheticConfig::frames is 0, and the most a profile supports.
int default_frame_count(MotionProfile profile);
int max_frame_count(MotionProfile profile);
// Frames per second of the profile; t_ns of frame i is i * 1e9 / rate (rounded down).
int frame_rate_hz(MotionProfile profile);

struct SyntheticConfig {
  MotionProfile profile = MotionProfile::kCar;
  int frames = 0;  // 0 = the profile's default length
  int width = 640, height = 480;
  double fx = 0;              // 0 = 500 * width / 640; fy = fx, cx = (w-1)/2, cy = (h-1)/2
  std::uint64_t seed = 1;     // scene layout and textures
  bool render_depth = false;  // also produce per-frame ground-truth depth
};

class SyntheticSequence final : public FrameSource {
 public:
  // Builds the scene and its textures (tens to a few hundred ms) and
  // allocates every per-frame buffer. Usage errors name the bad field.
  static Result<std::unique_ptr<SyntheticSequence>> create(const SyntheticConfig& config);
  ~SyntheticSequence() override;
  SyntheticSequence(const SyntheticSequence&) = delete;
  SyntheticSequence& operator=(const SyntheticSequence&) = delete;

  // The configuration with defaults resolved (frames, fx).
  const SyntheticConfig& config() const;
  // T_world_cam of every frame, t_ns = index * frame period.
  const Trajectory& groundtruth() const;
  // Ground-truth depth of the frame last rendered (by next() or
  // render_frame()): width * height values, metres along the optical axis
  // (z in the camera frame), 0 = no surface (sky). Empty unless render_depth.
  std::span<const float> depth_m() const;

  // Renders frame `index` (random access, e.g. for tests) without moving
  // the position of next(). The image stays valid until the next render.
  Result<Frame> render_frame(std::uint64_t index);

  // FrameSource: frames 0..frame_count()-1, never dropped.
  SourceMode mode() const override { return SourceMode::kReplay; }
  const Camera& camera() const override;
  std::string describe() const override;  // "synthetic car 640x480 seed 1"
  std::optional<std::uint64_t> frame_count() const override;
  Result<std::optional<Frame>> next() override;

 private:
  struct State;
  explicit SyntheticSequence(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

// Renders the whole sequence into `dir` in the shared layout of
// ../shared/data: images/%06d.png (8-bit), times.txt, calib.txt
// ("fx fy cx cy 0 0 0 0" then "width height"), groundtruth.txt (TUM,
// camera-to-world) and, when render_depth, depth/%06d.png (16-bit,
// millimetres, 0 = no surface). Creates dir and its sub-folders.
Status write_synthetic_dataset(const SyntheticConfig& config, const std::string& dir);

}  // namespace uno
