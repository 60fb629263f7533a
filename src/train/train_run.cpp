#include "train/train_run.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "train/export_model.hpp"
#include "train/loss_log.hpp"
#include "train/moe_log.hpp"
#include "train/progress_bar.hpp"
#include "train/trainer.hpp"

namespace uno::train {
namespace {

// Weight of the newest step in the running time per step (for the ETA).
constexpr double kTimeSmoothing = 0.1;

int report(const Error& e) {
  std::fprintf(stderr, "uno-train: %s\n", e.message.c_str());
  return static_cast<int>(e.code);
}

Status write_logs(const std::string& out_dir, const std::vector<HistoryRow>& history) {
  UNO_TRY(write_loss_csv(loss_csv_path(out_dir), history));
  return write_loss_svg(loss_svg_path(out_dir), history);
}

Status prepare_run_dir(const TrainOptions& o, Trainer& trainer, std::vector<HistoryRow>& history) {
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) return input_error("cannot create run directory '" + o.out_dir + "': " + ec.message());
  const std::string checkpoint = checkpoint_path(o.out_dir);
  if (o.restart || !std::filesystem::exists(checkpoint)) return ok_status();
  UNO_TRY(trainer.load(checkpoint, &history));
  std::fprintf(stderr, "uno-train: resuming from %s at step %lld\n", checkpoint.c_str(),
               static_cast<long long>(trainer.steps_done()));
  return ok_status();
}

void describe(const std::vector<SequenceFrames>& sequences) {
  for (const SequenceFrames& s : sequences) {
    std::fprintf(stderr, "uno-train: %s: %d frames, depth input %dx%d, encoder input %dx%d\n", s.name.c_str(), s.frames,
                 s.depth_width, s.depth_height, s.encoder_width, s.encoder_height);
  }
}

ExportOptions export_options(const TrainOptions& o) {
  ExportOptions e;
  e.path = o.export_path;
  e.batch = o.batch;
  e.calibration_batches = o.calibration_batches;
  e.seed = o.seed;
  e.statistic = o.calibration_percentile ? RangeStatistic::kPercentile : RangeStatistic::kMinMax;
  return e;
}

int fail(ProgressBar& bar, const Error& e) {
  bar.finish();
  return report(e);
}

struct Loop {
  const TrainOptions& o;
  const std::vector<SequenceFrames>& sequences;
  Trainer& trainer;
  std::vector<HistoryRow>& history;
  const volatile std::sig_atomic_t* interrupted;

  int run() {
    ProgressBar bar(o.steps, o.log_every, stderr);
    double seconds_per_step = 0.0;
    for (std::int64_t step = trainer.steps_done() + 1; step <= o.steps; ++step) {
      const auto t0 = std::chrono::steady_clock::now();
      const StepLosses losses = trainer.step(sample_batch(sequences, o.seed, step, o.batch));
      const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      seconds_per_step = seconds_per_step == 0.0 ? dt : (1 - kTimeSmoothing) * seconds_per_step + kTimeSmoothing * dt;
      const bool last = step == o.steps;
      const bool stop = interrupted != nullptr && *interrupted != 0;
      if (step % o.log_every == 0 || last) {
        history.push_back({step, losses});
        auto s = write_logs(o.out_dir, history);
        if (s) s = append_timing(timing_csv_path(o.out_dir), step, seconds_per_step);
        if (s && o.moe.enabled) s = append_moe_log(o.out_dir, step, o.moe.learned_experts, losses.moe);
        if (!s) return fail(bar, s.error());
      }
      bar.update(step, losses.total, seconds_per_step);
      if (step % o.checkpoint_every == 0 || last || stop) {
        if (auto s = trainer.save(checkpoint_path(o.out_dir), history); !s) return fail(bar, s.error());
      }
      if (stop) {
        bar.finish();
        std::fprintf(stderr,
                     "uno-train: interrupted after step %lld; checkpoint written, run the same command to resume\n",
                     static_cast<long long>(step));
        return kExitInterrupted;
      }
    }
    bar.finish();
    return 0;
  }
};

}  // namespace

std::string checkpoint_path(const std::string& out_dir) { return out_dir + "/checkpoint.pt"; }
std::string loss_csv_path(const std::string& out_dir) { return out_dir + "/loss.csv"; }
std::string loss_svg_path(const std::string& out_dir) { return out_dir + "/loss.svg"; }
std::string timing_csv_path(const std::string& out_dir) { return out_dir + "/timing.csv"; }

int run_training(const TrainOptions& o, const volatile std::sig_atomic_t* interrupted) {
  DataOptions data = o.data;
  data.geometric_pairs = data.geometric_pairs || o.moe.enabled;
  auto sequences = load_sequences(o.sources, data);
  if (!sequences) return report(sequences.error());
  describe(*sequences);
  configure_torch(o.threads);
  TrainerConfig config;
  config.seed = o.seed;
  config.learning_rate = o.learning_rate;
  config.moe = o.moe;
  if (config.moe.tau.anneal_steps == 0) config.moe.tau.anneal_steps = o.steps;
  Trainer trainer(config);
  for (std::size_t i = 0; i < sequences->size(); ++i)
    trainer.add_camera(static_cast<int>(i), (*sequences)[i].depth_camera);
  std::vector<HistoryRow> history;
  if (auto s = prepare_run_dir(o, trainer, history); !s) return report(s.error());
  if (trainer.steps_done() >= o.steps) {
    std::fprintf(stderr, "uno-train: %s already holds %lld steps (--steps %lld): nothing to train\n", o.out_dir.c_str(),
                 static_cast<long long>(trainer.steps_done()), static_cast<long long>(o.steps));
  } else if (const int rc = Loop{o, *sequences, trainer, history, interrupted}.run(); rc != 0) {
    return rc;
  }
  if (o.export_path.empty()) return 0;
  const auto s = export_model(trainer, *sequences, export_options(o), stdout);
  return s ? 0 : report(s.error());
}

}  // namespace uno::train
