#include "cli/run_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "cli/args.hpp"
#include "cli/camera_source.hpp"
#include "cli/expert_plot.hpp"
#include "cli/source_factory.hpp"
#include "pipeline/pipeline.hpp"
#ifdef UNO_HAVE_REALTIME
#include "realtime/linux_realtime.hpp"
#endif
#include "io/depth_folder_prior.hpp"
#include "uno/model.hpp"
#include "uno/no_depth_prior.hpp"
#include "uno/odometry.hpp"
#include "uno/tools/eval.hpp"
#include "uno/tools/odometry_config_io.hpp"
#include "uno/tools/trajectory_io.hpp"

namespace uno::cli {
namespace {

const std::vector<OptionSpec> kRunOptions = with_camera_options({
    {"--calib", true}, {"--out", true}, {"--format", true}, {"--max-frames", true}, {"--threads", true},
    {"--config", true}, {"--quiet", false}, {"--stats", false}, {"--realtime", false}, {"--depth-prior", true},
    {"--model", true}, {"--experts", true}, {"--learned-experts", true}, {"--expert-plot", true},
});

// Ground truth in TUM files is sampled at the frame times; 20 ms matches
// `uno eval`'s default association window.
constexpr TimeNs kEvalMaxDtNs = 20'000'000;

// Forwards estimates to the optional trajectory file and keeps them in
// memory for the end-of-run evaluation.
class RunSink final : public PoseSink {
 public:
  RunSink(std::unique_ptr<TrajectoryFileSink> file, std::size_t expected_frames) : file_(std::move(file)) {
    trajectory_.reserve(expected_frames);
  }
  Status write(const PoseEstimate& estimate) override {
    if (!estimate.has_pose()) return ok_status();
    trajectory_.push_back({estimate.t_ns, estimate.T_world_cam});
    return file_ ? file_->write(estimate) : ok_status();
  }
  Status flush() override { return file_ ? file_->flush() : ok_status(); }
  const Trajectory& trajectory() const { return trajectory_; }

 private:
  std::unique_ptr<TrajectoryFileSink> file_;
  Trajectory trajectory_;
};

int fail(std::FILE* err, const Error& error) {
  std::fprintf(err, "uno run: %s\n", error.message.c_str());
  return static_cast<int>(error.code);
}

struct RunOptions {
  std::string source;
  SourceOptions source_options;
  std::string out_path;
  TrajectoryFormat format = TrajectoryFormat::kTum;
  std::optional<std::uint64_t> max_frames;
  OdometryConfig config;
  std::string depth_prior_dir;  // empty: no prior
  std::string model_path;       // empty: the embedded default model, if the build has one
  std::string expert_plot_path;  // empty: no plot
  bool quiet = false;
  bool stats = false;  // the full per-stage latency table
  bool realtime = false;  // SCHED_FIFO, affinity, mlockall (platform/realtime), soft-failing
};

Result<RunOptions> parse_run_options(int argc, const char* const* argv) {
  auto parsed = parse_args(argc, argv, 1, kRunOptions);
  if (!parsed) return parsed.error();
  RunOptions options;
  if (parsed->positional.size() > 1) return usage_error("run takes at most one SOURCE, got " + std::to_string(parsed->positional.size()));
  if (!parsed->positional.empty()) options.source = parsed->positional[0];
  options.source_options.calib_path = parsed->get("--calib").value_or("");
  read_camera_options(*parsed, options.source_options);
  options.out_path = parsed->get("--out").value_or("");
  options.quiet = parsed->has("--quiet");
  options.stats = parsed->has("--stats");
  options.realtime = parsed->has("--realtime");
  options.depth_prior_dir = parsed->get("--depth-prior").value_or("");
  options.model_path = parsed->get("--model").value_or("");
  options.expert_plot_path = parsed->get("--expert-plot").value_or("");
  if (auto f = parsed->get("--format")) {
    auto format = parse_trajectory_format(*f);
    if (!format) return format.error();
    options.format = *format;
  }
  if (auto config_path = parsed->get("--config")) {
    auto config = load_odometry_config(*config_path);
    if (!config) return config.error();
    options.config = *config;
  }
  if (auto n = parsed->get("--max-frames")) {
    auto count = parse_count("--max-frames", *n);
    if (!count) return count.error();
    options.max_frames = static_cast<std::uint64_t>(*count);
  }
  if (auto n = parsed->get("--threads")) {
    auto count = parse_count("--threads", *n);
    if (!count) return count.error();
    if (*count < 1) return usage_error("option '--threads' must be at least 1");
    options.config.threads = static_cast<int>(*count);
  }
  if (auto mode = parsed->get("--experts")) UNO_TRY(parse_expert_mode(*mode, &options.config.experts));
  if (auto n = parsed->get("--learned-experts")) {
    auto count = parse_count("--learned-experts", *n);
    if (!count) return count.error();
    if (*count < 1 || *count > kMaxExperts - 1) return usage_error("option '--learned-experts' must be in 1 .. 8");
    options.config.learned_experts = static_cast<int>(*count);
  }
  return options;
}

void print_progress(std::FILE* err, std::uint64_t frame, std::optional<std::uint64_t> total, const OdometryStats& s) {
  if (total) {
    std::fprintf(err, "\r  frame %llu/%llu  pose %llu  none %llu  kf %llu ", static_cast<unsigned long long>(frame),
                 static_cast<unsigned long long>(*total), static_cast<unsigned long long>(s.with_pose),
                 static_cast<unsigned long long>(s.without_pose), static_cast<unsigned long long>(s.keyframes));
  } else {
    std::fprintf(err, "\r  frame %llu  pose %llu ", static_cast<unsigned long long>(frame),
                 static_cast<unsigned long long>(s.with_pose));
  }
  std::fflush(err);
}

// The VO stage: the Odometry facade, and the progress line (printed from
// the VO thread: it is the one that knows the odometry's counters).
class OdometryStage final : public pipeline::FrameProcessor {
 public:
  OdometryStage(Odometry& odometry, std::FILE* progress, std::optional<std::uint64_t> total)
      : odometry_(odometry), progress_(progress), total_(total) {}
  Status process(const Frame& frame, PoseSink& sink) override {
    UNO_TRY(odometry_.process(frame, sink));
    if (progress_ != nullptr) print_progress(progress_, odometry_.stats().frames, total_, odometry_.stats());
    return ok_status();
  }
  Status finish(PoseSink& sink) override { return odometry_.finish(sink); }

