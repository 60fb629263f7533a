// No heap per frame: a run of 10x the frames makes exactly as many
// allocations (thread start-up, slot reservation) as a short one.
#include <cstdint>

#include <gtest/gtest.h>

#include "pipeline/pipeline.hpp"
#include "pipeline_doubles.hpp"
#include "support/allocation_counter.hpp"

namespace uno::pipeline {
namespace {

std::size_t allocations_of_a_run(std::uint64_t frames, int threads) {
  test::PatternSourceOptions source_options;
  source_options.frames = frames;
  test::PatternSource source(source_options);
  test::CheckingProcessorOptions processor_options;
  processor_options.capacity = frames;
  test::CheckingProcessor processor(processor_options);
  test::RecordingSink sink(frames);
  const std::size_t before = test::allocation_count();
  auto report = run_pipeline(source, processor, sink, {threads, std::nullopt});
  const std::size_t after = test::allocation_count();
  EXPECT_TRUE(report.ok());
  EXPECT_EQ(sink.indices().size(), frames);
  return after - before;
}

class PipelineAllocation : public ::testing::TestWithParam<int> {};

TEST_P(PipelineAllocation, AllocationsDoNotGrowWithTheFrameCount) {
  const std::size_t short_run = allocations_of_a_run(30, GetParam());
  const std::size_t long_run = allocations_of_a_run(300, GetParam());
  EXPECT_EQ(short_run, long_run);
}

INSTANTIATE_TEST_SUITE_P(Threads, PipelineAllocation, ::testing::Values(1, 2, 3));

}  // namespace
}  // namespace uno::pipeline
