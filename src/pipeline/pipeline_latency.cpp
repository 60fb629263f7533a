#include "pipeline/pipeline_latency.hpp"

#include <array>
#include <cstdio>
#include <utility>

namespace uno::pipeline {
namespace {

constexpr double kMsPerNs = 1e-6;

using NamedHistogram = std::pair<const char*, const LatencyHistogram*>;

std::array<NamedHistogram, 5> stages_of(const PipelineLatency& latency) {
  return {{{"capture", &latency.capture},
           {"slot-wait", &latency.slot_wait},
           {"vo", &latency.vo},
           {"output", &latency.output},
           {"end-to-end", &latency.end_to_end}}};
}

double ms(std::int64_t ns) { return static_cast<double>(ns) * kMsPerNs; }

}  // namespace

std::string latency_ms_triple(const LatencyHistogram& histogram) {
  char text[64];
  std::snprintf(text, sizeof text, "%.2f/%.2f/%.2f", ms(histogram.quantile_ns(0.50)), ms(histogram.quantile_ns(0.99)),
                ms(histogram.max_ns()));
  return text;
}

std::string latency_summary_line(const PipelineLatency& latency) {
  std::string line = "latency ms p50/p99/max:";
  const char* separator = " ";
  char field[96];
  for (const auto& [name, histogram] : stages_of(latency)) {
    if (histogram->count() == 0) continue;  // a stage that did not run here (slot-wait inline)
    std::snprintf(field, sizeof field, "%s%s %s", separator, name, latency_ms_triple(*histogram).c_str());
    line += field;
    separator = "  ";
  }
  return line;
}

std::string latency_table(const PipelineLatency& latency) {
  std::string table = "stage        samples    p50 ms    p90 ms    p99 ms    max ms   mean ms\n";
  char row[160];
  for (const auto& [name, histogram] : stages_of(latency)) {
    std::snprintf(row, sizeof row, "%-10s %9llu %9.3f %9.3f %9.3f %9.3f %9.3f\n", name,
                  static_cast<unsigned long long>(histogram->count()), ms(histogram->quantile_ns(0.50)),
                  ms(histogram->quantile_ns(0.90)), ms(histogram->quantile_ns(0.99)), ms(histogram->max_ns()),
                  histogram->mean_ns() * kMsPerNs);
    table += row;
  }
  return table;
}

}  // namespace uno::pipeline
