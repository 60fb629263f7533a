// uno-train end to end on a tiny synthetic sequence written to disk in the
// shared layout: the loss falls (the smoke test), the checkpoint does not
// depend on ground truth (training on a copy without groundtruth.txt gives
// the same bits), and a run resumed from a checkpoint ends with the same
// bits as one that never stopped.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "train/train_run.hpp"
#include "train/trainer.hpp"
#include "train/training_data.hpp"
#include "uno/tools/synthetic.hpp"

namespace uno::train {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 128;
constexpr int kHeight = 96;
constexpr int kFrames = 10;

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("uno_train_" + name);
  fs::remove_all(dir);
  return dir;
}

fs::path tiny_sequence(const std::string& name, MotionProfile profile = MotionProfile::kCar) {
  const fs::path dir = temp_dir(name);
  SyntheticConfig config;
  config.profile = profile;
  config.frames = kFrames;
  config.width = kWidth;
  config.height = kHeight;
  EXPECT_TRUE(write_synthetic_dataset(config, dir.string()).ok());
  return dir;
}

std::string bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TrainOptions small_run(const fs::path& source, const fs::path& out, std::int64_t steps) {
  TrainOptions o;
  o.sources = {source.string()};
  o.out_dir = out.string();
  o.steps = steps;
  o.batch = 2;
  o.checkpoint_every = 2;
  o.log_every = 1;
  o.threads = 1;
  return o;
}

TEST(TrainRun, CheckpointDoesNotDependOnGroundTruth) {
  const fs::path with = tiny_sequence("with_gt");
  const fs::path without = temp_dir("without_gt");
  fs::copy(with, without, fs::copy_options::recursive);
  ASSERT_TRUE(fs::exists(with / "groundtruth.txt"));
  ASSERT_TRUE(fs::remove(without / "groundtruth.txt"));
  const fs::path out_a = temp_dir("run_with_gt");
  const fs::path out_b = temp_dir("run_without_gt");
  ASSERT_EQ(run_training(small_run(with, out_a, 3), nullptr), 0);
  ASSERT_EQ(run_training(small_run(without, out_b, 3), nullptr), 0);
  const std::string a = bytes_of(checkpoint_path(out_a.string()));
  EXPECT_GT(a.size(), 10000u);
  // EXPECT_TRUE, not EXPECT_EQ: a failure should not print megabytes.
  EXPECT_TRUE(a == bytes_of(checkpoint_path(out_b.string())));
  // The training did something: the parameters moved from their initialisation.
  const fs::path out_c = temp_dir("run_one_step");
  ASSERT_EQ(run_training(small_run(with, out_c, 1), nullptr), 0);
  EXPECT_FALSE(a == bytes_of(checkpoint_path(out_c.string())));
}

TEST(TrainRun, ResumedRunEndsWithTheSameBits) {
  const fs::path source = tiny_sequence("resume_source");
  const fs::path straight = temp_dir("straight");
  const fs::path resumed = temp_dir("resumed");
  ASSERT_EQ(run_training(small_run(source, straight, 4), nullptr), 0);
  // Interrupted after its first step (the flag is up from the start), then resumed.
  const volatile std::sig_atomic_t stop = 1;
  ASSERT_EQ(run_training(small_run(source, resumed, 4), &stop), kExitInterrupted);
  ASSERT_EQ(run_training(small_run(source, resumed, 4), nullptr), 0);
  EXPECT_TRUE(bytes_of(checkpoint_path(straight.string())) == bytes_of(checkpoint_path(resumed.string())));
  EXPECT_EQ(bytes_of(loss_csv_path(straight.string())), bytes_of(loss_csv_path(resumed.string())));
  EXPECT_NE(bytes_of(loss_svg_path(resumed.string())).find("<polyline"), std::string::npos);
}

TEST(TrainRun, BadSourcesAreClearErrors) {
  TrainOptions o = small_run("/nonexistent/sequence", temp_dir("bad"), 1);
  EXPECT_EQ(run_training(o, nullptr), 3);
  o.sources = {"synthetic:boat"};
  EXPECT_EQ(run_training(o, nullptr), 2);
  const char* argv[] = {"uno-train", "--steps", "zero", "x"};
  const auto parsed = parse_train_options(4, argv);
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.error().code, ErrorCode::kUsage);
}

// The smoke test (label train): a few dozen steps on a tiny sequence, the
// loss on a fixed batch must fall.
TEST(TrainSmoke, LossFallsOnATinySyntheticSequence) {
  const fs::path source = tiny_sequence("smoke", MotionProfile::kHandheld);
  configure_torch(1);
  auto sequences = load_sequences({source.string()}, DataOptions{});
  ASSERT_TRUE(sequences.ok());
  // A larger step than the default 1e-4 so that a few dozen steps show the fall.
  TrainerConfig config;
  config.learning_rate = 1e-3;
  Trainer trainer(config);
  trainer.add_camera(0, (*sequences)[0].depth_camera);
  const TripletBatch probe = sample_batch(*sequences, 99, 0, 4);
  const StepLosses before = trainer.evaluate(probe);
  constexpr int kSteps = 40;
  for (int step = 1; step <= kSteps; ++step) (void)trainer.step(sample_batch(*sequences, 1, step, 4));
  const StepLosses after = trainer.evaluate(probe);
  std::printf("smoke: total %.5f -> %.5f, photometric %.5f -> %.5f, geometric %.5f -> %.5f after %d steps\n",
              before.total, after.total, before.photometric, after.photometric, before.geometric, after.geometric,
              kSteps);
  // In a few dozen steps the fall is mostly the depths' consistency (geometric
  // term): the photometric term needs hundreds of steps (README of the run).
  EXPECT_LT(after.total, 0.97 * before.total);
  EXPECT_LT(after.geometric, 0.8 * before.geometric);
}

}  // namespace
}  // namespace uno::train
