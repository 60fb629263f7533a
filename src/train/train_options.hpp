// The command line of uno-train.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "train/trainer.hpp"
#include "train/training_data.hpp"
#include "uno/result.hpp"

namespace uno::train {

struct TrainOptions {
  std::vector<std::string> sources;
  std::string out_dir = "uno-train-run";
  std::int64_t steps = 2000;
  int batch = 4;
  double learning_rate = 1e-4;
  std::uint64_t seed = 1;
  DataOptions data;
  MoeConfig moe;  // --moe; tau.anneal_steps 0 = --steps
  std::int64_t checkpoint_every = 100;
  std::int64_t log_every = 10;
  int threads = 0;  // 0: torch's default
  std::string export_path;  // --export: write the model file after training
  int calibration_batches = 16;
  bool calibration_percentile = false;  // the 99.99 % quantiles instead of the extremes
  bool restart = false;
  bool help = false;
};

Result<TrainOptions> parse_train_options(int argc, const char* const* argv);
const char* train_usage();

}  // namespace uno::train
