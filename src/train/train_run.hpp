// The training loop of uno-train: data, trainer, resume, progress, loss
// curves and checkpoints. Separate from main() so tests run it in-process.
#pragma once

#include <csignal>

#include "train/train_options.hpp"

namespace uno::train {

inline constexpr int kExitInterrupted = 130;

// The run directory's files.
std::string checkpoint_path(const std::string& out_dir);
std::string loss_csv_path(const std::string& out_dir);
std::string loss_svg_path(const std::string& out_dir);
std::string timing_csv_path(const std::string& out_dir);  // step,seconds_per_step, appended

// Runs (or resumes) the training `options` describe and returns the exit
// code; messages go to stderr. `interrupted` (set by a SIGINT handler) is
// polled after every step: the run then writes a checkpoint and returns
// kExitInterrupted.
int run_training(const TrainOptions& options, const volatile std::sig_atomic_t* interrupted);

}  // namespace uno::train
