#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "core/prng.hpp"
#include "synthetic/motion.hpp"
#include "synthetic/renderer.hpp"
#include "synthetic/scene.hpp"
#include "synthetic/scene_builders.hpp"
#include "synthetic/texture_atlas.hpp"
#include "uno/tools/synthetic.hpp"

namespace uno {
namespace {

constexpr int kMinImageSide = 16;
constexpr int kMaxImageSide = 4096;
// Focal length for a 640-pixel-wide image (~65 deg horizontal field of
// view), scaled with the width.
constexpr double kDefaultFxAt640 = 500.0;
constexpr double kReferenceWidth = 640.0;
constexpr std::uint64_t kDetailSeedSalt = 0xde7a11ULL;

Status validate(const SyntheticConfig& c) {
  const int max_frames = max_frame_count(c.profile);
  if (c.frames < 0 || c.frames > max_frames) {
    return usage_error("synthetic: frames = " + std::to_string(c.frames) + " out of range [0, " +
                       std::to_string(max_frames) + "] for profile " + to_string(c.profile));
  }
  if (c.width < kMinImageSide || c.width > kMaxImageSide || c.height < kMinImageSide || c.height > kMaxImageSide) {
    return usage_error("synthetic: image size " + std::to_string(c.width) + "x" + std::to_string(c.height) +
                       " out of range [" + std::to_string(kMinImageSide) + ", " + std::to_string(kMaxImageSide) + "]");
  }
  if (!std::isfinite(c.fx) || c.fx < 0.0) return usage_error("synthetic: fx must be 0 (default) or positive");
  return ok_status();
}

}  // namespace

struct SyntheticSequence::State {
  SyntheticConfig config;
  std::optional<Camera> camera;
  Trajectory groundtruth;
  synthetic::Scene scene;
  synthetic::TextureAtlas atlas;
  std::optional<synthetic::Renderer> renderer;  // points into scene and atlas
  Image image;
  std::vector<float> depth;
  std::uint64_t next_index = 0;
};

SyntheticSequence::SyntheticSequence(std::unique_ptr<State> state) : state_(std::move(state)) {}
SyntheticSequence::~SyntheticSequence() = default;

Result<std::unique_ptr<SyntheticSequence>> SyntheticSequence::create(const SyntheticConfig& config) {
  UNO_TRY(validate(config));
  auto state = std::make_unique<State>();
  SyntheticConfig& c = state->config;
  c = config;
  if (c.frames == 0) c.frames = default_frame_count(c.profile);
  if (c.fx == 0.0) c.fx = kDefaultFxAt640 * c.width / kReferenceWidth;

  CameraIntrinsics k;
  k.type = CameraModelType::kPinhole;
  k.fx = k.fy = c.fx;
  k.cx = (c.width - 1) * 0.5;
  k.cy = (c.height - 1) * 0.5;
  k.width = c.width;
  k.height = c.height;
  auto camera = Camera::create(k);
  if (!camera.ok()) return camera.error();
  state->camera = *camera;

  state->groundtruth = synthetic::make_groundtruth(c.profile, c.frames);
  UNO_TRY(synthetic::build_profile_scene(c.profile, c.frames, c.seed, &state->scene));
  auto atlas = synthetic::TextureAtlas::build(state->scene, Prng::mix(c.seed, kDetailSeedSalt));
  if (!atlas.ok()) return atlas.error();
  state->atlas = std::move(*atlas);

  const synthetic::PinholeIntrinsics pinhole = {k.fx, k.fy, k.cx, k.cy, k.width, k.height};
  auto renderer = synthetic::Renderer::create(&state->scene, &state->atlas, pinhole);
  if (!renderer.ok()) return renderer.error();
  state->renderer.emplace(std::move(*renderer));

  const auto pixels = static_cast<std::size_t>(c.width) * static_cast<std::size_t>(c.height);
  state->image.reserve(pixels);
  state->image.resize(c.width, c.height);
  if (c.render_depth) state->depth.assign(pixels, 0.0f);
  return std::unique_ptr<SyntheticSequence>(new SyntheticSequence(std::move(state)));
}

const SyntheticConfig& SyntheticSequence::config() const { return state_->config; }
const Trajectory& SyntheticSequence::groundtruth() const { return state_->groundtruth; }
std::span<const float> SyntheticSequence::depth_m() const { return state_->depth; }
const Camera& SyntheticSequence::camera() const { return *state_->camera; }

std::string SyntheticSequence::describe() const {
  const SyntheticConfig& c = state_->config;
  return std::string("synthetic ") + to_string(c.profile) + " " + std::to_string(c.width) + "x" +
         std::to_string(c.height) + " seed " + std::to_string(c.seed);
}

std::optional<std::uint64_t> SyntheticSequence::frame_count() const {
  return static_cast<std::uint64_t>(state_->config.frames);
}

Result<Frame> SyntheticSequence::render_frame(std::uint64_t index) {
  if (index >= static_cast<std::uint64_t>(state_->config.frames)) {
    return usage_error("synthetic: frame " + std::to_string(index) + " out of range (sequence has " +
                       std::to_string(state_->config.frames) + " frames)");
  }
  const StampedPose& pose = state_->groundtruth[static_cast<std::size_t>(index)];
  float* depth = state_->config.render_depth ? state_->depth.data() : nullptr;
  state_->renderer->render(pose.T_world_cam, &state_->image, depth);
  Frame frame;
  frame.index = index;
  frame.t_ns = pose.t_ns;
  frame.image = state_->image.view();
  return frame;
}

Result<std::optional<Frame>> SyntheticSequence::next() {
  if (state_->next_index >= static_cast<std::uint64_t>(state_->config.frames)) return std::optional<Frame>{};
  auto frame = render_frame(state_->next_index);
  if (!frame.ok()) return frame.error();
  ++state_->next_index;
  return std::optional<Frame>(*frame);
}

}  // namespace uno
