// Export: a trained checkpoint's float networks -> the runtime's model file
// (format version 2, nn::write_model_bundle), by post-training
// quantisation calibrated on training frames (calibration.hpp,
// quantise_network.hpp), then the file read back with the runtime's loader
// and its int8 networks measured against the float ones on held frames
// (quant_report.hpp).
//
// The calibration batches are the trainer's own batches (sample_batch with
// a seed of their own), run through the trainer's own forward pass, so
// every network sees exactly the inputs training gives it. The held
// batches are drawn with another seed; on a short sequence they may share
// frames with the calibration.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "train/calibration.hpp"
#include "train/trainer.hpp"
#include "train/training_data.hpp"
#include "uno/result.hpp"

namespace uno::train {

struct ExportOptions {
  std::string path;  // the model file (.unomodel)
  int batch = 4;     // triplets per calibration / held batch
  int calibration_batches = 16;
  int held_batches = 4;
  std::uint64_t seed = 1;
  // The extremes: on the smoke sequence and on tartanair_P000_189 the
  // 99.99 % quantiles gave the same relative RMS error per layer but
  // clipped outliers by up to 30-45 steps and a worse depth (worst pixel
  // 0.39 % against 0.10 %); these small ReLU networks have no heavy tails
  // to cut (src/train/README.md).
  RangeStatistic statistic = RangeStatistic::kMinMax;
};

// Quantises every network `trainer` holds, writes `o.path` (to a temporary
// name, renamed), loads it back and prints the report to `report`.
Status export_model(Trainer& trainer, const std::vector<SequenceFrames>& sequences, const ExportOptions& o,
                    std::FILE* report);

}  // namespace uno::train
