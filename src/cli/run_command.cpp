#include "cli/run_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "cli/camera_height_scale.hpp"
#include "cli/expert_plot.hpp"
#include "cli/foxglove_output.hpp"
#include "cli/mavlink_output.hpp"
#include "cli/run_options.hpp"
#include "cli/run_report.hpp"
#include "cli/source_factory.hpp"
#include "cli/stop_signal.hpp"
#include "pipeline/pipeline.hpp"
#ifdef UNO_HAVE_REALTIME
#include "realtime/linux_realtime.hpp"
#endif
#include "io/depth_folder_prior.hpp"
#include "io/mcap_pose_sink.hpp"
#include "io/partial_output.hpp"
#include "uno/learned_depth_prior.hpp"
#include "uno/model.hpp"
#include "uno/no_depth_prior.hpp"
#include "uno/odometry.hpp"
#include "uno/tools/trajectory_io.hpp"

namespace uno::cli {
namespace {

// Makes estimates metric when a scale source is given (--camera-height),
// forwards them to the optional trajectory file and MAVLink link, and keeps
// them in memory for the end-of-run evaluation.
class RunSink final : public PoseSink {
 public:
  // file: a trajectory file (TUM, KITTI: poses only) or an MCAP file (every frame).
  // groundtruth_frames: the frames of a source with ground truth (nullopt:
  // none), the only runs that evaluate and so keep their poses. Those are
  // datasets and synthetic sequences, counted by their real index: memory
  // never follows a count the user or a file header claims (--max-frames,
  // a replay log's frame count, an endless camera).
  RunSink(std::unique_ptr<PoseSink> file, std::optional<std::uint64_t> groundtruth_frames)
      : file_(std::move(file)), keep_poses_(groundtruth_frames.has_value()) {
    if (groundtruth_frames) trajectory_.reserve(*groundtruth_frames);
  }
  void set_scale(double camera_height_m) { scale_.emplace(camera_height_m); }
  void set_mavlink(PoseSink* mavlink) { mavlink_ = mavlink; }
  void set_live_view(PoseSink* live_view) { live_view_ = live_view; }
  Status write(const PoseEstimate& raw) override {
    const PoseEstimate estimate = scale_ ? scale_->apply(raw) : raw;
    if (mavlink_ != nullptr) UNO_TRY(mavlink_->write(estimate));
    if (live_view_ != nullptr) UNO_TRY(live_view_->write(estimate));
    if (file_) UNO_TRY(file_->write(estimate));
    if (keep_poses_ && estimate.has_pose()) trajectory_.push_back({estimate.t_ns, estimate.T_world_cam});
    return ok_status();
  }
  Status flush() override {
    if (mavlink_ != nullptr) UNO_TRY(mavlink_->flush());
    if (live_view_ != nullptr) UNO_TRY(live_view_->flush());
    return file_ ? file_->flush() : ok_status();
  }
  const Trajectory& trajectory() const { return trajectory_; }
  const std::optional<CameraHeightScale>& scale() const { return scale_; }
  // Closes the output file (the run is over): it can then be renamed.
  void close_file() { file_.reset(); }

