// The staged pipeline with test doubles: replay delivers every frame, in
// order, with its own pixels, whatever the thread count; live drops the
// oldest frames when VO is behind and counts them; failures of any stage
// stop the run without a deadlock. Run under ThreadSanitizer by .ci/test.
#include "pipeline/pipeline.hpp"

#include <atomic>
#include <cstdint>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "pipeline/pipeline_capacity.hpp"
#include "pipeline_doubles.hpp"

namespace uno::pipeline {
namespace {

using test::CheckingProcessor;
using test::CheckingProcessorOptions;
using test::PatternSource;
using test::PatternSourceOptions;
using test::RecordingSink;

std::vector<std::uint64_t> iota_indices(std::uint64_t n) {
  std::vector<std::uint64_t> v(n);
  std::iota(v.begin(), v.end(), 0);
  return v;
}

// One run over the test doubles, which stay for the checks afterwards.
struct DoublesRun {
  // Room for every estimate any test here produces.
  static constexpr std::size_t kSinkCapacity = 256;

  explicit DoublesRun(const PatternSourceOptions& source_options = {},
                      const CheckingProcessorOptions& processor_options = {},
                      std::optional<std::size_t> sink_fail_at_write = std::nullopt)
      : source(source_options), processor(processor_options), sink(kSinkCapacity, sink_fail_at_write) {}
  Result<PipelineReport> run(const PipelineOptions& options) { return run_pipeline(source, processor, sink, options); }

