// LatencyHistogram: exact below 16 ns, quantiles within 1/32 above, exact
// extremes, and the formatting the CLI prints.
#include "pipeline/latency_histogram.hpp"

#include <cmath>
#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "pipeline/pipeline_latency.hpp"

namespace uno::pipeline {
namespace {

TEST(LatencyHistogram, EmptyReportsZero) {
  LatencyHistogram h;
  EXPECT_EQ(h.count(), 0u);
  EXPECT_EQ(h.quantile_ns(0.5), 0);
  EXPECT_EQ(h.max_ns(), 0);
  EXPECT_EQ(h.mean_ns(), 0.0);
}

TEST(LatencyHistogram, SmallValuesAreExact) {
  LatencyHistogram h;
  for (int v = 1; v <= 10; ++v) h.record(v);
  EXPECT_EQ(h.quantile_ns(0.5), 5);
  EXPECT_EQ(h.quantile_ns(0.99), 10);
  EXPECT_EQ(h.quantile_ns(1.0), 10);
  EXPECT_EQ(h.min_ns(), 1);
  EXPECT_DOUBLE_EQ(h.mean_ns(), 5.5);
}

TEST(LatencyHistogram, QuantilesAreWithinOneThirtySecondOverManyOctaves) {
  // 1..100000 us: the nearest-rank p50 is 50000 us, p99 99000 us.
  LatencyHistogram h;
  for (std::int64_t us = 1; us <= 100'000; ++us) h.record(us * 1000);
  const double p50 = static_cast<double>(h.quantile_ns(0.50));
  const double p99 = static_cast<double>(h.quantile_ns(0.99));
  EXPECT_NEAR(p50, 50'000'000.0, 50'000'000.0 / 32);
  EXPECT_NEAR(p99, 99'000'000.0, 99'000'000.0 / 32);
  EXPECT_EQ(h.max_ns(), 100'000'000);
  EXPECT_EQ(h.count(), 100'000u);
}

TEST(LatencyHistogram, OutliersSetTheMaxButNotTheMedian) {
  LatencyHistogram h;
  for (int i = 0; i < 999; ++i) h.record(2'000'000);
  h.record(900'000'000'000'000);  // beyond the last octave: clamped into it, max exact
  EXPECT_NEAR(static_cast<double>(h.quantile_ns(0.5)), 2e6, 2e6 / 32);
  EXPECT_EQ(h.max_ns(), 900'000'000'000'000);
  EXPECT_EQ(h.quantile_ns(1.0), 900'000'000'000'000) << "the top rank is the exact max, even beyond the last octave";
}

TEST(LatencyHistogram, NegativeSpansCountAsZero) {
  LatencyHistogram h;
  h.record(-5);
  EXPECT_EQ(h.count(), 1u);
  EXPECT_EQ(h.max_ns(), 0);
}

TEST(PipelineLatency, SummaryLineNamesTheStagesThatRan) {
  PipelineLatency latency;
  latency.capture.record(1'500'000);
  latency.vo.record(4'000'000);
  const std::string line = latency_summary_line(latency);
  EXPECT_EQ(line.rfind("latency ms p50/p99/max:", 0), 0u) << line;
  EXPECT_NE(line.find("capture 1.50/1.50/1.50"), std::string::npos) << line;
  EXPECT_NE(line.find("vo 4.00/4.00/4.00"), std::string::npos) << line;
  EXPECT_EQ(line.find("slot-wait"), std::string::npos) << line;
  EXPECT_EQ(line.find('\n'), std::string::npos) << "one line";
  const std::string table = latency_table(latency);
  EXPECT_NE(table.find("end-to-end"), std::string::npos) << table;
  EXPECT_NE(table.find("slot-wait"), std::string::npos) << table;
}

}  // namespace
}  // namespace uno::pipeline