 private:
  std::unique_ptr<PoseSink> file_;
  bool keep_poses_;
  std::optional<CameraHeightScale> scale_;
  PoseSink* mavlink_ = nullptr;    // not owned (RunSession::mavlink)
  PoseSink* live_view_ = nullptr;  // not owned (RunSession::foxglove)
  Trajectory trajectory_;
};

int fail(std::FILE* err, const Error& error) {
  std::fprintf(err, "uno run: %s\n", error.message.c_str());
  return static_cast<int>(error.code);
}

// A run that failed mid-way: OUT keeps its old content, the poses of this
// run stay in OUT.partial, and the message says so.
int fail_keeping_partial(std::FILE* err, const Error& error, const std::string& out_path) {
  const int code = fail(err, error);
  if (!out_path.empty()) std::fprintf(err, "uno run: %s\n", io::partial_kept_note(out_path, "the poses").c_str());
  return code;
}

// The VO stage: the Odometry facade, the progress line (printed from the
// VO thread: it is the one that knows the odometry's counters) and the
// frame copies of the live view and the MCAP file (the frame and its
// tracks are there only now).
class OdometryStage final : public pipeline::FrameProcessor {
 public:
  OdometryStage(Odometry& odometry, std::FILE* progress, std::optional<std::uint64_t> total, FoxgloveOutput* live_view,
                io::McapPoseSink* recording)
      : odometry_(odometry), progress_(progress), total_(total), live_view_(live_view), recording_(recording) {}
  Status process(const Frame& frame, PoseSink& sink) override {
    UNO_TRY(odometry_.process(frame, sink));
    if (live_view_ != nullptr) live_view_->offer_frame(frame, odometry_);
    if (recording_ != nullptr) recording_->offer_frame(frame, odometry_);
    if (progress_ != nullptr) print_progress(progress_, odometry_.stats().frames, total_, odometry_.stats());
    return ok_status();
  }
  // The frames still pending go out here: the last progress line then has
  // the summary's counts.
  Status finish(PoseSink& sink) override {
    UNO_TRY(odometry_.finish(sink));
    if (progress_ != nullptr) print_progress(progress_, odometry_.stats().frames, total_, odometry_.stats());
    return ok_status();
  }

 private:
  Odometry& odometry_;
  std::FILE* progress_;
  std::optional<std::uint64_t> total_;
  FoxgloveOutput* live_view_;    // not owned; may be nullptr
  io::McapPoseSink* recording_;  // not owned; may be nullptr
};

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
  std::unique_ptr<MavlinkOutput> mavlink;    // --mavlink; declared before the sink that writes to it
  std::unique_ptr<FoxgloveOutput> foxglove;  // --foxglove; likewise
  std::unique_ptr<RunSink> sink;
  io::McapPoseSink* mcap = nullptr;  // --out RUN.mcap: the sink's file (owned by it), for the frame copies
  std::string mcap_summary;          // what it wrote, kept when the file is closed
};

// A model with the pose networks drives the odometry's experts; one with
// only a depth network (uno-train-depth's) serves --depth-prior learned and
// leaves the odometry geometric, as without a model.
const Model* pose_model(const RunSession& session) {
  return session.model && session.model->has("encoder") ? session.model.get() : nullptr;
}

constexpr const char* kNoPrior = "none";
constexpr const char* kLearnedPrior = "learned";

bool has_depth_prior(const RunOptions& options) {
  return !options.depth_prior_dir.empty() && options.depth_prior_dir != kNoPrior;
}

// --depth-prior: none (the default), learned (the model's depth network) or a folder of depth maps.
Status open_depth_prior(const RunOptions& options, RunSession& session) {
  session.depth_prior = std::make_unique<NoDepthPrior>();
  if (!has_depth_prior(options)) return ok_status();
  const FrameSource& source = *session.opened.source;
  if (options.depth_prior_dir == kLearnedPrior) {
    if (!session.model) return usage_error("--depth-prior learned needs a model with a depth network (--model FILE)");
    auto learned = LearnedDepthPrior::create(*session.model, source.camera().width(), source.camera().height());
    if (!learned) return learned.error();
    session.depth_prior = std::move(*learned);
    return ok_status();
  }
  auto folder = io::DepthFolderPrior::open(options.depth_prior_dir, source.camera().width(), source.camera().height(),
                                           session.total);
  if (!folder) return folder.error();
  session.depth_prior = std::move(*folder);
  return ok_status();
}

// --out: MCAP by its suffix, else TUM / KITTI text; none without --out.
// Written as OUT.partial, renamed onto OUT when the run completes
// (io/partial_output.hpp).
// An MCAP file is also left in *mcap (it takes the frame copies).
Result<std::unique_ptr<PoseSink>> open_output_file(const RunOptions& options, const CameraIntrinsics& camera,
                                                   io::McapPoseSink** mcap) {
  const std::string staged = io::partial_path(options.out_path);
  if (io::is_mcap_path(options.out_path)) {
    auto sink = io::McapPoseSink::open(staged, camera);
    if (!sink) {
      std::remove(staged.c_str());  // a run that cannot start leaves nothing behind
      return sink.error();
    }
    *mcap = sink->get();
    return std::unique_ptr<PoseSink>(std::move(*sink));
  }
  if (options.out_path.empty()) return std::unique_ptr<PoseSink>();
  auto sink = TrajectoryFileSink::open(staged, options.format);
  if (!sink) return sink.error();
  return std::unique_ptr<PoseSink>(std::move(*sink));
}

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
  UNO_TRY(open_depth_prior(options, session));
  // No prior: a null one, so the odometry runs exactly as without the option.
  auto odometry = Odometry::create(source.camera(), options.config,
                                   has_depth_prior(options) ? session.depth_prior.get() : nullptr,
                                   session.realtime.get(), pose_model(session));
  if (!odometry) return odometry.error();
  session.odometry = std::move(*odometry);
  if (!options.mavlink.link.empty()) {
    auto mavlink = open_mavlink_output(options.mavlink);
    if (!mavlink) return mavlink.error();
    session.mavlink = std::move(*mavlink);
  }
  if (!options.foxglove.listen.empty()) {
    auto foxglove = open_foxglove_output(options.foxglove, source.camera().intrinsics());
    if (!foxglove) return foxglove.error();
    session.foxglove = std::move(*foxglove);
  }
  // The output file is opened last: a run that cannot start leaves no
  // OUT.partial behind (and OUT is only ever replaced by a complete run).
  auto file = open_output_file(options, source.camera().intrinsics(), &session.mcap);
  if (!file) return file.error();
  const std::optional<std::uint64_t> groundtruth_frames = session.opened.groundtruth
                                                              ? std::optional<std::uint64_t>(session.total.value_or(0))
                                                              : std::nullopt;
  session.sink = std::make_unique<RunSink>(std::move(*file), groundtruth_frames);
  if (options.camera_height_m) session.sink->set_scale(*options.camera_height_m);
  if (session.mavlink) session.sink->set_mavlink(&session.mavlink->sink());
  if (session.foxglove) session.sink->set_live_view(&session.foxglove->sink());
  return session;
}