  PatternSource source;
  CheckingProcessor processor;
  RecordingSink sink;
};

class PipelineThreads : public ::testing::TestWithParam<int> {};

TEST_P(PipelineThreads, ReplayDeliversEveryFrameInOrderWithItsPixels) {
  PatternSourceOptions source_options;
  source_options.frames = 40;
  DoublesRun doubles(source_options);
  auto report = doubles.run({GetParam(), std::nullopt});
  ASSERT_TRUE(report.ok()) << report.error().message;
  EXPECT_EQ(report->threads, std::min(GetParam(), kMaxStageThreads));
  EXPECT_EQ(report->mode, SourceMode::kReplay);
  EXPECT_EQ(report->frames_read, 40u);
  EXPECT_EQ(report->frames_processed, 40u);
  EXPECT_EQ(report->frames_dropped, 0u);
  EXPECT_FALSE(report->input_failure.has_value());
  EXPECT_EQ(doubles.processor.processed(), iota_indices(40));
  EXPECT_EQ(doubles.processor.pattern_mismatches(), 0u);
  EXPECT_EQ(doubles.sink.indices(), iota_indices(40));
  EXPECT_EQ(doubles.sink.flushes(), 1);
  EXPECT_EQ(report->latency.vo.count(), 40u);
  EXPECT_EQ(report->latency.capture.count(), 40u);
  EXPECT_EQ(report->latency.output.count(), 40u);
  EXPECT_EQ(report->latency.end_to_end.count(), 40u);
}

TEST_P(PipelineThreads, ReplayNeverDropsWhenTheConsumerIsSlow) {
  // The VO stage is far slower than capture: capture fills every slot and
  // must wait for one instead of dropping.
  PatternSourceOptions source_options;
  source_options.frames = 3 * kFrameSlots;
  CheckingProcessorOptions slow;
  slow.sleep_us = 2000;
  DoublesRun doubles(source_options, slow);
  auto report = doubles.run({GetParam(), std::nullopt});
  ASSERT_TRUE(report.ok()) << report.error().message;
  EXPECT_EQ(report->frames_dropped, 0u);
  EXPECT_EQ(doubles.processor.processed(), iota_indices(3 * kFrameSlots));
  EXPECT_EQ(doubles.processor.pattern_mismatches(), 0u);
  EXPECT_EQ(doubles.sink.indices(), iota_indices(3 * kFrameSlots));
}

TEST_P(PipelineThreads, MaxFramesStopsReading) {
  DoublesRun doubles;
  auto report = doubles.run({GetParam(), 7});
  ASSERT_TRUE(report.ok()) << report.error().message;
  EXPECT_EQ(report->frames_read, 7u);
  EXPECT_EQ(doubles.sink.indices(), iota_indices(7));
}

TEST_P(PipelineThreads, SourceFailureKeepsEveryFrameBeforeIt) {
  PatternSourceOptions source_options;
  source_options.fail_at = 5;
  DoublesRun doubles(source_options);
  auto report = doubles.run({GetParam(), std::nullopt});
  ASSERT_TRUE(report.ok()) << report.error().message;
  ASSERT_TRUE(report->input_failure.has_value());
  EXPECT_EQ(report->input_failure->code, ErrorCode::kInput);
  EXPECT_NE(report->input_failure->message.find("frame 5"), std::string::npos);
  EXPECT_EQ(report->frames_processed, 5u);
  EXPECT_EQ(doubles.sink.indices(), iota_indices(5)) << "finish() released the held estimates";
  EXPECT_EQ(doubles.sink.flushes(), 1);
}

TEST_P(PipelineThreads, ProcessorFailureStopsTheRun) {
  PatternSourceOptions source_options;
  source_options.frames = 200;
  CheckingProcessorOptions failing;
  failing.fail_at = 4;
  DoublesRun doubles(source_options, failing);
  auto report = doubles.run({GetParam(), std::nullopt});
  ASSERT_FALSE(report.ok());
  EXPECT_EQ(report.error().code, ErrorCode::kRuntime);
  EXPECT_NE(report.error().message.find("failed at frame 4"), std::string::npos) << report.error().message;
  EXPECT_EQ(doubles.processor.processed(), iota_indices(4)) << "nothing processed after the failure";
}

TEST_P(PipelineThreads, SinkFailureStopsTheRunWithTheSinksError) {
  PatternSourceOptions source_options;
  source_options.frames = 200;
  DoublesRun doubles(source_options, {}, /*sink_fail_at_write=*/3);
  auto report = doubles.run({GetParam(), std::nullopt});
  ASSERT_FALSE(report.ok());
  EXPECT_NE(report.error().message.find("disk full"), std::string::npos) << report.error().message;
  EXPECT_EQ(doubles.sink.indices(), iota_indices(3));
}


// A live source far faster than VO: VO is held on its first frame until
// the source has delivered everything, so whatever the interleaving, VO
// ends up with one frame plus every slot's frame, and capture, which never
// waits, dropped the rest, always the oldest.
class LivePipeline : public ::testing::TestWithParam<int> {};

TEST_P(LivePipeline, DropsTheOldestFramesWithoutBlockingCapture) {
  constexpr std::uint64_t kFrames = 50;
  PatternSourceOptions source_options;
  source_options.mode = SourceMode::kLive;
  source_options.frames = kFrames;
  std::atomic<bool> gate{false};
  CheckingProcessorOptions held;
  held.gate = &gate;
  held.held_frames = 0;
  DoublesRun doubles(source_options, held);
  // Capture reaching the end of the stream with VO still held proves that
  // capture never waited on VO.
  doubles.source.on_end = [&gate] {
    gate.store(true, std::memory_order_release);
    gate.notify_all();
  };
  auto report = doubles.run({GetParam(), std::nullopt});
  ASSERT_TRUE(report.ok()) << report.error().message;
  EXPECT_EQ(report->mode, SourceMode::kLive);
  EXPECT_EQ(report->frames_read, kFrames);
  EXPECT_EQ(report->frames_processed, kFrameSlots);
  EXPECT_EQ(report->frames_dropped, kFrames - kFrameSlots);
  EXPECT_EQ(doubles.processor.order_violations(), 0u);
  EXPECT_EQ(doubles.processor.pattern_mismatches(), 0u) << "a dropped slot's reuse never tore a frame VO was reading";
  ASSERT_EQ(doubles.processor.processed().size(), kFrameSlots);
  // After VO's first frame come the kFrameSlots - 1 newest, consecutive.
  for (std::size_t i = 1; i < kFrameSlots; ++i) EXPECT_EQ(doubles.processor.processed()[i], kFrames - kFrameSlots + i);
  EXPECT_EQ(doubles.sink.indices(), doubles.processor.processed());
}

INSTANTIATE_TEST_SUITE_P(Threads, LivePipeline, ::testing::Values(2, 3));

TEST(LivePipelineInline, ProcessesEveryFrameItReads) {
  // Inline, nothing is read before VO is ready for it: no drops (a camera
  // driver drops in its own queue).
  PatternSourceOptions source_options;
  source_options.mode = SourceMode::kLive;
  DoublesRun doubles(source_options);
  auto report = doubles.run({1, std::nullopt});
  ASSERT_TRUE(report.ok()) << report.error().message;
  EXPECT_EQ(report->frames_dropped, 0u);
  EXPECT_EQ(doubles.sink.indices(), iota_indices(20));
}

// Counts the stage threads that started, from whichever thread calls.
class CountingHook final : public StageThreadHook {
 public:
  void on_stage_start(Stage stage) override { starts_[static_cast<int>(stage)].fetch_add(1); }
  int starts(Stage stage) const { return starts_[static_cast<int>(stage)].load(); }

 private:
  std::atomic<int> starts_[kStageCount] = {};
};

TEST_P(PipelineThreads, StageHookRunsOncePerStageThread) {
  DoublesRun doubles;
  CountingHook hook;
  PipelineOptions options{GetParam(), std::nullopt};
  options.stage_hook = &hook;
  auto report = doubles.run(options);
  ASSERT_TRUE(report.ok()) << report.error().message;
  const int threads = std::min(GetParam(), kMaxStageThreads);
  EXPECT_EQ(hook.starts(Stage::kCapture), 1);
  EXPECT_EQ(hook.starts(Stage::kVo), threads >= 2 ? 1 : 0);
  EXPECT_EQ(hook.starts(Stage::kOutput), threads >= 3 ? 1 : 0);
  EXPECT_EQ(hook.starts(Stage::kBackend), 0) << "the Odometry starts the back-end thread, not the pipeline";
}

INSTANTIATE_TEST_SUITE_P(Threads, PipelineThreads, ::testing::Values(1, 2, 3, 4, 8));

TEST(Pipeline, ZeroThreadsIsAUsageError) {
  DoublesRun doubles;
  auto report = doubles.run({0, std::nullopt});
  ASSERT_FALSE(report.ok());
  EXPECT_EQ(report.error().code, ErrorCode::kUsage);
}

}  // namespace
}  // namespace uno::pipeline
