// uno-train --export: a few steps on a tiny synthetic sequence, the model
// file written, read back by the runtime's loader, and its int8 networks
// run by the runtime's engine against the trainer's float networks (torch,
// the checkpoint's weights) on the same frames. Plus the weight layouts:
// the exported int8 weights, dequantised, are the float ones to half a
// quantisation step.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "nn/float_runner.hpp"
#include "nn/networks/depth_prior.hpp"
#include "nn/networks/encoder.hpp"
#include "nn/networks/expert_runner.hpp"
#include "nn/networks/frame_encoder.hpp"
#include "nn/networks/model_bundle.hpp"
#include "nn/networks/network_runner.hpp"
#include "train/quantise_network.hpp"
#include "train/train_run.hpp"
#include "train/trainer_impl.hpp"
#include "train/training_data.hpp"
#include "uno/tools/synthetic.hpp"

namespace uno::train {
namespace {

namespace fs = std::filesystem;

// Tolerances in steps of the output's quantisation, about twice the worst
// this test measures (depth 1.8 steps; the pose chain 0.3: the expert's
// own rounding plus what the encoder's and the volume's add); the depth
// map's mean error within one step.
constexpr double kDepthWorstSteps = 4.0;
constexpr double kPoseWorstSteps = 1.0;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("uno_export_" + name);
  fs::remove_all(dir);
  return dir;
}

// One short training and its export, shared by the tests of this file.
// .ci/test's train stage runs uno on the model this writes
// (TEST_TMPDIR/uno_export_run/model.unomodel): keep the path.
class Exported : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    source_ = new fs::path(fresh_dir("source"));
    SyntheticConfig config;
    config.profile = MotionProfile::kHandheld;
    config.frames = 10;
    config.width = 128;
    config.height = 96;
    ASSERT_TRUE(write_synthetic_dataset(config, source_->string()).ok());
    TrainOptions o;
    o.sources = {source_->string()};
    o.out_dir = fresh_dir("run").string();
    o.steps = 4;
    o.batch = 2;
    o.threads = 1;
    o.learning_rate = 1e-3;
    o.export_path = (fs::path(o.out_dir) / "model.unomodel").string();
    o.calibration_batches = 3;
    options_ = new TrainOptions(o);
    ASSERT_EQ(run_training(o, nullptr), 0);
  }
  static void TearDownTestSuite() {
    delete source_;
    delete options_;
  }

  // The trainer as the checkpoint left it (float weights).
  static std::unique_ptr<Trainer> trained() {
    TrainerConfig c;
    c.seed = options_->seed;
    c.learning_rate = options_->learning_rate;
    auto t = std::make_unique<Trainer>(c);
    EXPECT_TRUE(t->load(checkpoint_path(options_->out_dir), nullptr));
    return t;
  }

  static nn::ModelBundle& model() {
    static nn::ModelBundle bundle;
    std::ifstream in(options_->export_path, std::ios::binary);
    const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const nn::BundleStatus s = nn::load_model_bundle(bytes, bundle);
    EXPECT_TRUE(s.ok()) << s.status.what << " " << s.network << " " << s.layer;
    return bundle;
  }

  static fs::path* source_;
  static TrainOptions* options_;
};
fs::path* Exported::source_ = nullptr;
TrainOptions* Exported::options_ = nullptr;

// Item 0 of an NCHW tensor in h, w, c order.
std::vector<float> hwc(const torch::Tensor& t) {
  const auto x = t[0].permute({1, 2, 0}).contiguous();
  return {x.data_ptr<float>(), x.data_ptr<float>() + x.numel()};
}

TEST_F(Exported, TheRuntimeLoadsEveryTrainedNetwork) {
  const nn::ModelBundle& m = model();
  EXPECT_EQ(m.learned_experts(), 1);
  for (const auto slot : {nn::BundleSlot::kEncoder, nn::BundleSlot::kPair, nn::BundleSlot::kDepth}) {
    EXPECT_TRUE(m.has(static_cast<std::int32_t>(slot))) << nn::bundle_slot_name(static_cast<std::int32_t>(slot));
  }
  EXPECT_TRUE(m.has(nn::expert_slot(1)));
  // The fixed input quantisations the runtime relies on.
  const nn::NetworkValues encoder = m.values(static_cast<std::int32_t>(nn::BundleSlot::kEncoder));
  EXPECT_EQ(encoder.inputs[nn::networks::kEncoderImageInput], nn::kImageInputQuant);
  EXPECT_EQ(m.values(static_cast<std::int32_t>(nn::BundleSlot::kDepth)).inputs[0], nn::kImageInputQuant);
}

// Every weighted layer of every network, dequantised, against the float
// parameter it came from: half a step of its row's scale (the layouts are
// right, the biases too).
TEST_F(Exported, DequantisedWeightsAreTheFloatOnesToHalfAStep) {
  auto trainer = trained();
  const nn::ModelBundle& m = model();
  int layers = 0;
  trainer->impl().for_each_module([&](const char* name, torch::nn::Module& module) {
    auto& float_net = dynamic_cast<SpecModuleImpl&>(module);
    const std::int32_t slot = nn::bundle_slot(name);
    ASSERT_TRUE(m.has(slot)) << name;
    SpecModuleImpl back(float_net.spec());
    back.load_dequantised(m.graph(slot));
    for (std::size_t i = 0; i < float_net.spec().layer_list().size(); ++i) {
      const auto& a = float_net.layer_parameters(i);
      const auto& b = back.layer_parameters(i);
      for (std::size_t p = 0; p < a.size(); ++p) {
        if (!a[p].defined()) continue;
        const double largest = a[p].abs().max().item<double>();
        // Weights: half a step of max |w| / 127; biases: far finer (int32).
        EXPECT_LE((a[p] - b[p]).abs().max().item<double>(), 0.5 * largest / 127.0 + 1e-7)
            << name << " layer " << float_net.spec().layers[i].name << " parameter " << p;
        ++layers;
      }
    }
  });
  EXPECT_GT(layers, 20);
}