struct TimedReport {
  pipeline::PipelineReport report;
  double elapsed_ms = 0;
};

// The frames through the pipeline, with the progress line on a terminal.
Result<TimedReport> run_session(RunSession& session, const RunOptions& options, const StopSignal& stop,
                                std::FILE* err) {
  const bool progress = !options.quiet && isatty(fileno(err));
  const auto start = std::chrono::steady_clock::now();
  OdometryStage stage(*session.odometry, progress ? err : nullptr, session.total, session.foxglove.get(), session.mcap);
  pipeline::PipelineOptions pipeline_options{options.config.threads, session.total};
  pipeline_options.stage_hook = session.realtime.get();
  pipeline_options.stop_requested = stop.flag();
#ifndef UNO_HAVE_REALTIME
  if (options.realtime) std::fprintf(err, "uno run: warning: --realtime is not available on this platform; ignored\n");
#endif
  auto report = pipeline::run_pipeline(*session.opened.source, stage, *session.sink, pipeline_options);
  if (!report) return report.error();
  if (progress) std::fprintf(err, "\n");
  return TimedReport{std::move(*report),
                     std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count()};
}

void print_summary(std::FILE* out, const RunSession& session, const RunOptions& options, const TimedReport& timed) {
  const pipeline::PipelineReport& report = timed.report;
  const std::uint64_t frames = report.frames_processed;
  const OdometryStats& stats = session.odometry->stats();
  std::fprintf(out, "%s  re-initialisations %llu  %.2f ms/frame\n", pose_counts_line(stats).c_str(),
               static_cast<unsigned long long>(stats.reinitialisations),
               frames > 0 ? timed.elapsed_ms / static_cast<double>(frames) : 0.0);
  if (!options.quiet) std::fprintf(out, "%s\n", session.odometry->summary().c_str());
  print_skipped_frames(out, *session.opened.source);
  if (!options.quiet || report.frames_dropped > 0) print_pipeline(out, report);
  if (options.stats) {
    std::fputs(pipeline::latency_table(report.latency).c_str(), out);
    std::fputs(stage_profile_table(session.odometry->stage_profile(), stats.frames).c_str(), out);
  }
  if (!options.quiet) std::fprintf(out, "depth prior: %s\n", session.depth_prior->describe().c_str());
  if (session.model && !options.quiet) {
    const ExpertMode experts = pose_model(session) != nullptr ? options.config.experts : ExpertMode::kGeometric;
    std::fprintf(out, "model: %s, experts: %s\n", session.model->describe().c_str(), to_string(experts));
  }
  const ExpertUsage& usage = session.odometry->expert_usage();
  if (usage.pairs() > 0 && !options.quiet) std::fputs(usage.summary().c_str(), out);
  if (const auto& scale = session.sink->scale()) print_scale(out, *scale);
  if (session.mavlink) std::fprintf(out, "mavlink: %s\n", session.mavlink->summary().c_str());
  if (session.foxglove) std::fprintf(out, "foxglove: %s\n", session.foxglove->summary().c_str());
  if (!session.mcap_summary.empty()) std::fprintf(out, "mcap: %s\n", session.mcap_summary.c_str());
  const Trajectory& estimate = session.sink->trajectory();
  if (session.opened.groundtruth && !estimate.empty()) {
    print_evaluation(out, estimate, *session.opened.groundtruth, session.sink->scale().has_value());
  }
}

}  // namespace

