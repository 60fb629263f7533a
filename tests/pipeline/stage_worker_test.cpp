// StageWorker: the job runs on the input written before submit(), its
// output is all there after wait(), threaded or inline the same, and a
// worker stopped with a job in flight finishes that job first. Run under
// ThreadSanitizer in CI (.ci/test), which is what checks the hand-over's
// memory ordering.
#include "pipeline/stage_worker.hpp"

#include <array>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

namespace uno::pipeline {
namespace {

constexpr int kValues = 256;
constexpr int kRounds = 500;

// Plain (non-atomic) input and output: only the worker's hand-over orders them.
class MixJob final : public StageJob {
 public:
  void run() override {
    std::uint64_t h = 1469598103934665603ull;
    for (const std::uint32_t v : input) h = (h ^ v) * 1099511628211ull;
    for (int i = 0; i < kValues; ++i) output[static_cast<std::size_t>(i)] = h + static_cast<std::uint64_t>(input[static_cast<std::size_t>(i)]);
    ++runs;
  }
  std::array<std::uint32_t, kValues> input{};
  std::array<std::uint64_t, kValues> output{};
  int runs = 0;
};

// Output of every round, the submitter writing the next input each time
// and doing other work while the job runs.
std::vector<std::uint64_t> run_rounds(bool threaded) {
  MixJob job;
  StageWorker worker;
  EXPECT_TRUE(worker.start(job, threaded).ok());
  EXPECT_EQ(worker.threaded(), threaded);
  std::vector<std::uint64_t> results;
  std::uint64_t busy = 0;
  for (int r = 0; r < kRounds; ++r) {
    for (int i = 0; i < kValues; ++i) job.input[static_cast<std::size_t>(i)] = static_cast<std::uint32_t>(r * 7919 + i * 31);
    worker.submit();
    EXPECT_TRUE(worker.in_flight());
    for (int i = 0; i < 1000; ++i) busy += static_cast<std::uint64_t>(i) * static_cast<std::uint64_t>(r);
    worker.wait();
    EXPECT_FALSE(worker.in_flight());
    results.push_back(job.output[static_cast<std::size_t>(r % kValues)]);
  }
  EXPECT_EQ(job.runs, kRounds);
  EXPECT_GT(busy, 0u);
  return results;
}

TEST(StageWorker, ThreadedGivesTheInlineResultsEveryRound) {
  const std::vector<std::uint64_t> inline_results = run_rounds(false);
  const std::vector<std::uint64_t> threaded_results = run_rounds(true);
  ASSERT_EQ(inline_results.size(), static_cast<std::size_t>(kRounds));
  EXPECT_EQ(threaded_results, inline_results);
}

TEST(StageWorker, InlineRunsTheJobInSubmit) {
  MixJob job;
  StageWorker worker;
  ASSERT_TRUE(worker.start(job, false).ok());
  worker.submit();
  EXPECT_EQ(job.runs, 1) << "inline: the job has run before submit() returns";
  worker.wait();
  EXPECT_EQ(job.runs, 1);
}

TEST(StageWorker, WaitWithNothingInFlightReturnsAtOnce) {
  MixJob job;
  StageWorker worker;
  ASSERT_TRUE(worker.start(job, true).ok());
  worker.wait();
  worker.wait();
  EXPECT_EQ(job.runs, 0);
  EXPECT_FALSE(worker.in_flight());
}

TEST(StageWorker, StoppingWithAJobInFlightFinishesItFirst) {
  MixJob job;
  {
    StageWorker worker;
    ASSERT_TRUE(worker.start(job, true).ok());
    job.input.fill(3);
    worker.submit();
  }  // destructor: collect, then join
  EXPECT_EQ(job.runs, 1);
  EXPECT_NE(job.output[0], 0u);
}

TEST(StageWorker, RestartingSwitchesBetweenThreadedAndInline) {
  MixJob job;
  StageWorker worker;
  ASSERT_TRUE(worker.start(job, true).ok());
  EXPECT_TRUE(worker.threaded());
  ASSERT_TRUE(worker.start(job, false).ok());
  EXPECT_FALSE(worker.threaded());
  worker.submit();
  worker.wait();
  EXPECT_EQ(job.runs, 1);
}

}  // namespace
}  // namespace uno::pipeline