// The depth prior: int8 output within a few of its quantisation steps of
// torch's on a frame of the sequence, and the mean within one step.
TEST_F(Exported, Int8DepthPriorMatchesTheFloatNetwork) {
  auto trainer = trained();
  auto sequences = load_sequences({source_->string()}, DataOptions{});
  ASSERT_TRUE(sequences.ok());
  const SequenceFrames& s = (*sequences)[0];
  const auto image = torch::from_blob(const_cast<float*>(s.depth_images.data()) + 5 * s.depth_width * s.depth_height,
                                      {1, 1, s.depth_height, s.depth_width})
                         .clone();
  torch::NoGradGuard no_grad;
  const std::vector<float> ref = hwc(trainer->impl().depth->forward({image})[0]);
  nn::NetworkRunner depth;
  ASSERT_TRUE(depth
                  .configure(nn::networks::depth_prior_spec(s.depth_height, s.depth_width),
                             model().values(static_cast<std::int32_t>(nn::BundleSlot::kDepth)))
                  .ok());
  nn::quantize(hwc(image), depth.input_desc(0).quant, depth.input(0));
  ASSERT_TRUE(depth.invoke().ok());
  const nn::QuantParams q = depth.output_desc(0).quant;
  double worst = 0.0, sum = 0.0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const double steps = std::abs(nn::dequantize_value(depth.output(0)[i], q) - ref[i]) / q.scale;
    worst = std::max(worst, steps);
    sum += steps;
  }
  std::printf("depth prior: int8 vs float %.2f steps mean, %.2f worst (step %.5f)\n", sum / ref.size(), worst, q.scale);
  EXPECT_LT(worst, kDepthWorstSteps);
  EXPECT_LT(sum / static_cast<double>(ref.size()), 1.0);
}

// Learned expert 1 end to end, int8 encoder -> pair -> expert through the
// runtime's runners, against torch's float chain on the same two frames.
TEST_F(Exported, Int8PoseChainMatchesTheFloatNetworks) {
  auto trainer = trained();
  auto sequences = load_sequences({source_->string()}, DataOptions{});
  ASSERT_TRUE(sequences.ok());
  const SequenceFrames& s = (*sequences)[0];
  const std::int64_t pixels = static_cast<std::int64_t>(s.encoder_width) * s.encoder_height;
  const auto images = torch::from_blob(const_cast<float*>(s.encoder_images.data()) + 4 * pixels,
                                       {2, 1, s.encoder_height, s.encoder_width})
                          .clone();
  torch::NoGradGuard no_grad;
  Trainer::Impl& net = trainer->impl();
  const auto f = net.encoder->forward({images, torch::zeros({2, nn::networks::kGruUnits, 1, 1})})[0];
  const auto volume = net.pair->forward({f.slice(0, 0, 1), f.slice(0, 1, 2)})[0];
  const std::vector<float> ref = hwc(net.expert->forward({volume})[0]);

  const nn::ModelBundle& m = model();
  nn::NetworkRunner encoder;
  ASSERT_TRUE(encoder
                  .configure(nn::networks::encoder_spec(s.encoder_height, s.encoder_width),
                             m.values(static_cast<std::int32_t>(nn::BundleSlot::kEncoder)))
                  .ok());
  std::vector<std::vector<std::int8_t>> features;
  for (std::int64_t i = 0; i < 2; ++i) {
    nn::quantize(hwc(images.slice(0, i, i + 1)), encoder.input_desc(0).quant, encoder.input(0));
    std::ranges::fill(encoder.input(1), std::int8_t{0});
    ASSERT_TRUE(encoder.invoke().ok());
    const auto out = encoder.output(nn::networks::kEncoderFeatureOutput);
    features.emplace_back(out.begin(), out.end());
  }
  const nn::NetworkValues expert = m.values(nn::expert_slot(1));
  const nn::NetworkValues* experts[] = {&expert};
  nn::LearnedExpertRunner runner;
  ASSERT_TRUE(runner
                  .configure(m.values(static_cast<std::int32_t>(nn::BundleSlot::kPair)), experts,
                             encoder.output_desc(nn::networks::kEncoderFeatureOutput))
                  .ok());
  ASSERT_TRUE(runner.correlate(features[0], features[1]).ok());
  const nn::Shape fs = encoder.output_desc(nn::networks::kEncoderFeatureOutput).shape;
  nn::NetworkRunner pose;
  ASSERT_TRUE(pose.configure(nn::networks::pose_expert_spec(1, fs.h, fs.w), expert).ok());
  std::ranges::copy(runner.volume(), pose.input(0).begin());
  ASSERT_TRUE(pose.invoke().ok());
  const nn::QuantParams q = pose.output_desc(0).quant;
  ASSERT_EQ(ref.size(), static_cast<std::size_t>(nn::networks::kPoseOutputs));
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const double got = nn::dequantize_value(pose.output(0)[i], q);
    std::printf("pose output %zu: float %.5f int8 %.5f (%.2f steps of %.5f)\n", i, ref[i], got,
                std::abs(got - ref[i]) / q.scale, q.scale);
    EXPECT_LT(std::abs(got - ref[i]) / q.scale, kPoseWorstSteps) << "output " << i;
  }
}

}  // namespace
}  // namespace uno::train
