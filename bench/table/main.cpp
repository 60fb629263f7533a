// uno_bench: the benchmark table of issue #8. For every sequence, uno (and
// the OpenCV baseline, when built) replays the decoded frames in a forked
// child; the parent collects one row per sequence and prints the table.
#include <algorithm>
#include <cstdio>
#include <iterator>
#include <string>
#include <vector>

#include "bench_options.hpp"
#include "bench_row.hpp"
#include "data_dir.hpp"
#include "forked_run.hpp"
#include "measure.hpp"
#include "replay_pipeline.hpp"
#include "sequence_list.hpp"
#include "table_output.hpp"

namespace uno::bench {
namespace {

constexpr int kExitOk = 0;

bool selected(const SequenceSpec& spec, const BenchOptions& options) {
  if (options.only.empty()) return true;
  return std::any_of(options.only.begin(), options.only.end(),
                     [&](const std::string& part) { return spec.name.find(part) != std::string::npos; });
}

std::string baseline_note(const BenchOptions& options) {
  if (!options.baseline) return "OpenCV baseline not run (--no-baseline)";
  if (!baseline_built()) return std::string("OpenCV baseline not built: ") + baseline_unavailable_reason();
  return "";
}

BenchRow measure_row(const SequenceSpec& spec, const BenchOptions& options, bool with_baseline) {
  BenchRow row;
  row.sequence = spec.name;
  row.uno = run_forked([&] { return measure(spec, PipelineKind::kUno, options.measure); });
  if (!row.uno.ok) std::fprintf(stderr, "uno_bench: %s [uno]: %s\n", spec.name.c_str(), row.uno.error);
  if (with_baseline) {
    row.baseline = run_forked([&] { return measure(spec, PipelineKind::kOpenCvBaseline, options.measure); });
    if (!row.baseline->ok) std::fprintf(stderr, "uno_bench: %s [opencv]: %s\n", spec.name.c_str(), row.baseline->error);
  }
  return row;
}

int report(const BenchReport& bench_report, const BenchOptions& options) {
  print_markdown_table(bench_report, stdout);
  if (!bench_report.baseline_note.empty()) std::printf("\n%s\n", bench_report.baseline_note.c_str());
  std::fflush(stdout);
  int exit_code = kExitOk;
  for (const auto& [path, writer] : {std::pair{options.json_path, &write_json}, std::pair{options.csv_path, &write_csv}}) {
    if (path.empty()) continue;
    if (const Status written = writer(bench_report, path); !written.ok()) {
      std::fprintf(stderr, "uno_bench: %s\n", written.error().message.c_str());
      exit_code = static_cast<int>(written.error().code);
    }
  }
  return exit_code;
}

int run(int argc, char** argv) {
  auto options = parse_bench_options(argc, argv);
  if (!options.ok()) {
    std::fprintf(stderr, "uno_bench: %s\n%s", options.error().message.c_str(), kUsage);
    return static_cast<int>(options.error().code);
  }
  if (options->help) {
    std::fputs(kUsage, stdout);
    return kExitOk;
  }
  const SequenceList list = list_sequences(support::data_dir());
  if (!list.note.empty()) std::fprintf(stderr, "uno_bench: %s\n", list.note.c_str());
  BenchReport bench_report;
  bench_report.warmup_frames = options->measure.warmup_frames;
  bench_report.baseline_note = baseline_note(*options);
  if (!bench_report.baseline_note.empty()) std::fprintf(stderr, "uno_bench: %s\n", bench_report.baseline_note.c_str());
  const bool with_baseline = bench_report.baseline_note.empty();
  std::vector<SequenceSpec> chosen;
  std::copy_if(list.sequences.begin(), list.sequences.end(), std::back_inserter(chosen),
               [&](const SequenceSpec& spec) { return selected(spec, *options); });
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    std::fprintf(stderr, "uno_bench: [%zu/%zu] %s\n", i + 1, chosen.size(), chosen[i].name.c_str());
    bench_report.rows.push_back(measure_row(chosen[i], *options, with_baseline));
  }
  return report(bench_report, *options);
}

}  // namespace
}  // namespace uno::bench

int main(int argc, char** argv) { return uno::bench::run(argc, argv); }