int run_command(int argc, const char* const* argv, std::FILE* out, std::FILE* err) {
  auto options = parse_run_options(argc, argv);
  if (!options) return fail(err, options.error());
  auto session = open_session(*options, err);
  if (!session) return fail(err, session.error());
  const FrameSource& source = *session->opened.source;
  if (!session->opened.warning.empty()) std::fprintf(err, "uno run: warning: %s\n", session->opened.warning.c_str());
  if (!options->quiet)
    std::fprintf(out, "source: %s\ncamera: %s\n", source.describe().c_str(), source.camera().describe().c_str());
  if (session->foxglove) {
    std::fprintf(err, "uno run: Foxglove live view on %s%s\n", session->foxglove->url().c_str(),
                 options->foxglove.wait_client ? " (waiting for a client to subscribe to /uno/pose)" : "");
    std::fflush(err);
    if (options->foxglove.wait_client) session->foxglove->wait_for_client();
  }
  const StopSignal stop;  // Ctrl-C: the run ends as at the stream's end, with exit 130
  auto timed = run_session(*session, *options, stop, err);
  if (session->mcap != nullptr) session->mcap_summary = session->mcap->summary();
  session->sink->close_file();
  session->mcap = nullptr;  // closed with the file
  if (!timed) return fail_keeping_partial(err, timed.error(), options->out_path);
  // An input failure (a cut-short log, a camera lost) ends the run cleanly:
  // its trajectory is complete up to the failure and becomes OUT.
  if (!options->out_path.empty()) {
    if (Status s = io::publish_partial(options->out_path); !s) return fail(err, s.error());
  }
  print_summary(out, *session, *options, *timed);
  warn_predicted_share(err, session->odometry->stats());
  warn_if_never_initialised(err, session->odometry->stats());
  if (!options->expert_plot_path.empty()) {
    if (Status s = write_expert_plot(session->odometry->expert_usage(), options->expert_plot_path); !s) {
      return fail(err, s.error());
    }
  }
  if (timed->report.stopped) {
    std::fprintf(err, "uno run: interrupted after %llu frames\n",
                 static_cast<unsigned long long>(timed->report.frames_processed));
    return kInterruptedExitCode;
  }
  // The run ends cleanly on an input failure (the trajectory so far is
  // written); the exit code still says what went wrong.
  if (timed->report.input_failure) return fail(err, *timed->report.input_failure);
  return 0;
}

}  // namespace uno::cli