 private:
  Odometry& odometry_;
  std::FILE* progress_;
  std::optional<std::uint64_t> total_;
};

void print_pipeline(std::FILE* out, const pipeline::PipelineReport& report) {
  std::fprintf(out, "pipeline: %d thread%s (%s), %llu frames dropped; %s\n", report.threads, report.threads == 1 ? "" : "s",
               report.mode == SourceMode::kLive ? "live" : "replay", static_cast<unsigned long long>(report.frames_dropped),
               pipeline::latency_summary_line(report.latency).c_str());
}

void print_evaluation(std::FILE* out, const Trajectory& estimate, const Trajectory& groundtruth) {
  const PosePairs pairs = associate_by_time(estimate, groundtruth, kEvalMaxDtNs);
  auto ate = compute_ate(pairs, /*with_scale=*/true);
  if (!ate) {
    std::fprintf(out, "ATE n/a: %s\n", ate.error().message.c_str());
    return;
  }
  std::fprintf(out, "%s\n", ate_summary_line(*ate, /*with_scale=*/true).c_str());
}

// Everything one run needs, opened before the first frame so that a bad
// source, prior folder, output path or configuration fails up front.
struct RunSession {
  OpenedSource opened;
  std::optional<std::uint64_t> total;       // frames the run will read, if known
  std::unique_ptr<DepthPrior> depth_prior;  // NoDepthPrior without --depth-prior
  // --realtime: serves the pipeline's stage threads and the Odometry's
  // back-end thread; declared before the Odometry, so it outlives it.
  std::unique_ptr<StageThreadHook> realtime;
  std::unique_ptr<Model> model;  // --model or the embedded default; outlives the Odometry
  std::unique_ptr<Odometry> odometry;
  std::unique_ptr<RunSink> sink;
};

Result<RunSession> open_session(const RunOptions& options, std::FILE* err) {
  RunSession session;
#ifdef UNO_HAVE_REALTIME
  if (options.realtime) session.realtime = std::make_unique<platform::LinuxRealtime>(err);
#else
  (void)err;
#endif
  auto model = options.model_path.empty() ? Model::embedded() : Model::load(options.model_path);
  if (!model) return model.error();
  session.model = std::move(*model);
  auto opened = open_source(options.source, options.source_options);
  if (!opened) return opened.error();
  session.opened = std::move(*opened);
  const FrameSource& source = *session.opened.source;
  session.total = options.max_frames ? std::min(*options.max_frames, source.frame_count().value_or(*options.max_frames))
                                     : source.frame_count();
  session.depth_prior = std::make_unique<NoDepthPrior>();
  if (!options.depth_prior_dir.empty()) {
    auto folder = io::DepthFolderPrior::open(options.depth_prior_dir, source.camera().width(), source.camera().height(),
                                             session.total);
    if (!folder) return folder.error();
    session.depth_prior = std::move(*folder);
  }
  std::unique_ptr<TrajectoryFileSink> file;
  if (!options.out_path.empty()) {
    auto sink = TrajectoryFileSink::open(options.out_path, options.format);
    if (!sink) return sink.error();
    file = std::move(*sink);
  }
  // No folder: a null prior, so the odometry runs exactly as without the option.
  auto odometry = Odometry::create(source.camera(), options.config,
                                   options.depth_prior_dir.empty() ? nullptr : session.depth_prior.get(),
                                   session.realtime.get(), session.model.get());
  if (!odometry) return odometry.error();
  session.odometry = std::move(*odometry);
  session.sink = std::make_unique<RunSink>(std::move(file), session.total.value_or(0));
  return session;
}

struct TimedReport {
  pipeline::PipelineReport report;
  double elapsed_ms = 0;
};

// The frames through the pipeline, with the progress line on a terminal.
Result<TimedReport> run_session(RunSession& session, const RunOptions& options, std::FILE* err) {
  const bool progress = !options.quiet && isatty(fileno(err));
  const auto start = std::chrono::steady_clock::now();
  OdometryStage stage(*session.odometry, progress ? err : nullptr, session.total);
  pipeline::PipelineOptions pipeline_options{options.config.threads, session.total};
  pipeline_options.stage_hook = session.realtime.get();
#ifndef UNO_HAVE_REALTIME
  if (options.realtime) std::fprintf(err, "uno run: warning: --realtime is not available on this platform; ignored\n");
#endif
  auto report = pipeline::run_pipeline(*session.opened.source, stage, *session.sink, pipeline_options);
  if (!report) return report.error();
  if (progress) std::fprintf(err, "\n");
  return TimedReport{std::move(*report), std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count()};
}

void print_summary(std::FILE* out, const RunSession& session, const RunOptions& options, const TimedReport& timed) {
  const pipeline::PipelineReport& report = timed.report;
  const std::uint64_t frames = report.frames_processed;
  const OdometryStats& stats = session.odometry->stats();
  std::fprintf(out, "frames %llu  with pose %llu  without pose %llu  keyframes %llu  re-initialisations %llu  %.2f ms/frame\n",
               static_cast<unsigned long long>(stats.frames), static_cast<unsigned long long>(stats.with_pose),
               static_cast<unsigned long long>(stats.without_pose), static_cast<unsigned long long>(stats.keyframes),
               static_cast<unsigned long long>(stats.reinitialisations),
               frames > 0 ? timed.elapsed_ms / static_cast<double>(frames) : 0.0);
  if (!options.quiet) std::fprintf(out, "%s\n", session.odometry->summary().c_str());
  if (!options.quiet || report.frames_dropped > 0) print_pipeline(out, report);
  if (options.stats) std::fputs(pipeline::latency_table(report.latency).c_str(), out);
  if (!options.quiet) std::fprintf(out, "depth prior: %s\n", session.depth_prior->describe().c_str());
  if (session.model && !options.quiet) {
    std::fprintf(out, "model: %s, experts: %s\n", session.model->describe().c_str(), to_string(options.config.experts));
  }
  const ExpertUsage& usage = session.odometry->expert_usage();
  if (usage.pairs() > 0 && !options.quiet) std::fputs(usage.summary().c_str(), out);
  const Trajectory& estimate = session.sink->trajectory();
  if (session.opened.groundtruth && !estimate.empty()) print_evaluation(out, estimate, *session.opened.groundtruth);
}

}  // namespace

int run_command(int argc, const char* const* argv, std::FILE* out, std::FILE* err) {
  auto options = parse_run_options(argc, argv);
  if (!options) return fail(err, options.error());
  auto session = open_session(*options, err);
  if (!session) return fail(err, session.error());
  const FrameSource& source = *session->opened.source;
  if (!session->opened.warning.empty()) std::fprintf(err, "uno run: warning: %s\n", session->opened.warning.c_str());
  if (!options->quiet) std::fprintf(out, "source: %s\ncamera: %s\n", source.describe().c_str(), source.camera().describe().c_str());
  auto timed = run_session(*session, *options, err);
  if (!timed) return fail(err, timed.error());
  print_summary(out, *session, *options, *timed);
  if (!options->expert_plot_path.empty()) {
    if (Status s = write_expert_plot(session->odometry->expert_usage(), options->expert_plot_path); !s) {
      return fail(err, s.error());
    }
  }
  // The run ends cleanly on an input failure (the trajectory so far is
  // written); the exit code still says what went wrong.
  if (timed->report.input_failure) return fail(err, *timed->report.input_failure);
  return 0;
}

}  // namespace uno::cli
