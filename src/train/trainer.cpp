#include "train/trainer.hpp"

#include <filesystem>
#include <map>
#include <mutex>

#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>

#include "train/trainer_impl.hpp"

namespace uno::train {
namespace F = torch::nn::functional;
using torch::indexing::Slice;

namespace {

constexpr std::int64_t kCheckpointFormat = 1;
constexpr int kHistoryColumns = 6;

torch::Tensor frames_tensor(const std::vector<float>& data, int batch, int height, int width) {
  TORCH_CHECK(data.size() == static_cast<std::size_t>(batch) * kTripletFrames * height * width, "triplet batch holds ",
              data.size(), " values, expected ", batch * kTripletFrames * height * width);
  return torch::from_blob(const_cast<float*>(data.data()), {batch * kTripletFrames, 1, height, width}).clone();
}

torch::Tensor config_tensor(const TrainerConfig& c) {
  return torch::tensor({static_cast<double>(kCheckpointFormat), static_cast<double>(c.seed), c.learning_rate,
                        c.geometric_weight, c.smoothness_weight},
                       torch::kFloat64);
}

torch::Tensor history_tensor(std::span<const HistoryRow> history) {
  auto t = torch::zeros({static_cast<std::int64_t>(history.size()), kHistoryColumns}, torch::kFloat64);
  auto a = t.accessor<double, 2>();
  for (std::size_t i = 0; i < history.size(); ++i) {
    const HistoryRow& r = history[i];
    const double row[kHistoryColumns] = {static_cast<double>(r.step), r.losses.total,      r.losses.photometric,
                                         r.losses.geometric,          r.losses.smoothness, r.losses.auto_masked};
    for (int k = 0; k < kHistoryColumns; ++k) a[static_cast<std::int64_t>(i)][k] = row[k];
  }
  return t;
}

std::vector<HistoryRow> history_rows(const torch::Tensor& t) {
  std::vector<HistoryRow> rows;
  auto a = t.accessor<double, 2>();
  for (std::int64_t i = 0; i < t.size(0); ++i) {
    rows.push_back({static_cast<std::int64_t>(a[i][0]), {a[i][1], a[i][2], a[i][3], a[i][4], a[i][5]}});
  }
  return rows;
}

// A first pose of almost no motion: rotation rows scaled down and the log
// scale's bias at log(0.01) (monodepth2 scales its pose outputs by 0.01),
// so the first warps are near identity instead of far outside the image.
constexpr double kInitialRotationGain = 0.01;
constexpr double kInitialLogScale = -4.6;  // log(0.01)

void init_small_motion(SpecModule& expert) {
  torch::NoGradGuard no_grad;
  auto params = expert->named_parameters();
  auto* weight = params.find("pose_weight");
  auto* bias = params.find("pose_bias");
  TORCH_CHECK(weight != nullptr && bias != nullptr, "the pose expert has no 'pose' layer with a bias");
  using namespace nn::networks;
  weight->index({Slice(kPoseRotation, kPoseRotation + 3)}).mul_(kInitialRotationGain);
  bias->index({Slice(kPoseRotation, kPoseRotation + 3)}).zero_();
  bias->index({kPoseLogScale}).fill_(kInitialLogScale);
}

// Adam's per-parameter state by parameter position. libtorch's own
// optimiser archive keys the state by tensor addresses, which differ from
// run to run: its bytes would not be reproducible.
std::string adam_key(const torch::Tensor& p) { return c10::guts::to_string(p.unsafeGetTensorImpl()); }

void write_adam_state(Trainer::Impl& impl, torch::serialize::OutputArchive& archive) {
  auto& state = impl.optimizer->state();
  for (std::size_t i = 0; i < impl.parameters.size(); ++i) {
    const auto it = state.find(adam_key(impl.parameters[i]));
    const std::string name = "adam" + std::to_string(i);
    // Parameters that never had a gradient (the encoder's GRU, unused by these losses) have no state.
    archive.write(name + "_has", torch::tensor({it != state.end() ? 1 : 0}, torch::kInt64));
    if (it == state.end()) continue;
    const auto& s = static_cast<const torch::optim::AdamParamState&>(*it->second);
    archive.write(name + "_step", torch::tensor({s.step()}, torch::kInt64));
    archive.write(name + "_m", s.exp_avg());
    archive.write(name + "_v", s.exp_avg_sq());
  }
}

void read_adam_state(torch::serialize::InputArchive& archive, Trainer::Impl& impl) {
  auto& state = impl.optimizer->state();
  state.clear();
  for (std::size_t i = 0; i < impl.parameters.size(); ++i) {
    const std::string name = "adam" + std::to_string(i);
    torch::Tensor has, step, m, v;
    archive.read(name + "_has", has);
    if (has.item<std::int64_t>() == 0) continue;
    archive.read(name + "_step", step);
    archive.read(name + "_m", m);
    archive.read(name + "_v", v);
    auto s = std::make_unique<torch::optim::AdamParamState>();
    s->step(step.item<std::int64_t>());
    s->exp_avg(m);
    s->exp_avg_sq(v);
    state[adam_key(impl.parameters[i])] = std::move(s);
  }
}

}  // namespace

Trainer::Impl::Impl(const TrainerConfig& c) : config(c) {
  torch::manual_seed(c.seed);
  using namespace nn::networks;
  depth = SpecModule(depth_prior_spec(kNominalHeight, kNominalWidth));
  encoder = SpecModule(encoder_spec(kNominalHeight, kNominalWidth));
  const std::int32_t fh = kNominalHeight / kFeatureStride;
  const std::int32_t fw = kNominalWidth / kFeatureStride;
  pair = SpecModule(pair_correlation_spec(fh, fw));
  expert = SpecModule(pose_expert_spec(1, fh, fw));
  init_small_motion(expert);
  for_each_module([&](const char*, torch::nn::Module& m) {
    for (const auto& p : m.parameters()) parameters.push_back(p);
  });
  optimizer = std::make_unique<torch::optim::Adam>(parameters,
                                                   torch::optim::AdamOptions(c.learning_rate).betas({0.9, 0.999}));
}

void configure_torch(int threads) {
  if (threads > 0) torch::set_num_threads(threads);
  at::globalContext().setDeterministicAlgorithms(true, false);
}

Trainer::Trainer(const TrainerConfig& config) : impl_(std::make_unique<Impl>(config)) {}
Trainer::~Trainer() = default;

void Trainer::add_camera(int id, const CameraIntrinsics& k) {
  TorchCamera camera(k);
  CameraPoints rays = camera.pixel_rays();
  impl_->cameras.insert_or_assign(id, Impl::CameraEntry{std::move(camera), std::move(rays)});
}

std::int64_t Trainer::steps_done() const { return impl_->steps; }

TripletPrediction Trainer::Impl::predict(const TripletBatch& b) {
  const int n = b.size;
  const auto depth_in = frames_tensor(b.depth_frames, n, b.depth_height, b.depth_width);
  const auto encoder_in = frames_tensor(b.encoder_frames, n, b.encoder_height, b.encoder_width);
  const auto raw = depth->forward({depth_in})[0];
  const auto disparity = F::interpolate(torch::sigmoid(raw),
                                        F::InterpolateFuncOptions()
                                            .size(std::vector<std::int64_t>{b.depth_height, b.depth_width})
                                            .mode(torch::kBilinear)
                                            .align_corners(false));
  const auto depth_m = 1.0 / (kMinDisparity + (kMaxDisparity - kMinDisparity) * disparity);
  const auto state = torch::zeros({n * kTripletFrames, nn::networks::kGruUnits, 1, 1});
  const auto features = encoder->forward({encoder_in, state})[nn::networks::kEncoderFeatureOutput];
  const auto f = features.view({n, kTripletFrames, features.size(1), features.size(2), features.size(3)});
  // Pairs (t-1, t) and (t, t+1), older first, in one batch.
  const auto older = torch::cat({f.select(1, 0), f.select(1, 1)}, 0);
  const auto newer = torch::cat({f.select(1, 1), f.select(1, 2)}, 0);
  const auto volume = pair->forward({older, newer})[0];
  const auto pose = expert->forward({volume})[0].view({2 * n, nn::networks::kPoseOutputs});
  const RigidTransform T_prev_t = transform_from_expert_outputs(pose.index({Slice(0, n)}));
  const RigidTransform T_t_next = transform_from_expert_outputs(pose.index({Slice(n, 2 * n)}));

  const auto image = depth_in.view({n, kTripletFrames, 1, b.depth_height, b.depth_width});
  const auto d = depth_m.view({n, kTripletFrames, 1, b.depth_height, b.depth_width});
  TripletPrediction p;
  p.target_image = image.select(1, 1);
  p.target_depth = d.select(1, 1);
  p.target_disparity = disparity.view({n, kTripletFrames, 1, b.depth_height, b.depth_width}).select(1, 1);
  p.source_images = {image.select(1, 0), image.select(1, 2)};
  p.source_depths = {d.select(1, 0), d.select(1, 2)};
  p.T_source_target = {T_prev_t, T_t_next.inverse()};
  return p;
}

LossTerms Trainer::Impl::losses(const TripletBatch& b) {
  const auto it = cameras.find(b.camera);
  TORCH_CHECK(it != cameras.end(), "triplet batch names camera ", b.camera, ", which was never added");
  return self_supervised_loss(predict(b), it->second.camera, it->second.rays,
                              LossWeights{config.geometric_weight, config.smoothness_weight});
}

StepLosses Trainer::Impl::to_step_losses(const LossTerms& t) {
  return {t.total.item<double>(), t.photometric.item<double>(), t.geometric.item<double>(), t.smoothness.item<double>(),
          t.auto_masked_share.item<double>()};
}

StepLosses Trainer::step(const TripletBatch& batch) {
  impl_->optimizer->zero_grad();
  const LossTerms terms = impl_->losses(batch);
  terms.total.backward();
  impl_->optimizer->step();
  ++impl_->steps;
  return Impl::to_step_losses(terms);
}

StepLosses Trainer::evaluate(const TripletBatch& batch) {
  torch::NoGradGuard no_grad;
  return Impl::to_step_losses(impl_->losses(batch));
}

Status Trainer::save(const std::string& path, std::span<const HistoryRow> history) const {
  const std::string temp = path + ".tmp";
  try {
    torch::serialize::OutputArchive archive;
    archive.write("config", config_tensor(impl_->config));
    archive.write("step", torch::tensor({impl_->steps}, torch::kInt64));
    auto generator = at::detail::getDefaultCPUGenerator();
    {
      std::lock_guard<std::mutex> lock(generator.mutex());
      archive.write("rng", generator.get_state());
    }
    archive.write("history", history_tensor(history));
    impl_->for_each_module([&](const char* name, torch::nn::Module& m) {
      torch::serialize::OutputArchive sub;
      m.save(sub);
      archive.write(name, sub);
    });
    write_adam_state(*impl_, archive);
    archive.save_to(temp);
    std::filesystem::rename(temp, path);
  } catch (const std::exception& e) {
    return runtime_error("cannot write checkpoint '" + path + "': " + e.what());
  }
  return ok_status();
}

Status Trainer::load(const std::string& path, std::vector<HistoryRow>* history) {
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(path);
    torch::Tensor config, step, rng, rows;
    archive.read("config", config);
    if (!torch::equal(config, config_tensor(impl_->config))) {
      return usage_error("checkpoint '" + path + "' was written with another seed, learning rate or loss weights " +
                         "(format, seed, lr, geometric, smoothness: " + torch::str(config.view(-1)) + ")");
    }
    archive.read("step", step);
    archive.read("rng", rng);
    archive.read("history", rows);
    impl_->for_each_module([&](const char* name, torch::nn::Module& m) {
      torch::serialize::InputArchive sub;
      archive.read(name, sub);
      m.load(sub);
    });
    read_adam_state(archive, *impl_);
    auto generator = at::detail::getDefaultCPUGenerator();
    {
      std::lock_guard<std::mutex> lock(generator.mutex());
      generator.set_state(rng);
    }
    impl_->steps = step.item<std::int64_t>();
    if (history != nullptr) *history = history_rows(rows);
  } catch (const std::exception& e) {
    return input_error("cannot read checkpoint '" + path + "': " + e.what());
  }
  return ok_status();
}

}  // namespace uno::train
